// The navigation-mesh geodesic planner (Polyanya) against the visibility-graph planner it replaced,
// kept as an independent reference (tests/support/visibility_graph_planner.hpp): a different
// algorithm on the same conservative free space, so the shortest lengths must agree. Also: rows and
// threads change nothing, and a point robot (radius 0) is a valid request.

#include "exact_checker.hpp"
#include "visibility_graph_planner.hpp"

#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/planning/geodesic_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rbso {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::unique_ptr<GeodesicPlanner> geodesic(const CollisionChecker& checker, int threads = 1) {
  PlannerContext context;
  context.collision = &checker;
  context.params = {{"threads", std::to_string(threads), {}}};
  return std::make_unique<GeodesicPlanner>(context);
}

// Total turning of a polyline, radians.
double turning(const std::vector<Vec2>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i] - path[i - 1], b = path[i + 1] - path[i];
    total += std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  }
  return total;
}

class AgainstTheVisibilityGraph : public ::testing::TestWithParam<const char*> {};

// 500 random queries between disc-free points: the same status, and the same length (relative
// 1e-6) or shorter by at most the documented bound (a band point joins the mesh through its nearest
// boundary point; the direct segment may graze a corner's band); every segment is clear for the disc
// by FCL and by the independent exact check; never shorter than the straight segment.
TEST_P(AgainstTheVisibilityGraph, FiveHundredRandomQueries) {
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/" + GetParam());
  const double r = 5.0;
  const CollisionWorld collision(world);
  auto planner = geodesic(collision);
  reference::VisibilityGraphPlanner reference(collision);
  Rng rng(2026);
  const std::vector<Vec2> points = sampleFreePoints(world, 1000, r, 0.0, rng);
  ASSERT_EQ(points.size(), 1000u);
  const double d = planner->cornerExcess(r);
  const double band = planner->freeSpace(r).maxBandWidth();
  int equal = 0, shorter = 0;
  for (std::size_t i = 0; i < 1000; i += 2) {
    const Vec2 &s = points[i], &g = points[i + 1];
    SCOPED_TRACE("query " + std::to_string(i / 2));
    const PlanResult got = planner->plan({s, g, r}, StopCondition{});
    const PlanResult want = reference.plan({s, g, r}, StopCondition{});
    ASSERT_EQ(got.status, want.status);
    ASSERT_EQ(got.path.front(), s);
    if (!got.solved()) continue;
    ASSERT_EQ(got.path.back(), g);
    for (std::size_t k = 1; k < got.path.size(); ++k) {
      ASSERT_TRUE(collision.sweptDiscFree(got.path[k - 1], got.path[k], r)) << "segment " << k - 1;
    }
    std::string why;
    ASSERT_TRUE(test::pathClear(world, got.path, r, &why)) << why;
    EXPECT_GE(got.length, (g - s).norm() - 1e-9);
    EXPECT_NEAR(got.length, pathLength(got.path), 1e-9);
    if (std::abs(got.length - want.length) <= 1e-6 * want.length) {
      ++equal;
    } else {
      ++shorter;
      EXPECT_LT(got.length, want.length);
      EXPECT_GE(got.length, want.length - d * (turning(want.path) + kPi) - 2.0 * band);
    }
  }
  EXPECT_GE(equal, 495) << shorter << " shorter";
}

INSTANTIATE_TEST_SUITE_P(Maps, AgainstTheVisibilityGraph,
                         ::testing::Values("paper-map.yaml", "office.yaml", "maze.yaml"),
                         [](const auto& info) {
                           std::string name = info.param;
                           return name.substr(0, name.find_first_of("-."));
                         });

// planRows on two threads equals planRows per start, which equals plan per pair, entry for entry.
TEST(GeodesicRows, RowsOnThreadsEqualSingleQueries) {
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/office.yaml");
  const CollisionWorld collision(world);
  auto rows = geodesic(collision, 2);
  auto single = geodesic(collision, 1);
  Rng rng(7);
  const std::vector<Vec2> starts = sampleFreePoints(world, 12, 5.0, 0.0, rng);
  std::vector<Vec2> goals = sampleFreePoints(world, 25, 5.0, 0.0, rng);
  goals.push_back(starts[3]);      // a goal at a start
  goals.push_back({-10.0, 40.0});  // an invalid goal
  const auto matrix = rows->planRows({starts, goals, 5.0}, StopCondition{});
  ASSERT_EQ(matrix.size(), starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(matrix[i].size(), goals.size());
    for (std::size_t j = 0; j < goals.size(); ++j) {
      const PlanResult one = single->plan({starts[i], goals[j], 5.0}, StopCondition{});
      EXPECT_EQ(matrix[i][j].status, one.status) << i << " -> " << j;
      EXPECT_EQ(matrix[i][j].path, one.path) << i << " -> " << j;
      EXPECT_EQ(matrix[i][j].length, one.length) << i << " -> " << j;
    }
  }
  EXPECT_EQ(matrix[3][goals.size() - 2].length, 0.0);
  EXPECT_EQ(matrix[0].back().status, PlanStatus::InvalidGoal);
  // planPairs on threads: the same answers.
  std::vector<PlanRequest> pairs;
  for (std::size_t i = 0; i < starts.size(); ++i) pairs.push_back({starts[i], goals[i], 5.0});
  const std::vector<PlanResult> batch = rows->planPairs(pairs, StopCondition{});
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(batch[i].path, matrix[i][i].path);
}

// A row of more goals than the heuristic minimises over (128) is searched with the cheaper
// priority until goals settle: the lengths still equal the single queries'.
TEST(GeodesicRows, LongRowsEqualSingleQueries) {
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/maze.yaml");
  const CollisionWorld collision(world);
  auto rows = geodesic(collision, 1);
  auto single = geodesic(collision, 1);
  Rng rng(11);
  const std::vector<Vec2> starts = sampleFreePoints(world, 2, 5.0, 0.0, rng);
  const std::vector<Vec2> goals = sampleFreePoints(world, 300, 5.0, 0.0, rng);
  for (const Vec2& s : starts) {
    const std::vector<PlanResult> row = rows->planRows({{s}, goals, 5.0}, StopCondition{}).front();
    for (std::size_t j = 0; j < goals.size(); ++j) {
      const PlanResult one = single->plan({s, goals[j], 5.0}, StopCondition{});
      ASSERT_EQ(row[j].status, one.status) << j;
      EXPECT_NEAR(row[j].length, one.length, 1e-9 * one.length) << j;
    }
  }
}

// A point robot: the shortest path round a rectangle runs along its top corners, as computed by hand
// (the free space keeps its margin of 1e-6 of the map scale, so it is at most a few margins longer).
TEST(GeodesicRadiusZero, GoesRoundARectangleThroughItsCorners) {
  World w;
  w.name = "one-box";
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 130.0}});
  const CollisionWorld collision(w);
  auto planner = geodesic(collision);
  const Vec2 s(20.0, 110.0), g(180.0, 110.0);
  const PlanResult result = planner->plan({s, g, 0.0}, StopCondition{});
  ASSERT_EQ(result.status, PlanStatus::ExactSolution);
  const double hand = 2.0 * std::hypot(50.0, 20.0) + 60.0;
  EXPECT_GE(result.length, hand);
  EXPECT_LE(result.length, hand + 1e-2);
  // It bends only at the two top corners (through the few vertices of their margin polygons).
  for (std::size_t k = 1; k + 1 < result.path.size(); ++k) {
    const Vec2& p = result.path[k];
    EXPECT_LT(std::min((p - Vec2(70.0, 130.0)).norm(), (p - Vec2(130.0, 130.0)).norm()), 1e-3) << k;
  }
  for (std::size_t k = 1; k < result.path.size(); ++k) {
    EXPECT_TRUE(collision.sweptDiscFree(result.path[k - 1], result.path[k], 0.0));
  }
  // The point fits where a disc of radius 5 does not: through a slit of width 4.
  w.obstacles = {Rect{{99.0, 0.0}, {101.0, 98.0}}, Rect{{99.0, 102.0}, {101.0, 200.0}}};
  const CollisionWorld slit(w);
  auto through = geodesic(slit);
  const PlanResult point = through->plan({{50.0, 100.0}, {150.0, 100.0}, 0.0}, StopCondition{});
  ASSERT_EQ(point.status, PlanStatus::ExactSolution);
  EXPECT_NEAR(point.length, 100.0, 1e-9);
  EXPECT_EQ(through->plan({{50.0, 100.0}, {150.0, 100.0}, 5.0}, StopCondition{}).status,
            PlanStatus::ApproximateSolution);
}

}  // namespace
}  // namespace rbso
