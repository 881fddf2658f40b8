#pragma once
// A registered planner by name, as a mission's setup makes one (the tests' one factory call).

#include "rbso/core/planner.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include <memory>
#include <string>
#include <utility>

namespace rbso::test {

inline std::unique_ptr<Planner> makePlanner(const std::string& name, const CollisionChecker& checker,
                                            ParamEntries params = {}, std::uint64_t seed = 1) {
  registerBuiltinPlanners();
  PlannerContext context;
  context.collision = &checker;
  context.params = std::move(params);
  context.seed = seed;
  return plannerRegistry().create(name, context, {"test", 0}, "planner.name");
}

}  // namespace rbso::test
