#include "rbso/allocation/geodesic_cost_model.hpp"

#include "rbso/allocation/builtin_allocation.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/planning/geodesic_planner.hpp"

#include "fake_components.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace rbso {
namespace {

constexpr double kRadius = 5.0;

struct Scene {
  World world;
  std::vector<Vec2> robots;
  std::vector<Vec2> goals;
};

Scene paperScene(std::uint64_t seed) {
  Rng rng(seed);
  Scene s;
  s.world = generateRectMap(RectMapSpec{}, rng);
  s.robots = sampleFreePoints(s.world, 8, kRadius, 0.0, rng);
  s.goals = sampleFreePoints(s.world, 11, kRadius, 0.0, rng);
  return s;
}

TEST(CostModelGeodesic, MatrixEqualsTheGeodesicPlannersRowsAndPlansNothing) {
  const Scene s = paperScene(3);
  const CollisionWorld collision(s.world);
  testutil::FakePlanner missionPlanner;  // must not be asked anything
  GeodesicCostModel model({&missionPlanner, &collision, {}});
  const CostTable table = model.costs(s.robots, s.goals, kRadius);
  ASSERT_EQ(table.costs.rows, 8);
  ASSERT_EQ(table.costs.cols, 11);
  EXPECT_TRUE(table.plans.empty());
  EXPECT_EQ(table.plan(0, 0), nullptr);
  EXPECT_EQ(table.queries, 88);
  EXPECT_EQ(table.failures, 0);  // the paper maps are connected
  EXPECT_GE(table.planningTime, 0.0);
  EXPECT_TRUE(missionPlanner.requests.empty());

  GeodesicPlanner reference(PlannerContext{&collision, {}, 1});
  for (int r = 0; r < 8; ++r) {
    const std::vector<PlanResult> row =
        reference.planRows({{s.robots[r]}, s.goals, kRadius}, StopCondition{}).front();
    for (int c = 0; c < 11; ++c) {
      ASSERT_TRUE(row[c].solved());
      EXPECT_EQ(table.costs(r, c), row[c].length) << r << ", " << c;
      EXPECT_GE(table.costs(r, c), (s.goals[c] - s.robots[r]).norm() - 1e-9);  // >= euclidean
    }
  }
}

// The goal's room is closed: its column costs the penalty plus the distance still to go, finite.
TEST(CostModelGeodesic, UnreachableAndInvalidPairsGetTheFinitePenalty) {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  w.obstacles.push_back(Rect{{60.0, 60.0}, {140.0, 70.0}});
  w.obstacles.push_back(Rect{{60.0, 130.0}, {140.0, 140.0}});
  w.obstacles.push_back(Rect{{60.0, 60.0}, {70.0, 140.0}});
  w.obstacles.push_back(Rect{{130.0, 60.0}, {140.0, 140.0}});
  const CollisionWorld collision(w);
  GeodesicCostModel model({nullptr, &collision, {}});
  const double penalty = unreachablePenalty(w);
  EXPECT_DOUBLE_EQ(model.penalty(), penalty);
  const std::vector<Vec2> robots{{20.0, 20.0}, {180.0, 180.0}};
  const std::vector<Vec2> goals{
      {100.0, 100.0}, {20.0, 180.0}, {100.0, 65.0}};  // in the room, open, in a wall
  const CostTable table = model.costs(robots, goals, kRadius);
  EXPECT_EQ(table.queries, 6);
  EXPECT_EQ(table.failures, 4);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(std::isfinite(table.costs(r, c)));
    EXPECT_GT(table.costs(r, 0), penalty);
    EXPECT_LT(table.costs(r, 0), penalty + (goals[0] - robots[r]).norm());  // it got closer
    EXPECT_LT(table.costs(r, 1), 1000.0);
    EXPECT_DOUBLE_EQ(table.costs(r, 2), penalty + (goals[2] - robots[r]).norm());  // invalid: nothing planned
  }
}

TEST(CostModelGeodesic, IsRegisteredAndChecksItsInput) {
  registerBuiltinAllocation();
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  const CollisionWorld collision(w);
  const SourceLocation where{"scenario.yaml", 7};
  auto model = costModelRegistry().create("geodesic", {nullptr, &collision, {}}, where, "allocation.cost");
  const CostTable table = model->costs({{10.0, 10.0}}, {{40.0, 50.0}}, kRadius);
  EXPECT_DOUBLE_EQ(table.costs(0, 0), 50.0);
  EXPECT_TRUE(table.plans.empty());
  EXPECT_FALSE(costModelRegistry().summary("geodesic").empty());

  EXPECT_THROW(model->costs({{std::nan(""), 1.0}}, {{1.0, 1.0}}, kRadius), Error);
  EXPECT_THROW(model->costs({{10.0, 10.0}}, {{1.0, 1.0}}, 0.0), Error);
  EXPECT_THROW(GeodesicCostModel({nullptr, nullptr, {}}), Error);
  EXPECT_THROW(GeodesicCostModel({nullptr, &collision, {{"sensor_range", "3", where}}}), ConfigError);
  EXPECT_THROW(GeodesicCostModel({nullptr, &collision, {{"circle_segments", "2", where}}}), ConfigError);
  GeodesicCostModel fine({nullptr, &collision, {{"circle_segments", "16", where}}});
  EXPECT_EQ(fine.planner().settings().circleSegments, 16);
}

}  // namespace
}  // namespace rbso
