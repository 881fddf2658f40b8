#include "rbso/reports/json.hpp"

#include <type_traits>
#include <variant>

namespace rbso {

using nlohmann::json;

void to_json(json& j, const Rect& r) { j = {{"min", r.min}, {"max", r.max}}; }

void to_json(json& j, const Shape& shape) {
  j = std::visit(
      [](const auto& s) -> json {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return {{"rect", s}};
        } else if constexpr (std::is_same_v<T, Circle>) {
          return {{"circle", {{"center", s.center}, {"radius", s.radius}}}};
        } else {
          return {{"polygon", s.vertices()}};
        }
      },
      shape);
}

void to_json(json& j, const ParamInfo& p) {
  j = {{"key", p.key}, {"type", p.type}, {"range", p.range}, {"default", p.value}, {"doc", p.doc}};
}

void to_json(json& j, const PlannerCaps& c) {
  j = {{"multi_query", c.multiQuery},
       {"reactive", c.reactive},
       {"optimizing", c.optimizing},
       {"deterministic", c.deterministic}};
}

void to_json(json& j, const IterationRecord& it) {
  json costs = json::array();
  json exact = json::array();
  for (int r = 0; r < it.costs.rows; ++r) {
    json row = json::array();
    json exactRow = json::array();
    for (int c = 0; c < it.costs.cols; ++c) {
      row.push_back(it.costs(r, c));
      exactRow.push_back(it.exact[static_cast<std::size_t>(r) * it.costs.cols + c] != 0);
    }
    costs.push_back(row);
    exact.push_back(exactRow);
  }
  j = json::object();
  j["iteration"] = it.iteration;
  j["step"] = it.step;
  // Rows are robots 0..N-1 until one fails; from then on the trace names each row's robot.
  if (!it.robots.empty()) j["robots"] = it.robots;
  j["positions"] = it.positions;
  j["pbest"] = it.pbest;
  j["fitness"] = it.fitness;
  j["groups"] = it.groups;
  j["centers"] = it.centers;
  j["goals"] = it.goals;
  j["costs"] = costs;
  j["exact"] = exact;
  j["assignment"] = it.assignment;
  j["queries"] = it.queries;
  j["allocation_rounds"] = it.rounds;
  j["stuck_robots"] = it.stuckRobots;
}

}  // namespace rbso
