#include "rbso/allocation/cost_models.hpp"
#include "rbso/allocation/hungarian.hpp"

#include "fake_components.hpp"

#include "rbso/core/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace rbso {
namespace {

using testutil::FakeChecker;
using testutil::FakePlanner;

const std::vector<Vec2> kStarts = {{100.0, 100.0}, {500.0, 500.0}, {900.0, 100.0}};
const std::vector<Vec2> kGoals = {{100.0, 900.0}, {300.0, 300.0}, {800.0, 800.0}, {600.0, 200.0}};

struct Fixture {
  FakeChecker checker;
  FakePlanner planner;
  CostModelContext context() { return {&planner, &checker, {}}; }
};

TEST(CostModelPathLength, PricesEveryPairByItsPlannedPathAndKeepsThePlans) {
  Fixture f;
  f.planner.failures = {{kGoals[1], PlanStatus::ApproximateSolution}, {kGoals[3], PlanStatus::InvalidGoal}};
  PathLengthCostModel model(f.context());
  const double penalty = unreachablePenalty(f.checker.world());
  EXPECT_DOUBLE_EQ(model.penalty(), penalty);

  const CostTable table = model.costs(kStarts, kGoals, 5.0);
  ASSERT_EQ(table.costs.rows, 3);
  ASSERT_EQ(table.costs.cols, 4);
  EXPECT_EQ(table.queries, 12);
  EXPECT_EQ(table.failures, 6);
  EXPECT_GE(table.planningTime, 0.0);
  EXPECT_TRUE(std::isfinite(table.planningTime));
  ASSERT_EQ(table.plans.size(), 12u);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      SCOPED_TRACE("robot " + std::to_string(r) + ", goal " + std::to_string(c));
      const double straight = (kGoals[c] - kStarts[r]).norm();
      const double cost = table.costs(r, c);
      EXPECT_TRUE(std::isfinite(cost));
      if (c == 1) {
        EXPECT_NEAR(cost, penalty + straight / 2, 1e-9);  // penalty + what remains after the approximate path
      } else if (c == 3) {
        EXPECT_NEAR(cost, penalty + straight, 1e-9);  // nothing planned: the whole distance remains
      } else {
        EXPECT_NEAR(cost, straight, 1e-9);
      }
      const PlanResult* plan = table.plan(r, c);
      ASSERT_NE(plan, nullptr);
      EXPECT_EQ(plan->solved(), c == 0 || c == 2);
      EXPECT_EQ(plan->path.front(), kStarts[r]);
      if (plan->solved()) {
        EXPECT_EQ(plan->path.back(), kGoals[c]);
      }
      EXPECT_DOUBLE_EQ(plan->planningTime, 0.25);  // the planner's result, kept as it came
    }
  }
}

TEST(CostModelPathLength, PlansRowByRowWithTheRobotRadius) {
  Fixture f;
  PathLengthCostModel model(f.context());
  model.costs(kStarts, kGoals, 7.5);
  ASSERT_EQ(f.planner.requests.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(f.planner.requests[k].start, kStarts[k / 4]);
    EXPECT_EQ(f.planner.requests[k].goal, kGoals[k % 4]);
    EXPECT_DOUBLE_EQ(f.planner.requests[k].robotRadius, 7.5);
  }
}

TEST(CostModelPathLength, ThePenaltyExceedsEveryPathInTheMapAndTrappedRobotsStillRankGoals) {
  Fixture f;
  f.planner.failures = {{kGoals[0], PlanStatus::Trapped},
                        {kGoals[1], PlanStatus::Trapped},
                        {kGoals[2], PlanStatus::Timeout},
                        {kGoals[3], PlanStatus::InvalidStart}};
  PathLengthCostModel model(f.context());
  const CostTable table = model.costs(kStarts, kGoals, 5.0);
  EXPECT_EQ(table.failures, 12);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_GT(table.costs(r, c), std::hypot(1000.0, 1000.0) * 100);
      EXPECT_LT(table.costs(r, c), std::numeric_limits<double>::max());
    }
  }
  // Among failures the nearer goal is cheaper.
  EXPECT_LT(table.costs(0, 1), table.costs(0, 2));
}

TEST(CostModelPathLength, TheAssignedPairsCarryThePathsToDrive) {
  Fixture f;
  f.planner.failures = {{kGoals[1], PlanStatus::Trapped}};
  PathLengthCostModel model(f.context());
  const CostTable table = model.costs(kStarts, kGoals, 5.0);
  const std::vector<int> assignment = solveHungarian(table.costs);
  ASSERT_EQ(assignment.size(), 3u);
  for (int r = 0; r < 3; ++r) {
    ASSERT_GE(assignment[r], 0);
    EXPECT_NE(assignment[r], 1);  // three reachable goals remain: nobody takes the unreachable one
    const PlanResult* plan = table.plan(r, assignment[r]);
    ASSERT_NE(plan, nullptr);
    EXPECT_TRUE(plan->solved());
    EXPECT_DOUBLE_EQ(plan->length, table.costs(r, assignment[r]));
  }
  EXPECT_EQ(f.planner.requests.size(), 12u);  // and nothing more was planned
}

TEST(CostModelPathLength, HandlesNoRobotsOrNoGoals) {
  Fixture f;
  PathLengthCostModel model(f.context());
  const CostTable none = model.costs({}, kGoals, 5.0);
  EXPECT_EQ(none.costs.rows, 0);
  EXPECT_EQ(none.costs.cols, 4);
  EXPECT_EQ(none.queries, 0);
  const CostTable noGoals = model.costs(kStarts, {}, 5.0);
  EXPECT_EQ(noGoals.costs.rows, 3);
  EXPECT_EQ(noGoals.costs.cols, 0);
  EXPECT_TRUE(f.planner.requests.empty());
}

TEST(CostModelPathLength, RefusesMissingComponentsParametersAndBadInput) {
  Fixture f;
  EXPECT_THROW(PathLengthCostModel({nullptr, &f.checker, {}}), Error);
  EXPECT_THROW(PathLengthCostModel({&f.planner, nullptr, {}}), Error);
  CostModelContext withParam = f.context();
  withParam.params = {{"horizon", "3", {"scenario.yaml", 12}}};
  try {
    PathLengthCostModel model(withParam);
    ADD_FAILURE() << "an unknown parameter was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario.yaml:12: allocation.horizon"), std::string::npos)
        << e.what();
  }

  PathLengthCostModel model(f.context());
  EXPECT_THROW(model.costs(kStarts, kGoals, 0.0), Error);
  EXPECT_THROW(model.costs(kStarts, kGoals, std::nan("")), Error);
  EXPECT_THROW(model.costs({{std::nan(""), 1.0}}, kGoals, 5.0), Error);
  EXPECT_THROW(model.costs(kStarts, {{1.0, INFINITY}}, 5.0), Error);

  // Refined bounds check the points their cells name (the lazy allocator asks a few cells at a time).
  const std::vector<Vec2> starts = {kStarts[0], {std::nan(""), 1.0}};
  const std::vector<Vec2> goals = {kGoals[0], {1.0, INFINITY}};
  EXPECT_EQ(model.refinedBounds(starts, goals, {{0, 0}}, 5.0).size(), 1u);
  for (const auto& [cell, message] :
       std::vector<std::pair<MatrixCell, std::string>>{{{1, 0}, "start 1 is not finite"},
                                                       {{0, 1}, "goal 1 is not finite"},
                                                       {{2, 0}, "outside the 2 x 2"}}) {
    try {
      model.refinedBounds(starts, goals, {{0, 0}, cell}, 5.0);
      ADD_FAILURE() << message << ": accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(model.refinedBounds(starts, goals, {{0, 0}}, 0.0), Error);
}

// A planner with a bug: its path does not start at the start. The planner contract (Planner's
// base class) turns that into an Error, which the cost model passes on.
class BrokenPlanner final : public Planner {
 public:
  explicit BrokenPlanner(const CollisionChecker& checker) : Planner(&checker, "broken planner") {}
  PlannerCaps caps() const override { return {}; }
  std::vector<ParamInfo> params() const override { return {}; }

 protected:
  PlanResult solve(const PlanRequest& request, const StopCondition&) override {
    PlanResult result;
    result.status = PlanStatus::ExactSolution;
    result.path = {request.goal};
    return result;
  }
};

TEST(CostModelPathLength, APlannerBugIsAnError) {
  FakeChecker checker;
  BrokenPlanner planner(checker);
  PathLengthCostModel model({&planner, &checker, {}});
  EXPECT_THROW(model.costs(kStarts, kGoals, 5.0), Error);
}

TEST(CostModelEuclidean, MatchesTheNormsAndPlansNothing) {
  Fixture f;
  EuclideanCostModel model(f.context());
  const CostTable table = model.costs(kStarts, kGoals, 5.0);
  ASSERT_EQ(table.costs.rows, 3);
  ASSERT_EQ(table.costs.cols, 4);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_DOUBLE_EQ(table.costs(r, c), (kGoals[c] - kStarts[r]).norm());
      EXPECT_EQ(table.plan(r, c), nullptr);
    }
  }
  EXPECT_TRUE(table.plans.empty());
  EXPECT_EQ(table.queries, 0);
  EXPECT_EQ(table.failures, 0);
  EXPECT_EQ(table.planningTime, 0.0);
  EXPECT_TRUE(f.planner.requests.empty());
}

TEST(CostModelEuclidean, RefusesParametersAndNonFinitePoints) {
  CostModelContext withParam;
  withParam.params = {{"cost", "euclidean", {"scenario.yaml", 4}}};  // the engine strips `cost`
  EXPECT_THROW(EuclideanCostModel{withParam}, ConfigError);
  EXPECT_THROW(EuclideanCostModel().costs({{0.0, NAN}}, kGoals, 5.0), Error);
}

}  // namespace
}  // namespace rbso
