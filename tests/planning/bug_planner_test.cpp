#include "rbso/planning/bug_planner.hpp"

#include "exact_checker.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/planning/builtin_planners.hpp"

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

using test::ExactChecker;
using test::pathClear;

constexpr double kRadius = 5.0;

// Checks what every result must satisfy; returns it for further expectations.
PlanResult checked(const World& world, const PlanResult& result, const Vec2& start, const Vec2& goal,
                   double r = kRadius) {
  EXPECT_FALSE(result.path.empty());
  if (result.path.empty()) return result;
  EXPECT_EQ(result.path.front(), start);
  if (result.status == PlanStatus::ExactSolution) {
    EXPECT_EQ(result.path.back(), goal);
  }
  if (result.status == PlanStatus::InvalidStart || result.status == PlanStatus::InvalidGoal) {
    EXPECT_EQ(result.path.size(), 1u);
  } else {
    std::string why;
    EXPECT_TRUE(pathClear(world, result.path, r, &why)) << why << " (" << toString(result.status) << ")";
  }
  EXPECT_DOUBLE_EQ(result.length, pathLength(result.path));
  EXPECT_GE(result.planningTime, 0.0);
  return result;
}

PlanResult planIn(const std::string& name, const World& world, const Vec2& start, const Vec2& goal,
                  ParamEntries params = {}, double r = kRadius) {
  const ExactChecker checker(world);
  auto planner = makePlanner(name, checker, std::move(params));
  return checked(world, planner->plan({start, goal, r}, StopCondition{}), start, goal, r);
}

World emptyWorld() {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  return w;
}

World boxWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 120.0}});
  return w;
}

// A cup opening up (y), as one concave polygon: bottom y in [60, 75], arms x in [60, 75] and
// [125, 140], up to y = 140.
World cupPolygonWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Polygon({{60.0, 60.0},
                                 {140.0, 60.0},
                                 {140.0, 140.0},
                                 {125.0, 140.0},
                                 {125.0, 75.0},
                                 {75.0, 75.0},
                                 {75.0, 140.0},
                                 {60.0, 140.0}}));
  return w;
}

// The same cup made of three overlapping rectangles.
World cupRectsWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{60.0, 60.0}, {140.0, 75.0}});
  w.obstacles.push_back(Rect{{60.0, 60.0}, {75.0, 140.0}});
  w.obstacles.push_back(Rect{{125.0, 60.0}, {140.0, 140.0}});
  return w;
}

// The goal's room (70..130)^2 is closed by four walls.
World closedRoomWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{60.0, 60.0}, {140.0, 70.0}});
  w.obstacles.push_back(Rect{{60.0, 130.0}, {140.0, 140.0}});
  w.obstacles.push_back(Rect{{60.0, 60.0}, {70.0, 140.0}});
  w.obstacles.push_back(Rect{{130.0, 60.0}, {140.0, 140.0}});
  return w;
}

class BugVariants : public ::testing::TestWithParam<std::string> {};

TEST_P(BugVariants, EmptyMapGivesTheStraightSegment) {
  for (const Vec2& goal : {Vec2(20.0, 30.0), Vec2(180.0, 170.0)}) {  // within and beyond the range
    const Vec2 start(30.0, 20.0);
    const PlanResult r = planIn(GetParam(), emptyWorld(), start, goal);
    ASSERT_EQ(r.status, PlanStatus::ExactSolution);
    ASSERT_EQ(r.path.size(), 2u);
    EXPECT_NEAR(r.length, (goal - start).norm(), 1e-12);
  }
}

TEST_P(BugVariants, GoesRoundABox) {
  const Vec2 start(100.0, 20.0), goal(100.0, 180.0);
  const PlanResult r = planIn(GetParam(), boxWorld(), start, goal);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution);
  EXPECT_GT(r.length, 160.0);
  // Round the box's short way, well under a full loop; Bug1 makes the full loop first.
  if (GetParam() != "bug1") {
    EXPECT_LT(r.length, 160.0 + 2.0 * 35.0 + 30.0 + 10.0);
  }
}

TEST_P(BugVariants, FollowsBothDirections) {
  for (const char* dir : {"left", "right"}) {
    const Vec2 start(100.0, 20.0), goal(100.0, 180.0);
    const PlanResult r = planIn(GetParam(), boxWorld(), start, goal, {{"direction", dir, {}}});
    EXPECT_EQ(r.status, PlanStatus::ExactSolution) << dir;
    // Left (obstacle on the right) passes west of the box, right passes east of it.
    const auto minX = std::min_element(r.path.begin(), r.path.end(),
                                       [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
    const auto maxX = std::max_element(r.path.begin(), r.path.end(),
                                       [](const Vec2& a, const Vec2& b) { return a.x() < b.x(); });
    if (std::string(dir) == "left") {
      EXPECT_LT(minX->x(), 70.0);
    } else {
      EXPECT_GT(maxX->x(), 130.0);
    }
  }
}

// Concave obstacles. Bug1, Bug2 and TangentBug are complete and get out of the cup. Bug0 is not:
// it has no memory, and at the tip of the arm the goal direction is free again (into the cup),
// so it leaves, hits the bottom at the same point and would loop for ever; the revisited hit
// point is reported as Trapped.
TEST_P(BugVariants, LeavesACupForAGoalBehindItsBottom) {
  for (const World& w : {cupPolygonWorld(), cupRectsWorld()}) {
    const Vec2 start(100.0, 100.0), goal(100.0, 20.0);
    const PlanResult r = planIn(GetParam(), w, start, goal);
    const PlanStatus expected = GetParam() == "bug0" ? PlanStatus::Trapped : PlanStatus::ExactSolution;
    EXPECT_EQ(r.status, expected) << toString(r.status);
  }
}

TEST_P(BugVariants, EntersACupFromBehind) {
  for (const World& w : {cupPolygonWorld(), cupRectsWorld()}) {
    const Vec2 start(100.0, 20.0), goal(100.0, 100.0);
    const PlanResult r = planIn(GetParam(), w, start, goal);
    EXPECT_EQ(r.status, PlanStatus::ExactSolution) << toString(r.status);
  }
}

TEST_P(BugVariants, ReachesAGoalDeepInACupFromTheSide) {
  const Vec2 start(20.0, 100.0), goal(100.0, 85.0);
  const PlanResult r = planIn(GetParam(), cupPolygonWorld(), start, goal);
  EXPECT_EQ(r.status, PlanStatus::ExactSolution) << toString(r.status);
}

TEST_P(BugVariants, FollowsTheMapBoundsAndMergedObstacles) {
  // A wall from the bottom edge up to y = 150 with a blob merged into it: the way round runs
  // between the wall's top and the upper edge of the map.
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{90.0, -10.0}, {110.0, 150.0}});
  w.obstacles.push_back(Circle{{110.0, 120.0}, 15.0});
  w.obstacles.push_back(Rect{{60.0, 185.0}, {140.0, 210.0}});  // leaves a gap of 35 at the top
  const Vec2 start(40.0, 40.0), goal(160.0, 40.0);
  const PlanResult r = planIn(GetParam(), w, start, goal);
  EXPECT_EQ(r.status, PlanStatus::ExactSolution) << toString(r.status);
}

TEST_P(BugVariants, GoalInAClosedRoomIsTrapped) {
  const Vec2 start(20.0, 20.0), goal(100.0, 100.0);
  const PlanResult r = planIn(GetParam(), closedRoomWorld(), start, goal);
  EXPECT_EQ(r.status, PlanStatus::Trapped);
  // The path ends at its closest approach to the goal, on the room's outside (55 = 60 - r).
  const double end = (r.path.back() - goal).norm();
  for (const Vec2& p : r.path) EXPECT_GE((p - goal).norm(), end - 1e-9);
  EXPECT_NEAR(end, 100.0 - 55.0, 1e-3);
}

TEST_P(BugVariants, StartInARoomWithoutExitIsTrapped) {
  const Vec2 start(100.0, 100.0), goal(20.0, 20.0);
  const PlanResult r = planIn(GetParam(), closedRoomWorld(), start, goal);
  EXPECT_EQ(r.status, PlanStatus::Trapped);
}

TEST_P(BugVariants, InvalidStartAndGoal) {
  const World w = boxWorld();
  EXPECT_EQ(planIn(GetParam(), w, {100.0, 100.0}, {20.0, 20.0}).status, PlanStatus::InvalidStart);
  EXPECT_EQ(planIn(GetParam(), w, {100.0, 77.0}, {20.0, 20.0}).status, PlanStatus::InvalidStart);  // overlaps
  EXPECT_EQ(planIn(GetParam(), w, {2.0, 100.0}, {20.0, 20.0}).status, PlanStatus::InvalidStart);   // bounds
  EXPECT_EQ(planIn(GetParam(), w, {20.0, 20.0}, {100.0, 100.0}).status, PlanStatus::InvalidGoal);
  EXPECT_EQ(planIn(GetParam(), w, {20.0, 20.0}, {100.0, 123.0}).status, PlanStatus::InvalidGoal);
  EXPECT_EQ(planIn(GetParam(), w, {20.0, 20.0}, {250.0, 100.0}).status, PlanStatus::InvalidGoal);
  const PlanResult r = planIn(GetParam(), w, {20.0, 20.0}, {100.0, 100.0});
  EXPECT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.length, 0.0);
}

TEST_P(BugVariants, StartAndGoalTouchingObstaclesOrInTheCornerBand) {
  const World w = boxWorld();
  // Touching the box's sides exactly, and next to its corner where FreeSpace's polygon is wider
  // than the true rounded offset (the disc touches nothing there).
  const double c = 5.0 / std::sqrt(2.0) + 1e-7;
  const Vec2 corner(130.0 + c, 120.0 + c);
  const Vec2 pairs[][2] = {{{100.0, 75.0}, {100.0, 125.0}},
                           {{65.0, 100.0}, {135.0, 100.0}},
                           {corner, {70.0 - c, 80.0 - c}},
                           {{100.0, 20.0}, corner}};
  for (const auto& pair : pairs) {
    const PlanResult r = planIn(GetParam(), w, pair[0], pair[1]);
    EXPECT_EQ(r.status, PlanStatus::ExactSolution) << pair[0].transpose() << " -> " << pair[1].transpose();
  }
}

TEST_P(BugVariants, SameQueryGivesTheSamePath) {
  const ExactChecker checker(cupRectsWorld());
  auto planner = makePlanner(GetParam(), checker);
  const PlanRequest request{{100.0, 100.0}, {100.0, 20.0}, kRadius};
  const PlanResult a = planner->plan(request, StopCondition{});
  const PlanResult b = planner->plan(request, StopCondition{});
  auto fresh = makePlanner(GetParam(), checker);
  const PlanResult c = fresh->plan(request, StopCondition{});
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.path, c.path);
  EXPECT_EQ(a.status, c.status);
}

TEST_P(BugVariants, ExpiredStopConditionEndsTheQuery) {
  // A trap with a long boundary: without the deadline the robot would walk all of it.
  World w = emptyWorld();
  w.obstacles.push_back(Circle{{100.0, 100.0}, 60.0});
  w.obstacles.push_back(Rect{{95.0, 20.0}, {105.0, 45.0}});
  const ExactChecker checker(w);
  auto planner = makePlanner(GetParam(), checker, {{"circle_segments", "256", {}}});
  const PlanResult r = planner->plan({{100.0, 10.0}, {100.0, 190.0}, kRadius}, StopCondition::after(-1.0));
  EXPECT_EQ(r.status, PlanStatus::Timeout);
  checked(w, r, {100.0, 10.0}, {100.0, 190.0});
}

TEST_P(BugVariants, DifferentRadiiUseTheirOwnFreeSpace) {
  // The gap of 14 between the two boxes lets r = 5 through but not r = 8.
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{20.0, 90.0}, {93.0, 110.0}});
  w.obstacles.push_back(Rect{{107.0, 90.0}, {180.0, 110.0}});
  const ExactChecker checker(w);
  auto planner = makePlanner(GetParam(), checker);
  const Vec2 start(100.0, 40.0), goal(100.0, 160.0);
  const PlanResult thin = checked(w, planner->plan({start, goal, 5.0}, StopCondition{}), start, goal, 5.0);
  const PlanResult wide = checked(w, planner->plan({start, goal, 8.0}, StopCondition{}), start, goal, 8.0);
  EXPECT_EQ(thin.status, PlanStatus::ExactSolution);
  EXPECT_NEAR(thin.length, 120.0, 1e-9);
  EXPECT_EQ(wide.status, PlanStatus::ExactSolution);
  EXPECT_GT(wide.length, 200.0);
}

TEST_P(BugVariants, CapsEndTheQuery) {
  const PlanResult r =
      planIn(GetParam(), boxWorld(), {100.0, 20.0}, {100.0, 180.0}, {{"max_path_points", "4", {}}});
  EXPECT_EQ(r.status, PlanStatus::ApproximateSolution);
  EXPECT_LE(r.path.size(), 5u);
}

TEST_P(BugVariants, RejectsBadRadius) {
  const ExactChecker checker(emptyWorld());
  auto planner = makePlanner(GetParam(), checker);
  EXPECT_THROW(planner->plan({{10.0, 10.0}, {20.0, 20.0}, -1.0}, StopCondition{}), GeometryError);
  EXPECT_THROW(planner->plan({{10.0, 10.0}, {20.0, 20.0}, std::nan("")}, StopCondition{}), GeometryError);
}

INSTANTIATE_TEST_SUITE_P(Planners, BugVariants, ::testing::Values("bug", "bug0", "bug1", "bug2", "tangent"),
                         [](const auto& info) { return info.param; });

TEST(BugPlanner, RegistersEveryVariant) {
  registerBuiltinPlanners();
  registerBuiltinPlanners();  // idempotent
  for (const char* name : {"bug", "bug0", "bug1", "bug2", "tangent"}) {
    EXPECT_TRUE(plannerRegistry().has(name)) << name;
    EXPECT_FALSE(plannerRegistry().summary(name).empty());
  }
}

TEST(BugPlanner, VariantKeyChoosesTheAlgorithm) {
  const ExactChecker checker(emptyWorld());
  for (const std::string& v : BugPlanner::variants()) {
    const BugPlanner planner(PlannerContext{&checker, {{"variant", v, {}}}, 1});
    EXPECT_EQ(planner.settings().variant, v);
  }
  const BugPlanner byDefault(PlannerContext{&checker, {}, 1});
  EXPECT_EQ(byDefault.settings().variant, "bug2");
  EXPECT_TRUE(byDefault.caps().reactive);
  EXPECT_TRUE(byDefault.caps().deterministic);
}

TEST(BugPlanner, BadParametersAreConfigErrors) {
  const ExactChecker checker(emptyWorld());
  try {
    makePlanner("bug", checker, {{"sensor_rnage", "10", {"scenario.yaml", 7}}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenario.yaml:7"), std::string::npos) << what;
    EXPECT_NE(what.find("sensor_range"), std::string::npos) << what;  // listed among the known keys
  }
  EXPECT_THROW(makePlanner("bug", checker, {{"variant", "bug3", {}}}), ConfigError);
  EXPECT_THROW(makePlanner("bug", checker, {{"sensor_range", "-1", {}}}), ConfigError);
  EXPECT_THROW(makePlanner("bug", checker, {{"direction", "up", {}}}), ConfigError);
  EXPECT_THROW(makePlanner("bug1", checker, {{"variant", "bug2", {}}}), ConfigError);  // fixed by name
  EXPECT_THROW(BugPlanner(PlannerContext{}), Error);
}

TEST(BugPlanner, ListsItsParameters) {
  const ExactChecker checker(emptyWorld());
  auto planner = makePlanner("bug", checker, {{"sensor_range", "20", {}}});
  const auto params = planner->params();
  std::vector<std::string> keys;
  for (const auto& p : params) keys.push_back(p.key);
  for (const char* key : {"variant", "sensor_range", "goal_tolerance", "direction", "circle_segments",
                          "max_hits", "max_path_points"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
  for (const auto& p : params) {
    if (p.key == "sensor_range") {
      EXPECT_EQ(std::stod(p.value), 20.0);
    }
  }
}

// Bug2 leaves only on the m-line: in the cup, with the goal behind the bottom, its path runs
// round the outside of an arm and back to the m-line under the cup.
TEST(BugPlanner, Bug2LeavesOnTheMLine) {
  const Vec2 start(100.0, 100.0), goal(100.0, 20.0);
  const PlanResult r = planIn("bug2", cupPolygonWorld(), start, goal);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution);
  // The last segment runs down the m-line x = 100 from the cup's outside (y = 55) to the goal.
  ASSERT_GE(r.path.size(), 3u);
  const Vec2& leave = r.path[r.path.size() - 2];
  EXPECT_NEAR(leave.x(), 100.0, 1e-6);
  EXPECT_NEAR(leave.y(), 55.0, 1e-3);
}

// Bug1 goes once round and then to the closest point: longer than Bug2 on the same query.
TEST(BugPlanner, Bug1WalksTheWholeBoundaryFirst) {
  const Vec2 start(100.0, 20.0), goal(100.0, 180.0);
  const PlanResult one = planIn("bug1", boxWorld(), start, goal);
  const PlanResult two = planIn("bug2", boxWorld(), start, goal);
  ASSERT_EQ(one.status, PlanStatus::ExactSolution);
  ASSERT_EQ(two.status, PlanStatus::ExactSolution);
  EXPECT_GT(one.length, two.length + 200.0);  // the perimeter is about 2 (70 + 50) + 10 pi
}

// TangentBug with a range sensor turns before it touches a wide wall and cuts towards its end.
TEST(BugPlanner, TangentBugHeadsForTheWallsEndpointEarly) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{40.0, 95.0}, {120.0, 105.0}});
  const Vec2 start(100.0, 20.0), goal(100.0, 180.0);
  const PlanResult tangent = planIn("tangent", w, start, goal);
  const PlanResult bug2 = planIn("bug2", w, start, goal);
  ASSERT_EQ(tangent.status, PlanStatus::ExactSolution);
  ASSERT_EQ(bug2.status, PlanStatus::ExactSolution);
  EXPECT_LT(tangent.length, bug2.length);
  // It never touches the wall's bottom face (y = 90 in C-space).
  for (const Vec2& p : tangent.path)
    EXPECT_FALSE(std::abs(p.y() - 90.0) < 1e-6 && p.x() > 40.0 && p.x() < 120.0);
}

// Property test on paper-style maps, with the FCL collision world as the planner's sensor: random
// rectangles with gaps >= 30 > 2 r leave no traps, so the complete variants reach every goal. Every
// path passes the exact check and FCL's own swept-disc test.
class PaperMaps : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperMaps, ReachEveryGoalWithClearPaths) {
  int queries = 0, solved = 0;
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    Rng rng(seed);
    const World w = generateRectMap(RectMapSpec{}, rng);
    const std::vector<Vec2> points = sampleFreePoints(w, 120, kRadius, 0.0, rng);
    const CollisionWorld collision(w);
    auto planner = makePlanner(GetParam(), collision);
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
      const Vec2 &s = points[i], &g = points[i + 1];
      const PlanResult r = checked(w, planner->plan({s, g, kRadius}, StopCondition{}), s, g);
      ++queries;
      EXPECT_GE(r.length, (g - s).norm() - 1e-9);
      for (std::size_t k = 1; k < r.path.size(); ++k) {
        ASSERT_TRUE(collision.sweptDiscFree(r.path[k - 1], r.path[k], kRadius)) << "segment " << k - 1;
      }
      if (r.status == PlanStatus::ExactSolution) {
        ++solved;
      } else if (GetParam() != "bug0") {
        ADD_FAILURE() << GetParam() << " seed " << seed << ": " << s.transpose() << " -> " << g.transpose()
                      << ": " << toString(r.status);
      }
    }
  }
  EXPECT_EQ(queries, 240);
  RecordProperty("solved", solved);
  if (GetParam() == "bug0") {
    EXPECT_GT(solved, queries * 9 / 10);  // incomplete, but rarely caught here
  }
}

// Denser random maps of every shape (rectangles, circles, triangles and U-shaped polygons that
// may overlap and merge, so some goals are unreachable): a query is solved exactly iff its start
// and goal lie in the same free component (the complete variants), paths are always clear.
World mixedRandomWorld(Rng& rng) {
  World w;
  w.bounds = {{0.0, 0.0}, {500.0, 500.0}};
  const int n = 15 + static_cast<int>(rng.index(25));
  for (int i = 0; i < n; ++i) {
    const Vec2 c(rng.uniform(0.0, 500.0), rng.uniform(0.0, 500.0));
    switch (rng.index(4)) {
      case 0:
        w.obstacles.push_back(Rect{c, c + Vec2(rng.uniform(5.0, 80.0), rng.uniform(5.0, 80.0))});
        break;
      case 1:
        w.obstacles.push_back(Circle{c, rng.uniform(3.0, 40.0)});
        break;
      case 2:
        w.obstacles.push_back(Polygon({c, c + Vec2(rng.uniform(10.0, 60.0), rng.uniform(-20.0, 20.0)),
                                       c + Vec2(rng.uniform(-20.0, 40.0), rng.uniform(10.0, 60.0))}));
        break;
      default: {
        const double a = rng.uniform(20.0, 60.0), b = rng.uniform(20.0, 60.0), t = rng.uniform(4.0, 12.0);
        std::vector<Vec2> u{{0, 0}, {a, 0}, {a, b}, {a - t, b}, {a - t, t}, {t, t}, {t, b}, {0, b}};
        const int turns = static_cast<int>(rng.index(4));
        for (Vec2& v : u) {
          for (int q = 0; q < turns; ++q) v = Vec2(-v.y(), v.x());
          v += c;
        }
        w.obstacles.push_back(Polygon(u));
      }
    }
  }
  return w;
}

TEST_P(PaperMaps, MixedShapesSolveExactlyTheConnectedQueries) {
  int connected = 0, solved = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const World w = mixedRandomWorld(rng);
    const std::vector<Vec2> points = sampleFreePoints(w, 30, kRadius, 0.0, rng);
    const CollisionWorld collision(w);
    BugPlanner planner(PlannerContext{&collision, {{"variant", GetParam(), {}}}, 1});
    const FreeSpace& space = planner.freeSpace(kRadius);
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
      const Vec2 &s = points[i], &g = points[i + 1];
      const PlanResult r = checked(w, planner.plan({s, g, kRadius}, StopCondition{}), s, g);
      const int cs = space.componentOf(space.nearestFreePoint(s));
      const bool same = cs >= 0 && cs == space.componentOf(space.nearestFreePoint(g));
      connected += same ? 1 : 0;
      solved += r.solved() ? 1 : 0;
      if (!same) {
        EXPECT_EQ(r.status, PlanStatus::Trapped) << "seed " << seed << " query " << i;
      } else if (GetParam() != "bug0") {
        EXPECT_EQ(r.status, PlanStatus::ExactSolution) << "seed " << seed << " query " << i;
      }
    }
  }
  EXPECT_GT(connected, 150);
  RecordProperty("solved", solved);
}

INSTANTIATE_TEST_SUITE_P(Planners, PaperMaps, ::testing::Values("bug0", "bug1", "bug2", "tangent"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace rbso
