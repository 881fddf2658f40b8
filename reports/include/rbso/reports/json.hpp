#pragma once
/// @file
/// rbso's values as JSON, in one place: nlohmann::json conversions for points, rectangles, shapes,
/// planner parameters and capabilities, and trace iterations. Every JSON document rbso writes
/// (results.json, iterations.jsonl, `rbso plan --json`, `rbso map info --json`,
/// `rbso planners --json`) is built from these, so a value reads the same everywhere.

#include "rbso/core/geometry.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/engine/mission.hpp"

#include <nlohmann/json.hpp>

namespace nlohmann {

/// A point as [x, y].
template <>
struct adl_serializer<rbso::Vec2> {
  static void to_json(json& j, const rbso::Vec2& p) { j = json::array({p.x(), p.y()}); }
};

}  // namespace nlohmann

namespace rbso {

/// {"min": [x, y], "max": [x, y]}
void to_json(nlohmann::json& j, const Rect& r);
/// {"rect": {"min", "max"}} | {"circle": {"center", "radius"}} | {"polygon": [[x, y], ...]}
void to_json(nlohmann::json& j, const Shape& s);
/// {"key", "type", "range", "default", "doc"}
void to_json(nlohmann::json& j, const ParamInfo& p);
/// {"multi_query", "reactive", "optimizing", "deterministic"}
void to_json(nlohmann::json& j, const PlannerCaps& c);
/// One line of iterations.jsonl (docs/algorithm.md §8): iteration, step, positions, pbest, fitness,
/// groups, centers, goals, costs, exact, assignment, queries, allocation_rounds, stuck_robots.
void to_json(nlohmann::json& j, const IterationRecord& it);

}  // namespace rbso
