#include "rbso/setup/query_planner.hpp"

#include "rbso/core/format.hpp"

#include <algorithm>

namespace rbso {
namespace {

bool declares(const Planner& planner, const std::string& key) {
  const std::vector<ParamInfo> params = planner.params();
  return std::any_of(params.begin(), params.end(), [&](const ParamInfo& info) { return info.key == key; });
}

}  // namespace

std::unique_ptr<Planner> makeQueryPlanner(const std::string& name, const CollisionChecker& collision,
                                          ParamEntries entries, double timeLimit, std::uint64_t seed) {
  const SourceLocation where{"--planner", 0};
  PlannerContext context{&collision, entries, seed};
  std::unique_ptr<Planner> planner = plannerRegistry().create(name, context, where, "planner.name");
  auto given = [&](const char* key) {
    return std::any_of(entries.begin(), entries.end(), [&](const ParamEntry& e) { return e.key == key; });
  };
  bool again = false;
  if (!given("time_limit") && declares(*planner, "time_limit")) {
    context.params.push_back({"time_limit", shortestText(timeLimit), {"--time-limit", 0}});
    again = true;
  }
  if (!given("iterations") && declares(*planner, "iterations")) {
    context.params.push_back({"iterations", "0", {"--time-limit", 0}});
    again = true;
  }
  if (!given("grow_until_solved") && declares(*planner, "grow_until_solved")) {  // roadmaps, as OMPL's PRM
    context.params.push_back({"grow_until_solved", "true", {"--time-limit", 0}});
    again = true;
  }
  if (again) planner = plannerRegistry().create(name, context, where, "planner.name");
  return planner;
}

}  // namespace rbso
