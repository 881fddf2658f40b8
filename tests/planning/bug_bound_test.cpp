// Bug2's length bound (BugPlanner::lengthBounds, planning/src/bug_bound.hpp) against the planner's
// own paths: never above an exact solution's length and never below the straight line, on the
// shipped maps (rectangles, polygons, circles, merged grid cells) with starts and goals anywhere,
// on the walls (where BSO clamps its goals) and on obstacle boundaries, for every following
// direction and two sensor ranges; equal to the path where the m-line crosses only isolated convex
// obstacles; the straight line for the other variants.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/planning/builtin_planners.hpp"
#include "rbso/planning/free_space.hpp"

#include "make_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace rbso {
namespace {

using test::makePlanner;

// Points a planner is asked about in missions: free points, points on the shrunk walls (BSO clamps
// goals to r from the border) and points on obstacle boundaries (robots that stopped against one).
std::vector<Vec2> askedPoints(const World& world, double r, int n, Rng& rng) {
  std::vector<Vec2> points = sampleFreePoints(world, n, r, 0.0, rng);
  const Rect& b = world.bounds;
  for (int k = 0; k < n / 4; ++k) {
    const double u = rng.uniform();
    const Vec2 p = k % 4 == 0   ? Vec2(b.min.x() + r, b.min.y() + u * b.height())
                   : k % 4 == 1 ? Vec2(b.max.x() - r, b.min.y() + u * b.height())
                   : k % 4 == 2 ? Vec2(b.min.x() + u * b.width(), b.min.y() + r)
                                : Vec2(b.min.x() + u * b.width(), b.max.y() - r);
    points.push_back(p);
  }
  const FreeSpace space(world, r);
  for (int k = 0; k < n / 4; ++k) {
    const Vec2 p = points[static_cast<std::size_t>(rng.index(static_cast<std::uint64_t>(n)))];
    const BoundaryPoint q = space.nearestBoundaryPoint(p);
    if (q.ring >= 0) points.push_back(q.point);
  }
  return points;
}

struct MapCase {
  const char* file;
  double radius;
  bool convexObstacles;  // some obstacle is convex and apart from the others
};

class BugLengthBounds : public ::testing::TestWithParam<MapCase> {};

TEST_P(BugLengthBounds, NeverAboveTheBug2PathNorBelowTheStraightLine) {
  const MapCase& map = GetParam();
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/" + map.file);
  const CollisionWorld collision(world);
  Rng rng(31337);
  const std::vector<Vec2> points = askedPoints(world, map.radius, 60, rng);
  int solved = 0, tighter = 0;
  for (const std::string direction : {"auto", "left", "right"}) {
    for (const std::string sensor : {"50", "5"}) {
      SCOPED_TRACE(std::string(map.file) + ", direction " + direction + ", sensor_range " + sensor);
      auto bug = makePlanner("bug2", collision,
                             {{"direction", direction, {"test", 0}}, {"sensor_range", sensor, {"test", 0}}});
      ASSERT_TRUE(bug->caps().lengthBounds);
      std::vector<PlanRequest> requests;
      for (int k = 0; k < 500; ++k) {
        const Vec2& s = points[rng.index(points.size())];
        const Vec2& g = points[rng.index(points.size())];
        requests.push_back({s, g, map.radius});
      }
      const std::vector<double> bounds = bug->lengthBounds(requests);
      const std::vector<PlanResult> paths = bug->planPairs(requests, StopCondition{});
      ASSERT_EQ(bounds.size(), requests.size());
      for (std::size_t k = 0; k < requests.size(); ++k) {
        const double straight = (requests[k].goal - requests[k].start).norm();
        EXPECT_GE(bounds[k], straight) << k;
        if (!paths[k].solved()) continue;
        ++solved;
        EXPECT_LE(bounds[k], paths[k].length * (1.0 + 1e-12))
            << k << ": (" << requests[k].start.transpose() << ") -> (" << requests[k].goal.transpose() << ")";
        if (bounds[k] > straight * (1.0 + 1e-9)) ++tighter;
      }
    }
  }
  EXPECT_GT(solved, 1000);
  if (map.convexObstacles) {
    EXPECT_GT(tighter, 0);  // the bound does more than the straight line somewhere
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedMaps, BugLengthBounds,
                         ::testing::Values(MapCase{"paper-map.yaml", 5.0, true},
                                           MapCase{"swarm-100-map.yaml", 5.0, true},
                                           MapCase{"office.yaml", 5.0, true},
                                           MapCase{"maze.yaml", 5.0, false},
                                           MapCase{"real/movingai/lak303d.map", 0.3, true}),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(name.find_last_of('/') + 1);
                           name = name.substr(0, name.find('.'));
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// Three separate boxes on the way: Bug2 goes round each, and the bound is that path.
TEST(BugLengthBound, EqualsTheBug2PathRoundIsolatedConvexObstacles) {
  World world;
  world.bounds = {{0.0, 0.0}, {400.0, 200.0}};
  world.obstacles.push_back(Rect{{60.0, 70.0}, {100.0, 140.0}});
  world.obstacles.push_back(Rect{{160.0, 40.0}, {200.0, 120.0}});
  world.obstacles.push_back(Shape{Circle{{290.0, 105.0}, 25.0}});
  const CollisionWorld collision(world);
  for (const std::string direction : {"auto", "left", "right"}) {
    SCOPED_TRACE("direction " + direction);
    auto bug = makePlanner("bug2", collision, {{"direction", direction, {"test", 0}}});
    for (const auto& [s, g] : std::vector<std::pair<Vec2, Vec2>>{{{20.0, 100.0}, {380.0, 95.0}},
                                                                 {{20.0, 120.0}, {380.0, 80.0}},
                                                                 {{380.0, 60.0}, {15.0, 110.0}}}) {
      const PlanResult path = bug->plan({s, g, 5.0}, StopCondition{});
      ASSERT_TRUE(path.solved());
      const double bound = bug->lengthBounds({{s, g, 5.0}}).front();
      EXPECT_GT(path.length, (g - s).norm() + 10.0);  // it does go round them
      EXPECT_NEAR(bound, path.length, 1e-6 * path.length);
      EXPECT_LE(bound, path.length);
    }
  }
}

TEST(BugLengthBound, IsTheStraightLineForTheOtherVariants) {
  World world;
  world.bounds = {{0.0, 0.0}, {400.0, 200.0}};
  world.obstacles.push_back(Rect{{160.0, 40.0}, {200.0, 160.0}});
  const CollisionWorld collision(world);
  for (const std::string variant : {"bug0", "bug1", "tangent"}) {
    auto bug = makePlanner(variant, collision);
    EXPECT_FALSE(bug->caps().lengthBounds) << variant;
    const Vec2 s(20.0, 100.0), g(380.0, 100.0);
    EXPECT_EQ(bug->lengthBounds({{s, g, 5.0}}).front(), (g - s).norm()) << variant;
  }
  auto bug = makePlanner("bug2", collision);
  EXPECT_THROW(bug->lengthBounds({{{20.0, 100.0}, {380.0, 100.0}, -1.0}}), GeometryError);
  const double nan = std::nan("");
  EXPECT_EQ(bug->lengthBounds({{{nan, 100.0}, {380.0, 100.0}, 5.0}}).front(), 0.0);
}

}  // namespace
}  // namespace rbso
