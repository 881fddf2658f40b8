// The planner contract kept by rbso::Planner's non-virtual plan() / planRows() / planPairs(): the
// checks happen in the base class, whatever the planner's solve() does.

#include "rbso/core/error.hpp"
#include "rbso/core/planner.hpp"

#include "exact_checker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace rbso {
namespace {

// A 100 x 100 world with a wall [40, 60] x [0, 80]: the straight line from (20, 20) to (80, 20)
// crosses it.
World wallWorld() {
  World w = test::openWorld(100.0);
  w.obstacles.push_back(Rect{{40.0, 0.0}, {60.0, 80.0}});
  return w;
}

// Answers every query with the straight segment and counts the calls. `broken` makes the path
// start elsewhere (a planner bug).
class StraightLine final : public Planner {
 public:
  explicit StraightLine(const CollisionChecker& checker) : Planner(&checker, "straight line") {}
  PlannerCaps caps() const override {
    PlannerCaps caps;
    caps.freeByConstruction = trusted;
    return caps;
  }
  std::vector<ParamInfo> params() const override { return {}; }
  bool trusted = false;  ///< claims freeByConstruction
  int solved = 0;
  int rowsCalls = 0;
  bool broken = false;

 protected:
  PlanResult solve(const PlanRequest& q, const StopCondition&) override {
    ++solved;
    PlanResult r;
    r.status = PlanStatus::ExactSolution;
    r.path = {broken ? q.goal : q.start, Vec2((q.start + q.goal) / 2.0), q.goal};
    r.length = -1.0;  // the base class sets the length
    return r;
  }
  std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                 const StopCondition& stop) override {
    ++rowsCalls;
    EXPECT_FALSE(request.starts.empty());
    EXPECT_FALSE(request.goals.empty());
    return Planner::solveRows(request, stop);
  }
};

TEST(PlannerContract, RefusesABadRadiusWithOneMessage) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  for (double r : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      (void)planner.plan({{20.0, 90.0}, {80.0, 90.0}, r}, {});
      ADD_FAILURE() << "radius " << r << " accepted";
    } catch (const GeometryError& e) {
      EXPECT_NE(std::string(e.what()).find("straight line: robot radius must be finite and >= 0"),
                std::string::npos)
          << e.what();
    }
    EXPECT_THROW((void)planner.planRows({{{20.0, 90.0}}, {{80.0, 90.0}}, r}, {}), GeometryError);
    EXPECT_THROW((void)planner.planPairs({{{20.0, 90.0}, {80.0, 90.0}, r}}, {}), GeometryError);
  }
  EXPECT_EQ(planner.solved, 0);
}

TEST(PlannerContract, InvalidStartsAndGoalsNeverReachThePlanner) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  const Vec2 free{20.0, 90.0}, inWall{50.0, 40.0}, outside{150.0, 50.0}, nan{std::nan(""), 1.0};
  for (const Vec2& bad : {inWall, outside, nan}) {
    const PlanResult s = planner.plan({bad, free, 2.0}, {});
    EXPECT_EQ(s.status, PlanStatus::InvalidStart);
    ASSERT_EQ(s.path.size(), 1u);
    const PlanResult g = planner.plan({free, bad, 2.0}, {});
    EXPECT_EQ(g.status, PlanStatus::InvalidGoal);
    ASSERT_EQ(g.path.size(), 1u);
    EXPECT_EQ(g.path[0], free);
    EXPECT_EQ(g.length, 0.0);
  }
  EXPECT_EQ(planner.solved, 0);
  // A start whose disc reaches into the wall is invalid for that radius only.
  EXPECT_EQ(planner.plan({{38.0, 90.0}, {20.0, 90.0}, 0.0}, {}).status, PlanStatus::ExactSolution);
  EXPECT_EQ(planner.plan({{38.0, 50.0}, {20.0, 90.0}, 3.0}, {}).status, PlanStatus::InvalidStart);
}

TEST(PlannerContract, ReturnedPathsAreCutBeforeTheirFirstBlockedSegment) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  // Through the wall: the middle point (50, 20) lies in it, so the first segment is blocked.
  const PlanResult r = planner.plan({{20.0, 20.0}, {80.0, 20.0}, 1.0}, {});
  EXPECT_EQ(r.status, PlanStatus::ApproximateSolution);
  ASSERT_EQ(r.path.size(), 1u);
  EXPECT_EQ(r.length, 0.0);
  // Above the wall: untouched, exact, with the polyline's length.
  const PlanResult ok = planner.plan({{20.0, 90.0}, {80.0, 90.0}, 1.0}, {});
  EXPECT_EQ(ok.status, PlanStatus::ExactSolution);
  ASSERT_EQ(ok.path.size(), 3u);
  EXPECT_DOUBLE_EQ(ok.length, 60.0);
  EXPECT_GE(ok.planningTime, 0.0);
  EXPECT_TRUE(test::pathClear(checker.world(), ok.path, 1.0));
}

TEST(PlannerContract, APathThatDoesNotStartAtTheStartIsAPlannerBug) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  planner.broken = true;
  EXPECT_THROW((void)planner.plan({{20.0, 90.0}, {80.0, 90.0}, 1.0}, {}), Error);
}

// freeByConstruction (Bug, geodesic) skips only the segment re-check; the start check stays.
TEST(PlannerContract, FreeByConstructionSkipsOnlyTheSegmentReCheck) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  planner.trusted = true;
  const PlanResult r = planner.plan({{20.0, 20.0}, {80.0, 20.0}, 1.0}, {});
  EXPECT_EQ(r.status, PlanStatus::ExactSolution);
  EXPECT_EQ(r.path.size(), 3u);
  EXPECT_DOUBLE_EQ(r.length, 60.0);
  planner.broken = true;
  EXPECT_THROW((void)planner.plan({{20.0, 90.0}, {80.0, 90.0}, 1.0}, {}), Error);
}

TEST(PlannerContract, RowsAndPairsAnswerAsPlanDoesPerQuery) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  const std::vector<Vec2> starts{{20.0, 90.0}, {50.0, 40.0}, {20.0, 20.0}};  // the second in the wall
  const std::vector<Vec2> goals{
      {80.0, 90.0}, {150.0, 0.0}, {80.0, 20.0}, {30.0, 95.0}};  // the second outside
  const auto rows = planner.planRows({starts, goals, 1.0}, {});
  EXPECT_EQ(planner.rowsCalls, 1);
  EXPECT_EQ(planner.solved, 2 * 3);  // valid starts x valid goals only
  ASSERT_EQ(rows.size(), starts.size());
  std::vector<PlanRequest> pairs;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    ASSERT_EQ(rows[i].size(), goals.size());
    for (std::size_t j = 0; j < goals.size(); ++j) {
      const PlanResult single = planner.plan({starts[i], goals[j], 1.0}, {});
      EXPECT_EQ(rows[i][j].status, single.status) << i << "," << j;
      EXPECT_EQ(rows[i][j].path, single.path) << i << "," << j;
      EXPECT_DOUBLE_EQ(rows[i][j].length, single.length);
      EXPECT_GT(rows[i][j].planningTime, 0.0);
      pairs.push_back({starts[i], goals[j], 1.0});
    }
  }
  EXPECT_EQ(rows[1][0].status, PlanStatus::InvalidStart);
  EXPECT_EQ(rows[0][1].status, PlanStatus::InvalidGoal);
  EXPECT_EQ(rows[2][2].status, PlanStatus::ApproximateSolution);  // through the wall, cut
  const auto batch = planner.planPairs(pairs, {});
  ASSERT_EQ(batch.size(), pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_EQ(batch[k].status, rows[k / goals.size()][k % goals.size()].status) << k;
    EXPECT_EQ(batch[k].path, rows[k / goals.size()][k % goals.size()].path) << k;
  }
}

// Each distinct (endpoint, radius) is checked once per planner: a lazy allocation asks for the
// same starts and goals in thousands of pairs. The verdicts are those of fresh checks.
TEST(PlannerContract, EachEndpointIsCheckedOnceAndAnsweredAsAFreshCheckWould) {
  test::ExactChecker checker(wallWorld());
  StraightLine planner(checker);
  const std::vector<Vec2> starts{{20.0, 90.0}, {50.0, 40.0}, {20.0, 20.0}, {38.0, 50.0}};
  const std::vector<Vec2> goals{{80.0, 90.0}, {150.0, 0.0}, {80.0, 20.0}, {30.0, 95.0}, {62.0, 50.0}};
  std::vector<PlanRequest> pairs;
  for (double r : {1.0, 3.0}) {
    for (const Vec2& s : starts)
      for (const Vec2& g : goals) pairs.push_back({s, g, r});
  }
  const auto first = planner.planPairs(pairs, {});
  // A start is checked once per radius; a goal only when its start was free.
  const long checks = checker.discQueries;
  EXPECT_LE(checks, 2 * static_cast<long>(starts.size() + goals.size()));
  const auto again = planner.planPairs(pairs, {});
  EXPECT_EQ(checker.discQueries, checks);  // nothing checked twice
  test::ExactChecker freshChecker(wallWorld());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const bool startFree = freshChecker.discFree(pairs[k].start, pairs[k].robotRadius);
    const bool goalFree = freshChecker.discFree(pairs[k].goal, pairs[k].robotRadius);
    const PlanStatus expected = !startFree  ? PlanStatus::InvalidStart
                                : !goalFree ? PlanStatus::InvalidGoal
                                            : first[k].status;
    EXPECT_EQ(first[k].status, expected) << k;
    EXPECT_EQ(again[k].status, first[k].status) << k;
    EXPECT_EQ(again[k].path, first[k].path) << k;
  }
  // (38, 50) is free for radius 1 and reaches into the wall for 3: one verdict per radius.
  EXPECT_NE(first[3 * goals.size()].status, PlanStatus::InvalidStart);
  EXPECT_EQ(first[(starts.size() + 3) * goals.size()].status, PlanStatus::InvalidStart);
}

}  // namespace
}  // namespace rbso
