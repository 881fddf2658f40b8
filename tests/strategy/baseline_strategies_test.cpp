// The baseline strategies' update rules against their defining equations, computed here step by
// step with a generator seeded as the strategy's (same draws, same order), and every strategy in a
// mission with every kind of planner.
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/setup/mission_setup.hpp"
#include "rbso/strategy/baseline_strategies.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rbso {
namespace {

World openWorld(double side) {
  World w;
  w.bounds = {{0.0, 0.0}, {side, side}};
  return w;
}

StrategyContext contextOf(const CollisionChecker& c, ParamEntries params = {}, double reach = 100.0,
                          double capture = 10.0) {
  return {&c, 1.0, std::move(params), reach, capture};
}

SwarmView viewOf(std::vector<Vec2> positions, std::vector<Vec2> pbest, std::vector<double> pbestFitness,
                 std::vector<double> fitness) {
  SwarmView v;
  v.positions = std::move(positions);
  v.pbestPositions = std::move(pbest);
  v.pbestFitness = std::move(pbestFitness);
  v.fitness = std::move(fitness);
  for (std::size_t i = 0; i < v.positions.size(); ++i) v.robots.push_back(static_cast<int>(i));
  return v;
}

TEST(Pso, VelocityAndGoalFollowTheEquationsStepByStep) {
  const CollisionWorld c(openWorld(1000));
  PsoStrategy pso(contextOf(c, {{"max_step", "60", {}}}));
  const SwarmView v = viewOf({{500, 500}, {520, 480}, {300, 700}}, {{510, 505}, {600, 400}, {300, 700}},
                             {0.1, 0.3, 0.2}, {0, 0, 0});
  Rng rng(11), mine(11);
  // v <- w v + c1 r1 (pbest - x) + c2 r2 (gbest - x) per axis, gbest robot 1 (fitness 0.3), clamp 60.
  auto step = [&](Vec2 vel, int i) {
    for (int a = 0; a < 2; ++a) {
      const double r1 = mine.uniform(), r2 = mine.uniform();
      vel[a] = 0.7298 * vel[a] + 1.49618 * r1 * (v.pbestPositions[i][a] - v.positions[i][a]) +
               1.49618 * r2 * (v.pbestPositions[1][a] - v.positions[i][a]);
    }
    return vel.norm() > 60 ? Vec2(vel * (60 / vel.norm())) : vel;
  };
  const StrategyDecision d = pso.decide(v, rng);
  EXPECT_TRUE(d.assigned);
  ASSERT_EQ(d.goals.size(), 3u);
  std::vector<Vec2> velocity(3);
  for (int i = 0; i < 3; ++i) {
    const double vx = mine.uniform(-60, 60), vy = mine.uniform(-60, 60);  // the initial velocity
    velocity[i] = step(Vec2(vx, vy), i);
    EXPECT_NEAR((d.goals[i] - (v.positions[i] + velocity[i])).norm(), 0.0, 1e-12) << i;
  }
  // The second decision starts from the kept velocities: no new initial draws.
  const StrategyDecision e = pso.decide(v, rng);
  for (int i = 0; i < 3; ++i) {
    const Vec2 vel = step(velocity[i], i);
    EXPECT_NEAR((e.goals[i] - (v.positions[i] + vel)).norm(), 0.0, 1e-12) << i;
    EXPECT_LE((e.goals[i] - v.positions[i]).norm(), 60 + 1e-9);
  }
}

TEST(Pso, RingTopologyPullsTowardsTheBestOfTheRobotAndItsTwoNeighbours) {
  const CollisionWorld c(openWorld(1000));
  // No inertia, no cognitive pull, r2 < 1: the goal lies on the segment towards the ring best.
  PsoStrategy pso(
      contextOf(c, {{"topology", "ring", {}}, {"inertia", "0", {}}, {"cognitive", "0", {}}}, 1e6));
  const SwarmView v =
      viewOf({{100, 100}, {200, 100}, {300, 100}, {400, 100}},
             {{100, 100}, {200, 900}, {300, 100}, {400, 500}}, {0, 0.5, 0, 0.1}, {0, 0, 0, 0});
  Rng rng(3);
  const StrategyDecision d = pso.decide(v, rng);
  // robot 3's ring is {2, 3, 0}: best is itself (0.1), so it does not move towards robot 1.
  EXPECT_DOUBLE_EQ(d.goals[3].x(), 400.0);
  EXPECT_GE(d.goals[3].y(), 100.0);
  // robot 2's ring {1, 2, 3}: robot 1 (0.5), up and to the left of it.
  EXPECT_LE(d.goals[2].x(), 300.0);
  EXPECT_GE(d.goals[2].y(), 100.0);
}

TEST(Gso, LuciferinNeighboursRouletteAndRangeFollowThePaper) {
  const CollisionWorld c(openWorld(1000));
  GsoStrategy gso(contextOf(c, {{"sensor_range", "50", {}}, {"step", "3", {}}}));
  // Readings J = 0, 1, 2 for glowworms 0, 1, 2; 0 and 1 are 10 apart, 2 is 40 from 1, 30 from 0.
  const SwarmView v = viewOf({{100, 100}, {110, 100}, {100, 130}}, {{100, 100}, {110, 100}, {100, 130}},
                             {0, 1, 2}, {0, 1, 2});
  Rng rng(5), mine(5);
  const StrategyDecision d = gso.decide(v, rng);
  // l = 0.6 * 5 + 0.6 * J = 3, 3.6, 4.2. Glowworm 0 sees 1 and 2 (both brighter, within 50):
  // shares 0.6 and 1.2 of 1.8.
  const double u = mine.uniform() * 1.8;
  const Vec2 towards = u < 0.6 ? Vec2(110, 100) : Vec2(100, 130);
  const Vec2 expected0 = Vec2(100, 100) + 3.0 * (towards - Vec2(100, 100)).normalized();
  EXPECT_NEAR((d.goals[0] - expected0).norm(), 0.0, 1e-12);
  // Glowworm 1 sees only 2 (40 away, brighter): one draw, the only neighbour.
  mine.uniform();
  const Vec2 expected1 = Vec2(110, 100) + 3.0 * (Vec2(100, 130) - Vec2(110, 100)).normalized();
  EXPECT_NEAR((d.goals[1] - expected1).norm(), 0.0, 1e-12);
  // Glowworm 2 is the brightest: it explores a step of 3 in a uniform direction.
  const double heading = mine.uniform(0.0, 2.0 * M_PI);
  EXPECT_NEAR((d.goals[2] - (Vec2(100, 130) + 3.0 * Vec2(std::cos(heading), std::sin(heading)))).norm(), 0.0,
              1e-12);
  // Without exploring the brightest stays.
  GsoStrategy still(contextOf(c, {{"sensor_range", "50", {}}, {"step", "3", {}}, {"explore", "false", {}}}));
  Rng r2(5);
  EXPECT_EQ(still.decide(v, r2).goals[2], Vec2(100, 130));
}

TEST(Levy, StepsArePowerLawWithTheExponentAndCapped) {
  const CollisionWorld c(openWorld(1e6));
  LevyStrategy levy(contextOf(c, {{"min_step", "10", {}}, {"max_step", "1e5", {}}}));
  const Vec2 x(5e5, 5e5);
  const SwarmView v = viewOf({x}, {x}, {0}, {0});
  Rng rng(9), mine(9);
  const StrategyDecision d = levy.decide(v, rng);
  const double heading = mine.uniform(0.0, 2.0 * M_PI);
  const double u = 1.0 - mine.uniform();
  const double length = 10.0 * std::pow(u, -1.0);  // mu = 2: exponent -1 / (mu - 1) = -1
  EXPECT_NEAR((d.goals[0] - (x + std::min(1e5, length) * Vec2(std::cos(heading), std::sin(heading)))).norm(),
              0.0, 1e-6);
  // P(L > 2 l_min) = 2^-(mu - 1) = 0.5 and P(L > 10 l_min) = 0.1 for mu = 2 (20,000 draws).
  int above2 = 0, above10 = 0, capped = 0;
  for (int k = 0; k < 20000; ++k) {
    const double l = (levy.decide(v, rng).goals[0] - x).norm();
    above2 += l > 20.0;
    above10 += l > 100.0;
    capped += l > 1e5 - 1e-6;
    EXPECT_GE(l, 10.0 - 1e-9);
    EXPECT_LE(l, 1e5 + 1e-6);
  }
  EXPECT_NEAR(above2 / 20000.0, 0.5, 0.02);
  EXPECT_NEAR(above10 / 20000.0, 0.1, 0.01);
  EXPECT_NEAR(capped / 20000.0, 1e-4, 3e-4);  // P(L >= 1e4 l_min) = 1e-4
}

TEST(Sweep, StripsLanesAndWaypointsInBoustrophedonOrder) {
  const CollisionWorld c(openWorld(100));
  SweepStrategy sweep(contextOf(c, {}, 500.0, 10.0));  // lanes at most 20 apart, done within 5
  // Strips [0, 50] and [50, 100]: ceil(50 / 20) = 3 lanes each, 50 / 3 apart, half that in from
  // the edges, so every point is within 25 / 3 < 10 of a lane.
  const double w = 50.0 / 3.0;
  const Vec2 a0(0.5 * w, 1), a1(0.5 * w, 99), a2(1.5 * w, 99), a3(1.5 * w, 1), a4(2.5 * w, 1),
      a5(2.5 * w, 99);
  SwarmView v = viewOf({a0, {60, 50}}, {a0, {60, 50}}, {0, 0}, {0, 0});
  Rng rng(1);
  // Robot 0 starts on its first waypoint: done, on to the lane's top. Robot 1 heads for (50 + w/2, 1).
  StrategyDecision d = sweep.decide(v, rng);
  EXPECT_TRUE(d.assigned);
  EXPECT_NEAR((d.goals[0] - Vec2(a1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.goals[1] - Vec2(Vec2(50 + 0.5 * w, 1))).norm(), 0.0, 1e-12);
  // Robot 0 reaches it; robot 1 made progress (but is not there): on to a2, and still the same.
  v.positions = {a1 + Vec2(0, -2), {58, 20}};
  d = sweep.decide(v, rng);
  EXPECT_NEAR((d.goals[0] - Vec2(a2)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.goals[1] - Vec2(Vec2(50 + 0.5 * w, 1))).norm(), 0.0, 1e-12);
  // Neither moved: both give their waypoints up (blocked, or stuck).
  d = sweep.decide(v, rng);
  EXPECT_NEAR((d.goals[0] - Vec2(a3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((d.goals[1] - Vec2(Vec2(50 + 0.5 * w, 99))).norm(), 0.0, 1e-12);
  // Through the strip in boustrophedon order, then round again.
  for (const Vec2& next : {a4, a5, a0}) {
    v.positions = {d.goals[0], {60, 50}};
    d = sweep.decide(v, rng);
    EXPECT_NEAR((d.goals[0] - Vec2(next)).norm(), 0.0, 1e-12);
  }
}

// Every registered strategy (rbso, random_walk and the baselines).
std::vector<std::string> everyStrategy() {
  registerBuiltins();
  return strategyRegistry().names();
}

// Every strategy with every kind of planner: a short paper mission, collision-free, with the
// robots inside the bounds, and the same run twice.
class EveryStrategy : public ::testing::TestWithParam<std::tuple<std::string, const char*>> {};

TEST_P(EveryStrategy, RunsAShortPaperMissionWithEveryKindOfPlanner) {
  const auto [strategy, planner] = GetParam();
  auto once = [&] {
    MissionSetup setup(loadScenario(std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml",
                                    {{"strategy.name", strategy, {"test", 0}},
                                     {"planner.name", planner, {"test", 0}},
                                     {"mission.max_steps", "1200", {"test", 0}}}));
    return setup.run();
  };
  const RunRecord r = once();
  EXPECT_EQ(r.robotRobotCollisions, 0);
  EXPECT_EQ(r.robotObstacleCollisions, 0);
  EXPECT_GT(r.pathLengthTotal, 0.0);
  for (const Vec2& p : r.trajectory) {
    ASSERT_TRUE(p.x() >= 5.0 - 1e-9 && p.x() <= 995.0 + 1e-9 && p.y() >= 5.0 - 1e-9 && p.y() <= 995.0 + 1e-9);
  }
  EXPECT_EQ(once().trajectory, r.trajectory);
}

INSTANTIATE_TEST_SUITE_P(
    Baselines, EveryStrategy,
    ::testing::Combine(::testing::ValuesIn(everyStrategy()),
                       ::testing::Values("bug", "bug1", "tangent", "geodesic", "prm", "rrtconnect")),
    [](const auto& info) { return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param); });

// Every strategy with every registered planner (Bug variants, tangent, geodesic and each OMPL
// planner): a short mission of 4 robots and 3 targets on the paper map, collision-free, inside the
// bounds, the robots moving; the same run twice where the planner is deterministic.
std::vector<std::string> everyPlanner() {
  registerBuiltins();
  return plannerRegistry().names();
}

class EveryStrategyEveryPlanner : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(EveryStrategyEveryPlanner, RunsACollisionFreeMission) {
  const auto& [strategy, planner] = GetParam();
  std::vector<ParamEntry> overrides{
      {"strategy.name", strategy, {"test", 0}},  {"planner.name", planner, {"test", 0}},
      {"swarm.robots", "4", {"test", 0}},        {"targets.random", "3", {"test", 0}},
      {"mission.max_steps", "300", {"test", 0}}, {"mission.max_steps_per_iteration", "100", {"test", 0}}};
  const std::string scenario = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  bool deterministic = false;
  {
    MissionSetup probe(loadScenario(scenario, overrides));
    deterministic = probe.planner().caps().deterministic;
    // A deterministic planner is so while its iteration or roadmap budget, not a clock, ends its
    // runs: small budgets, and clocks far out of reach so that slow (sanitized) builds compare the
    // same runs. The others get 10 ms per query (anytime planners use all of it).
    for (const ParamInfo& info : probe.planner().params()) {
      std::string value;
      if (info.key == "time_limit" || info.key == "roadmap_time") value = deterministic ? "60" : "0.01";
      if (info.key == "iterations" && deterministic) value = "200";
      if (info.key == "roadmap_vertices") value = "300";
      if (!value.empty()) overrides.push_back({"planner." + info.key, value, {"test", 0}});
    }
  }
  MissionSetup setup(loadScenario(scenario, overrides));
  const RunRecord r = setup.run();
  EXPECT_EQ(r.robotRobotCollisions, 0);
  EXPECT_EQ(r.robotObstacleCollisions, 0);
  EXPECT_GT(r.pathLengthTotal, 0.0);
  for (const Vec2& p : r.trajectory) {
    ASSERT_TRUE(p.x() >= 5.0 - 1e-9 && p.x() <= 995.0 + 1e-9 && p.y() >= 5.0 - 1e-9 && p.y() <= 995.0 + 1e-9);
  }
  // The same setup twice (Strategy::reset() between missions) and a fresh one: the same run.
  if (deterministic) {
    EXPECT_EQ(setup.run().trajectory, r.trajectory);
    EXPECT_EQ(MissionSetup(loadScenario(scenario, overrides)).run().trajectory, r.trajectory);
  }
}

INSTANTIATE_TEST_SUITE_P(Baselines, EveryStrategyEveryPlanner,
                         ::testing::Combine(::testing::ValuesIn(everyStrategy()),
                                            ::testing::ValuesIn(everyPlanner())),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" + std::get<1>(info.param);
                         });

}  // namespace
}  // namespace rbso
