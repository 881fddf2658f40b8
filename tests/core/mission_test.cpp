// The mission engine with small scripted components, so every expectation can be hand-derived.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/engine/mission.hpp"
#include "rbso/formats/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rbso {
namespace {

// Straight line from start to goal when the swept disc is free; otherwise stays put.
class StraightPlanner : public Planner {
 public:
  explicit StraightPlanner(const CollisionChecker& c) : Planner(&c, "straight planner"), collision_(c) {}
  PlannerCaps caps() const override { return {}; }
  std::vector<ParamInfo> params() const override { return {}; }
  int queries = 0;

 protected:
  PlanResult solve(const PlanRequest& q, const StopCondition&) override {
    PlanResult r;
    ++queries;
    if (collision_.sweptDiscFree(q.start, q.goal, q.robotRadius)) {
      r.status = PlanStatus::ExactSolution;
      r.path = {q.start, q.goal};
    } else {
      r.status = PlanStatus::Trapped;
      r.path = {q.start};
    }
    return r;
  }

 private:
  const CollisionChecker& collision_;
};

class EuclideanCosts : public CostModel {
 public:
  CostTable costs(const std::vector<Vec2>& s, const std::vector<Vec2>& g, double) override {
    CostTable t;
    t.costs = CostMatrix(static_cast<int>(s.size()), static_cast<int>(g.size()));
    for (int i = 0; i < t.costs.rows; ++i)
      for (int j = 0; j < t.costs.cols; ++j) t.costs(i, j) = (s[i] - g[j]).norm();
    return t;
  }
};

class IdentityAssigner : public Assigner {
 public:
  std::vector<int> assign(const CostMatrix& c) override {
    std::vector<int> a(static_cast<std::size_t>(c.rows));
    for (int i = 0; i < c.rows; ++i) a[i] = i < c.cols ? i : -1;
    return a;
  }
};

// The same goals every iteration.
class FixedGoals : public Strategy {
 public:
  explicit FixedGoals(std::vector<Vec2> goals) : goals_(std::move(goals)) {}
  StrategyDecision decide(const SwarmView& view, Rng&) override {
    views.push_back(view);
    StrategyDecision d;
    d.goals = goals_;
    return d;
  }
  std::vector<ParamInfo> params() const override { return {}; }
  std::vector<SwarmView> views;

 private:
  std::vector<Vec2> goals_;
};

struct Harness {
  Scenario scenario;
  std::unique_ptr<CollisionWorld> collision;
  std::unique_ptr<StraightPlanner> planner;
  EuclideanCosts costs;
  IdentityAssigner assigner;
  std::unique_ptr<FixedGoals> strategy;

  Harness(const std::string& yaml, std::vector<Vec2> goals) : scenario(parseScenario(yaml, "test.yaml")) {
    collision = std::make_unique<CollisionWorld>(scenario.world);
    planner = std::make_unique<StraightPlanner>(*collision);
    strategy = std::make_unique<FixedGoals>(std::move(goals));
  }
  RunRecord run(MissionOptions options = {}) {
    return runMission(scenario, {strategy.get(), &costs, &assigner, planner.get(), collision.get()}, options);
  }
};

TEST(Mission, CapturesATargetWhenTheRobotComesWithinEpsilon) {
  // Speed 10 and dt 0.1: 1 unit per step. The robot starts 50 units from the target and captures
  // it once within 10: after 40 steps. That was the only target, so the mission ends there.
  Harness h(R"(map: {bounds: {min: [0, 0], max: [300, 100]}}
swarm: {robots: 1, start: {positions: [[50, 50]]}}
targets: [[100, 50]]
)",
            {{250, 50}});
  const RunRecord r = h.run();
  ASSERT_EQ(r.captures.size(), 1u);
  EXPECT_EQ(r.captures[0].step, 40);
  EXPECT_EQ(r.captures[0].robot, 0);
  EXPECT_EQ(r.captures[0].target, 0);
  EXPECT_NEAR(r.captures[0].position.x(), 90.0, 1e-9);
  EXPECT_EQ(r.steps, 40);
  EXPECT_NEAR(r.pathLengthTotal, 40.0, 1e-9);
  ASSERT_EQ(r.trajectory.size(), 41u);  // steps 0..40, one robot
  EXPECT_EQ(r.stepOfCapture(1), 40);
}

// A signal so steep that it is 0 in doubles at the capture distance (exp(-10 / 0.05^2)): the
// capture does not depend on reading it (the mission skips the capture search only where a
// target in reach would be heard).
TEST(Mission, CapturesATargetWhoseSignalUnderflowsAtEpsilon) {
  Harness h(R"(map: {bounds: {min: [0, 0], max: [300, 100]}}
swarm: {robots: 1, start: {positions: [[50, 50]]}}
targets: [[100, 50]]
signal: {a: 0.05}
)",
            {{250, 50}});
  const RunRecord r = h.run();
  ASSERT_EQ(r.captures.size(), 1u);
  EXPECT_EQ(r.captures[0].step, 40);
  EXPECT_NEAR(r.captures[0].position.x(), 90.0, 1e-9);
}

// The capacity check before placement: 15 discs of radius 10 (4,712 units^2) cannot take 90% of
// the 4,000 units^2 the obstacle leaves; 2 of them pass it and are placed, also when the obstacle
// is listed twice (the obstacles' total area then exceeds what they cover).
TEST(Mission, ASwarmThatCannotFitIsAClearErrorBeforePlacement) {
  const std::string map =
      R"(map: {bounds: {min: [0, 0], max: [100, 100]}, obstacles: [{rect: {min: [40, 0], max: [100, 100]}}]}
targets: [[20, 50]]
)";
  Harness tooMany("swarm: {robots: 15, radius: 10}\n" + map, {{20, 20}});
  try {
    tooMany.run();
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot fit in the free space"), std::string::npos) << e.what();
  }
  Harness few("swarm: {robots: 2, radius: 10}\n" + map, {{20, 20}, {20, 80}});
  EXPECT_EQ(few.run().robotStarts.size(), 2u);
  Harness twice(R"(swarm: {robots: 2, radius: 10}
map: {bounds: {min: [0, 0], max: [100, 100]}, obstacles: [{rect: {min: [40, 0], max: [100, 100]}}, {rect: {min: [40, 0], max: [100, 100]}}]}
targets: [[20, 50]]
)",
                {{20, 20}, {20, 80}});
  EXPECT_EQ(twice.run().robotStarts.size(), 2u);
}

TEST(Mission, IterationsLastAtMostMsStepsAndTheMissionAtMostTg) {
  Harness h(R"(map: {bounds: {min: [0, 0], max: [1000, 100]}}
swarm: {robots: 1, start: {positions: [[20, 50]]}}
targets: [[900, 50]]
mission: {max_steps: 95, max_steps_per_iteration: 10}
)",
            {{700, 50}});
  std::vector<int> starts;
  MissionOptions options;
  options.onIteration = [&](const IterationRecord& it) { starts.push_back(it.step); };
  const RunRecord r = h.run(options);
  EXPECT_EQ(r.steps, 95);
  EXPECT_EQ(r.iterations, 10);
  ASSERT_EQ(starts.size(), 10u);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(starts[k], 10 * k);
  EXPECT_TRUE(r.captures.empty());
}

TEST(Mission, HandledTargetsStopBroadcastingAndTheirPbestResets) {
  // Robot 0 passes target 0 and captures it in iteration 0; robot 1 only ever reads target 0's
  // signal from afar. At the end of iteration 0 the target falls silent, so robot 1's pbest,
  // sourced from it, resets to its current reading (0: no other target in range).
  Harness h(R"(map: {bounds: {min: [0, 0], max: [1000, 400]}}
swarm: {robots: 2, start: {positions: [[100, 100], [100, 180]]}}
targets: [[150, 100], [900, 350]]
mission: {max_steps: 300, max_steps_per_iteration: 100}
)",
            {{400, 100}, {100, 181}});
  const RunRecord r = h.run();
  ASSERT_GE(h.strategy->views.size(), 2u);
  const SwarmView& first = h.strategy->views[0];
  const SwarmView& second = h.strategy->views[1];
  EXPECT_GT(first.pbestFitness[1], 0.0);   // 80 units from target 0: inside R = 100
  EXPECT_EQ(second.pbestFitness[1], 0.0);  // target 0 is silent now
  EXPECT_EQ(second.pbestPositions[1], second.positions[1]);
  ASSERT_FALSE(r.captures.empty());
  EXPECT_EQ(r.captures[0].target, 0);
  EXPECT_EQ(r.captures[0].robot, 0);
}

TEST(Mission, HeadOnRobotsNeverOverlapAndAreReportedStuck) {
  Harness h(R"(map: {bounds: {min: [0, 0], max: [400, 100]}}
swarm: {robots: 2, start: {positions: [[100, 50], [300, 50]]}}
targets: [[390, 90]]
mission: {max_steps: 400, max_steps_per_iteration: 200}
)",
            {{300, 50}, {100, 50}});
  const RunRecord r = h.run();
  ASSERT_EQ(r.trajectory.size() % 2, 0u);
  double closest = 1e9;
  for (std::size_t k = 0; k < r.trajectory.size(); k += 2) {
    closest = std::min(closest, (r.trajectory[k] - r.trajectory[k + 1]).norm());
  }
  EXPECT_GE(closest, 10.0 - 1e-9);  // 2 r
  EXPECT_LT(closest, 10.5);         // they did close in before stopping
  EXPECT_GT(r.stuckEvents, 0);
  EXPECT_EQ(r.robotRobotCollisions, 0);
}

TEST(Mission, SameScenarioGivesTheSameRun) {
  const char* yaml =
      R"(map: {bounds: {min: [0, 0], max: [500, 500]}, obstacles: [{rect: {min: [200, 200], max: [260, 260]}}]}
seed: 4
swarm: {robots: 3}
targets: {random: 3}
mission: {max_steps: 600, max_steps_per_iteration: 150}
)";
  Harness a(yaml, {{50, 50}, {450, 450}, {50, 450}});
  Harness b(yaml, {{50, 50}, {450, 450}, {50, 450}});
  const RunRecord ra = a.run(), rb = b.run();
  EXPECT_EQ(ra.trajectory, rb.trajectory);
  EXPECT_EQ(ra.steps, rb.steps);
  EXPECT_EQ(ra.targets, rb.targets);
}

// Claims its paths free by construction but draws a straight line through anything: the engine
// takes a planned path as the contract certified it, so only the obstacle count can tell.
class ThroughWallsPlanner : public Planner {
 public:
  explicit ThroughWallsPlanner(const CollisionChecker& c) : Planner(&c, "through-walls planner") {}
  PlannerCaps caps() const override {
    PlannerCaps caps;
    caps.freeByConstruction = true;
    return caps;
  }
  std::vector<ParamInfo> params() const override { return {}; }

 protected:
  PlanResult solve(const PlanRequest& q, const StopCondition&) override {
    PlanResult r;
    r.status = PlanStatus::ExactSolution;
    r.path = {q.start, q.goal};
    return r;
  }
};

// The harness's mission with `planner` on a thread budget of `threads`.
RunRecord runOnBudget(Harness& h, Planner& planner, std::size_t threads) {
  setThreadBudget(threads);
  const RunRecord r =
      runMission(h.scenario, {h.strategy.get(), &h.costs, &h.assigner, &planner, h.collision.get()}, {});
  setThreadBudget(0);
  return r;
}

// The recorded positions whose disc overlaps an obstacle, by the collision world's exact test.
int overlappingPositions(const Harness& h, const RunRecord& r) {
  int overlapping = 0;
  for (const Vec2& p : r.trajectory) overlapping += h.collision->discFree(p, 5.0) ? 0 : 1;
  return overlapping;
}

TEST(Mission, MovesFollowThePlannedPathAndTheObstacleCountReportsAPlannerThatBrokeTheContract) {
  // A wall x in [100, 120] between the robot (x = 50) and its goal (x = 250); robot radius 5 (the
  // default), 1 unit a step. The robot drives straight through it: its disc overlaps the wall
  // while its centre is within (95, 125), steps 46 to 74, 29 positions.
  Harness h(
      R"(map: {bounds: {min: [0, 0], max: [300, 100]}, obstacles: [{rect: {min: [100, 0], max: [120, 100]}}]}
swarm: {robots: 1, start: {positions: [[50, 50]]}}
targets: [[290, 90]]
mission: {max_steps: 100, max_steps_per_iteration: 100}
)",
      {{250, 50}});
  ThroughWallsPlanner planner(*h.collision);
  // One robot: the mission counts on its own thread (its ring of 64 steps fills, and it counts the
  // oldest itself), whatever the budget.
  for (const std::size_t threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    const RunRecord r = runOnBudget(h, planner, threads);
    ASSERT_EQ(r.trajectory.size(), 101u);
    EXPECT_NEAR(r.trajectory.back().x(), 150.0, 1e-9);
    EXPECT_EQ(r.robotObstacleCollisions, 29);
    EXPECT_EQ(overlappingPositions(h, r), 29);
  }
}

// From 64 robots on the count runs on a second thread beside the moves (mission.cpp): 64 robots
// driving through the wall of the test above, 20 units apart, each overlapping it at 29 positions.
std::unique_ptr<Harness> sixtyFourThroughTheWall() {
  std::string positions;
  std::vector<Vec2> goals;
  for (int k = 0; k < 64; ++k) {
    positions += (k > 0 ? ", [50, " : "[50, ") + std::to_string(10 + 20 * k) + "]";
    goals.emplace_back(250.0, 10.0 + 20.0 * k);
  }
  return std::make_unique<Harness>(
      R"(map: {bounds: {min: [0, 0], max: [300, 1290]}, obstacles: [{rect: {min: [100, 0], max: [120, 1290]}}]}
swarm: {robots: 64, start: {positions: [)" +
          positions + R"(]}}
targets: [[290, 1285]]
mission: {max_steps: 100, max_steps_per_iteration: 100}
)",
      goals);
}

TEST(Mission, TheObstacleCountBesideTheMovesIsTheCountOfEveryRobotStep) {
  const auto expectCounted = [](const Harness& h, const RunRecord& r) {
    ASSERT_EQ(r.trajectory.size(), 101u * 64u);
    EXPECT_EQ(overlappingPositions(h, r), 29 * 64);
    EXPECT_EQ(r.robotObstacleCollisions, 29 * 64);
    EXPECT_EQ(r.robotRobotCollisions, 0);
  };
  // One thread: the mission counts each step itself; two and three: beside the moves.
  const std::unique_ptr<Harness> h = sixtyFourThroughTheWall();
  ThroughWallsPlanner planner(*h->collision);
  for (const std::size_t threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    expectCounted(*h, runOnBudget(*h, planner, threads));
  }
  // Two missions at once, each on a budget of 2: a mission that finds the pool's helpers busy runs
  // its count after its moves, counting the oldest steps itself whenever the ring of 64 fills.
  std::vector<std::unique_ptr<Harness>> harnesses;
  std::vector<std::unique_ptr<ThroughWallsPlanner>> planners;
  std::vector<RunRecord> records(2);
  for (int k = 0; k < 2; ++k) {
    harnesses.push_back(sixtyFourThroughTheWall());
    planners.push_back(std::make_unique<ThroughWallsPlanner>(*harnesses.back()->collision));
  }
  setThreadBudget(2);
  parallelFor(2, 2, [&](std::size_t k) { records[k] = runOnBudget(*harnesses[k], *planners[k], 2); });
  setThreadBudget(0);
  for (int k = 0; k < 2; ++k) expectCounted(*harnesses[k], records[k]);
}

// Hands robot k the plan of robot k + 1 (rows swapped): a plan that does not start at its robot.
class SwappedPlansAllocator : public Allocator {
 public:
  Allocation allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals, double) override {
    Allocation a;
    const int rows = static_cast<int>(starts.size()), cols = static_cast<int>(goals.size());
    a.costs = CostMatrix(rows, cols);
    a.exact.assign(static_cast<std::size_t>(rows * cols), 1);
    for (int k = 0; k < rows; ++k) {
      a.assignment.push_back(k);
      PlanResult plan;
      plan.status = PlanStatus::ExactSolution;
      plan.path = {starts[static_cast<std::size_t>((k + 1) % rows)], goals[static_cast<std::size_t>(k)]};
      a.plans.push_back(plan);
    }
    return a;
  }
};

TEST(Mission, RefusesAnAllocatorPlanThatDoesNotStartAtItsRobot) {
  Harness h(R"(map: {bounds: {min: [0, 0], max: [300, 100]}}
swarm: {robots: 2, start: {positions: [[50, 30], [50, 70]]}}
targets: [[290, 90]]
mission: {max_steps: 50, max_steps_per_iteration: 50}
)",
            {{250, 30}, {250, 70}});
  SwappedPlansAllocator allocator;
  MissionComponents c{h.strategy.get(), &h.costs, &h.assigner, h.planner.get(), h.collision.get()};
  c.allocator = &allocator;
  try {
    (void)runMission(h.scenario, c, {});
    ADD_FAILURE() << "a plan from another robot's position was driven";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not start at the robot's position"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rbso
