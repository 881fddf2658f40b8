// Radius 0, a point robot (as in OMPL's 2-D demos), is a valid request for every kind of planner:
// the path joins start and goal and keeps the point out of every obstacle (touching allowed), by
// the exact independent check.

#include "exact_checker.hpp"

#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include <gtest/gtest.h>

#include <string>

namespace rbso {
namespace {

TEST(RadiusZero, EveryKindOfPlannerPlansForAPoint) {
  registerBuiltinPlanners();
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/paper-map.yaml");
  const CollisionWorld collision(world);
  const PlanRequest request{{20.0, 20.0}, {980.0, 980.0}, 0.0};
  for (const char* name :
       {"bug", "bug0", "bug1", "tangent", "geodesic", "prm", "rrtstar", "rrtconnect", "lazyprmstar"}) {
    PlannerContext context;
    context.collision = &collision;
    context.seed = 1;
    auto planner = plannerRegistry().create(name, context, {"test", 0}, "planner.name");
    const PlanResult result = planner->plan(request, StopCondition::after(5.0));
    ASSERT_EQ(result.status, PlanStatus::ExactSolution) << name;
    EXPECT_EQ(result.path.front(), request.start) << name;
    EXPECT_EQ(result.path.back(), request.goal) << name;
    std::string why;
    EXPECT_TRUE(test::pathClear(world, result.path, 0.0, &why)) << name << ": " << why;
    EXPECT_GE(result.length, (request.goal - request.start).norm() - 1e-9) << name;
  }
}

}  // namespace
}  // namespace rbso
