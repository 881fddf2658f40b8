#pragma once
/// @file
/// A planner for single queries, as `rbso plan` (and the Python `rbso.plan`) build it.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace rbso {

/// The planner `name` from the registry with the `params` given, the time limit where it takes one,
/// and no iteration cap unless one is given: a single query runs until solved or until its limit, a
/// roadmap planner grows its roadmap until the query is solved (grow_until_solved), and an anytime
/// planner (rrtstar, ...) uses the whole limit. (Missions keep their reproducible iteration cap,
/// `planner.iterations`, from the scenario.) Call registerBuiltins() first for the built-in names.
/// @throws UnknownNameError / ConfigError for an unknown name or a bad parameter.
std::unique_ptr<Planner> makeQueryPlanner(const std::string& name, const CollisionChecker& collision,
                                          ParamEntries params, double timeLimit, std::uint64_t seed);

}  // namespace rbso
