// Bug2's length bound (BugPlanner::lengthBounds, planning/src/bug_bound.hpp) against the planner's
// own paths: never above an exact solution's length and never below the straight line, on the
// shipped maps (rectangles, polygons, circles, merged grid cells) with starts and goals anywhere,
// on the walls (where BSO clamps its goals) and on obstacle boundaries, for every following
// direction and two sensor ranges; equal to the path where the m-line crosses only isolated convex
// obstacles; the straight line for the other variants. A batch that shares starts between
// requests gives each request's own bound, and the sampled crossing search the pass over every
// vertex it replaces.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/planning/builtin_planners.hpp"
#include "rbso/planning/free_space.hpp"

#include "bug_bound.hpp"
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
  // In a batch, a request with a non-finite end gets 0 and the others their own bounds.
  const PlanRequest across{{20.0, 100.0}, {380.0, 100.0}, 5.0}, back{{380.0, 90.0}, {20.0, 110.0}, 5.0};
  const std::vector<double> mixed = bug->lengthBounds({across, {{nan, 1.0}, {2.0, 3.0}, 5.0}, back});
  ASSERT_EQ(mixed.size(), 3u);
  EXPECT_EQ(mixed[0], bug->lengthBounds({across}).front());
  EXPECT_EQ(mixed[1], 0.0);
  EXPECT_EQ(mixed[2], bug->lengthBounds({back}).front());
  EXPECT_GT(mixed[0], (across.goal - across.start).norm() + 10.0);  // round the box
  EXPECT_THROW(bug->lengthBounds({across, {{20.0, 100.0}, {380.0, 100.0}, -1.0}}), GeometryError);
}

// Requests in runs of one start (as the lazy allocator asks), the runs interleaved with other
// starts, with starts and goals in the blocked band (on the walls) and on boundaries: a batch
// finds each start's part once per run and each goal's once while a thread's cache holds it, and
// each bound is the one the bound itself gives the request alone.
TEST(BugLengthBound, ABatchGivesEachRequestItsOwnBound) {
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/swarm-100-map.yaml");
  const CollisionWorld collision(world);
  Rng rng(4242);
  const std::vector<Vec2> points = askedPoints(world, 5.0, 40, rng);
  auto bug = makePlanner("bug2", collision);
  std::vector<PlanRequest> requests;
  for (int run = 0; run < 60; ++run) {
    const Vec2& s = points[rng.index(points.size())];
    const int length = 1 + static_cast<int>(rng.index(40));
    for (int k = 0; k < length; ++k) requests.push_back({s, points[rng.index(points.size())], 5.0});
    if (run % 3 == 0) requests.push_back({points[rng.index(points.size())], s, 5.0});  // a run of one
  }
  // And 3,000 goals more, so that goals share the slots of the threads' caches of goal targets.
  for (const Vec2& g : sampleFreePoints(world, 3000, 5.0, 0.0, rng)) requests.push_back({points[0], g, 5.0});
  const std::vector<double> together = bug->lengthBounds(requests);
  ASSERT_EQ(together.size(), requests.size());
  // Against the bound itself, with nothing found once for several requests (the planner's
  // defaults: sensor range 50, goal tolerance 1e-6, auto direction, 32 circle segments).
  const FreeSpace space(world, 5.0, 32);
  const planning_detail::Bug2Bound direct(space, 50.0, 1e-6, 0);
  int tighter = 0, blockedGoals = 0;
  for (std::size_t k = 0; k < requests.size(); ++k) {
    EXPECT_EQ(together[k], direct(requests[k].start, requests[k].goal)) << k;  // bit for bit
    if (k % 50 == 0) {
      EXPECT_EQ(together[k], bug->lengthBounds({requests[k]}).front()) << k;
    }
    if (together[k] > (requests[k].goal - requests[k].start).norm() * (1.0 + 1e-9)) ++tighter;
    if (space.blocked(requests[k].goal)) ++blockedGoals;
  }
  EXPECT_GT(tighter, 50);        // bounds that depend on the start's obstacles, not only straight lines
  EXPECT_GT(blockedGoals, 100);  // goals whose target is not the goal (on the walls)
}

// The pass over every vertex that planning_detail::lineCrossesConvexRing() stands for.
bool crossingsOfEveryVertex(const std::vector<Vec2>& ring, const Vec2& from, const Vec2& d, int edges[2],
                            double us[2]) {
  const int n = static_cast<int>(ring.size());
  int found = 0;
  double prev = cross(d, ring[static_cast<std::size_t>(n - 1)] - from);
  for (int k = 0; k < n; ++k) {
    const double cur = cross(d, ring[static_cast<std::size_t>(k)] - from);
    if ((prev >= 0.0) != (cur >= 0.0)) {
      if (found == 2) return false;
      edges[found] = k == 0 ? n - 1 : k - 1;
      us[found] = prev / (prev - cur);
      ++found;
    }
    prev = cur;
  }
  return found == 2;
}

// Convex rings as FreeSpace grows rectangles (straight sides and circumscribed quarter circles,
// clockwise), regular polygons of 3 to 300 vertices in either orientation and with collinear
// vertices, against lines at random, through vertices, along edges and grazing corners.
TEST(LineCrossesConvexRing, IsThePassOverEveryVertex) {
  Rng rng(90210);
  int crossed = 0, trials = 0;
  for (int shape = 0; shape < 400; ++shape) {
    std::vector<Vec2> ring;
    const Vec2 centre(rng.uniform(-5000.0, 5000.0), rng.uniform(-5000.0, 5000.0));
    if (shape % 2 == 0) {  // a rectangle grown by r, q segments a quarter circle
      const double w = rng.uniform(1.0, 60.0), h = rng.uniform(1.0, 60.0), r = rng.uniform(0.1, 10.0);
      const int q = 1 + static_cast<int>(rng.index(32));
      const double grown = r / std::cos(M_PI / (4.0 * q));
      const Vec2 corners[4] = {{w, h}, {w, -h}, {-w, -h}, {-w, h}};
      for (int c = 0; c < 4; ++c) {
        const double a0 = M_PI / 2.0 - c * M_PI / 2.0;  // clockwise from the top
        // The tangent points where the sides meet the arc, and the q circumscribing vertices between.
        for (int k = 0; k <= q + 1; ++k) {
          const double a = a0 - (k == 0 ? 0.0 : k > q ? M_PI / 2.0 : (k - 0.5) * M_PI / (2.0 * q));
          const double rr = (k == 0 || k > q) ? r : grown;
          ring.push_back(centre + corners[c] + rr * Vec2(std::cos(a), std::sin(a)));
        }
      }
    } else {  // a regular polygon, perhaps anticlockwise, perhaps with each edge split in three
      const int n = 3 + static_cast<int>(rng.index(298));
      const double radius = rng.uniform(0.5, 100.0);
      const bool split = rng.uniform() < 0.3;
      const double sense = rng.uniform() < 0.5 ? 1.0 : -1.0;
      for (int k = 0; k < n; ++k) {
        const Vec2 a = centre + radius * Vec2(std::cos(sense * 2.0 * M_PI * k / n),
                                              std::sin(sense * 2.0 * M_PI * k / n));
        const Vec2 b = centre + radius * Vec2(std::cos(sense * 2.0 * M_PI * (k + 1) / n),
                                              std::sin(sense * 2.0 * M_PI * (k + 1) / n));
        ring.push_back(a);
        if (split) {
          ring.push_back(a + (b - a) / 3.0);
          ring.push_back(a + 2.0 * (b - a) / 3.0);
        }
      }
    }
    const int n = static_cast<int>(ring.size());
    Vec2 lo = ring.front(), hi = ring.front();
    for (const Vec2& v : ring) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (int line = 0; line < 40; ++line) {
      const Vec2& a = ring[rng.index(ring.size())];
      const Vec2& b = ring[rng.index(ring.size())];
      const Vec2 box = hi - lo;
      Vec2 from, d;
      switch (line % 5) {
        case 0:  // at random across the ring's box
          from = lo - box + Vec2(rng.uniform(), rng.uniform()).cwiseProduct(3.0 * box);
          d = lo + Vec2(rng.uniform(), rng.uniform()).cwiseProduct(box) - from;
          break;
        case 1:  // through two vertices
          from = a;
          d = b - a;
          break;
        case 2: {  // along an edge
          const int k = static_cast<int>(rng.index(ring.size()));
          from = ring[static_cast<std::size_t>(k)];
          d = ring[static_cast<std::size_t>((k + 1) % n)] - from;
          break;
        }
        case 3:  // from far away through a vertex
          from = a + Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) * 1e4;
          d = a - from;
          break;
        default:  // grazing: through a vertex, nudged off it by a tiny amount
          from = lo - box;
          d = a + Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)) * 1e-9 - from;
      }
      if (!(d.norm() > 0.0)) continue;
      SCOPED_TRACE("shape " + std::to_string(shape) + " (" + std::to_string(n) + " vertices), line " +
                   std::to_string(line));
      const double clear = 1e-8 * d.norm() * (d.norm() + box.sum() + from.cwiseAbs().sum());
      int edges[2] = {-1, -1}, expectedEdges[2] = {-1, -1};
      double us[2] = {0.0, 0.0}, expectedUs[2] = {0.0, 0.0};
      const bool expected = crossingsOfEveryVertex(ring, from, d, expectedEdges, expectedUs);
      ASSERT_EQ(planning_detail::lineCrossesConvexRing(ring.data(), n, from, d, clear, edges, us), expected);
      ++trials;
      if (!expected) continue;
      ++crossed;
      for (int k = 0; k < 2; ++k) {
        EXPECT_EQ(edges[k], expectedEdges[k]);
        EXPECT_EQ(us[k], expectedUs[k]);  // bit for bit
      }
    }
  }
  EXPECT_GT(crossed, trials / 4);
  EXPECT_LT(crossed, trials);
}

}  // namespace
}  // namespace rbso
