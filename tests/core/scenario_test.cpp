#include "rbso/core/error.hpp"
#include "rbso/formats/scenario.hpp"

#include <gtest/gtest.h>

namespace rbso {
namespace {

const char* kScenario = R"(map:
  bounds: {min: [0, 0], max: [500, 400]}
  obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]
seed: 7
swarm: {robots: 4, radius: 3, speed: 8, start: {around: [50, 50], spread: 20}}
targets: [[300, 300], [450, 50]]
signal: {a: 12, influence_radius: 80, capture_distance: 6, combine: sum}
mission: {dt: 0.05, max_steps: 1000, max_steps_per_iteration: 100}
strategy: {name: rbso, p_one: 0.3}
planner: {name: rrtstar, time_limit: 0.05}
allocation: {solver: hungarian, cost: euclidean}
)";

// Switching a component by name replaces its section: the file's keys were the old component's.
TEST(Scenario, ANameOverrideReplacesTheSectionAndKeepsTheOverridesKeys) {
  auto with = [](std::vector<ParamEntry> o) { return parseScenario(kScenario, "s.yaml", o); };
  const Scenario walk = with({{"strategy.name", "random_walk", {"--set", 0}}});
  EXPECT_EQ(walk.strategy.name, "random_walk");
  EXPECT_TRUE(walk.strategy.params.empty());  // p_one was rbso's
  for (const auto& order : {std::vector<ParamEntry>{{"strategy.attempts", "5", {"--set", 0}},
                                                    {"strategy.name", "random_walk", {"--set", 0}}},
                            std::vector<ParamEntry>{{"strategy.name", "random_walk", {"--set", 0}},
                                                    {"strategy.attempts", "5", {"--set", 0}}}}) {
    const Scenario s = with(order);
    ASSERT_EQ(s.strategy.params.size(), 1u);
    EXPECT_EQ(s.strategy.params[0].key, "attempts");
  }
  // The same name keeps the file's keys, with overrides on top.
  const Scenario same =
      with({{"strategy.name", "rbso", {"--set", 0}}, {"strategy.p_center", "0.5", {"--set", 0}}});
  ASSERT_EQ(same.strategy.params.size(), 2u);
  EXPECT_EQ(same.strategy.params[0].value, "0.3");
  const Scenario prm = with({{"planner.name", "prm", {"--set", 0}}});
  EXPECT_TRUE(prm.planner.params.empty());  // time_limit was rrtstar's
  // Allocation keys are not the solver's own: a solver override keeps `cost`.
  const Scenario greedy = with({{"allocation.solver", "greedy", {"--set", 0}}});
  ASSERT_EQ(greedy.allocation.params.size(), 1u);
  EXPECT_EQ(greedy.allocation.params[0].value, "euclidean");
}

TEST(Scenario, ParsesEverySection) {
  const Scenario s = parseScenario(kScenario, "s.yaml");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.swarm.robots, 4);
  EXPECT_DOUBLE_EQ(s.swarm.radius, 3.0);
  EXPECT_TRUE(s.swarm.start.aroundSet);
  EXPECT_EQ(s.swarm.start.around, Vec2(50, 50));
  EXPECT_EQ(s.targets.listed.size(), 2u);
  EXPECT_DOUBLE_EQ(s.signal.a, 12.0);
  EXPECT_EQ(s.signal.combine, SignalCombine::Sum);
  EXPECT_DOUBLE_EQ(s.mission.dt, 0.05);
  EXPECT_EQ(s.mission.maxStepsPerIteration, 100);
  EXPECT_EQ(s.strategy.name, "rbso");
  ASSERT_EQ(s.strategy.params.size(), 1u);
  EXPECT_EQ(s.strategy.params[0].key, "p_one");
  EXPECT_EQ(s.strategy.params[0].value, "0.3");
  EXPECT_EQ(s.strategy.params[0].where.line, 9);
  EXPECT_EQ(s.planner.name, "rrtstar");
  EXPECT_EQ(s.allocation.name, "hungarian");
}

TEST(Scenario, DefaultsAreThePapers) {
  const Scenario s = parseScenario("seed: 1\n", "d.yaml");
  EXPECT_EQ(s.swarm.robots, 20);
  EXPECT_EQ(s.targets.random, 10);
  EXPECT_DOUBLE_EQ(s.signal.a, 10.0);
  EXPECT_EQ(s.mission.maxSteps, 20000);
  EXPECT_EQ(s.mission.maxStepsPerIteration, 500);
  EXPECT_DOUBLE_EQ(s.mission.dt, 0.1);
}

TEST(Scenario, OverridesApplyAfterTheFileAndAreChecked) {
  const Scenario s = parseScenario(kScenario, "s.yaml",
                                   {{"swarm.robots", "6", {"--set", 0}},
                                    {"strategy.p_one", "0.5", {"--set", 0}},
                                    {"planner.name", "prm", {"--set", 0}},
                                    {"seed", "99", {"--set", 0}}});
  EXPECT_EQ(s.swarm.robots, 6);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.planner.name, "prm");
  ASSERT_EQ(s.strategy.params.size(), 1u);
  EXPECT_EQ(s.strategy.params[0].value, "0.5");
  EXPECT_THROW(parseScenario(kScenario, "s.yaml", {{"swarm.speed", "fast", {"--set", 0}}}), ConfigError);
  EXPECT_THROW(parseScenario(kScenario, "s.yaml", {{"nosuch.key", "1", {"--set", 0}}}), ConfigError);
}

// `--set planner=rrtstar` used to be ignored (the run went on with the file's planner).
TEST(Scenario, AnOverrideOfAWholeSectionIsRefusedAtItsKey) {
  for (const char* section : {"swarm", "targets", "signal", "mission", "strategy", "planner", "allocation"}) {
    try {
      (void)parseScenario(kScenario, "s.yaml", {{section, "rrtstar", {"--set", 0}}});
      ADD_FAILURE() << section << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), section);
      EXPECT_NE(std::string(e.what()).find("is a section, not a key"), std::string::npos) << e.what();
    }
  }
}

TEST(Scenario, YamlRoundTripReproducesTheSettings) {
  const Scenario s = parseScenario(kScenario, "s.yaml");
  const Scenario back = parseScenario(scenarioToYaml(s), "back.yaml");
  EXPECT_EQ(resolvedSettings(back), resolvedSettings(s));
  EXPECT_EQ(back.world.obstacles.size(), s.world.obstacles.size());
}

TEST(Scenario, ListedStartsMustMatchTheRobotCount) {
  EXPECT_THROW(parseScenario("swarm: {robots: 3, start: {positions: [[1, 1], [2, 2]]}}\n", "x.yaml"),
               ConfigError);
  EXPECT_NO_THROW(parseScenario("swarm: {robots: 2, start: {positions: [[10, 10], [20, 20]]}}\n", "x.yaml"));
}

TEST(Scenario, CaptureDistanceMayNotExceedTheInfluenceRadius) {
  try {
    parseScenario("signal:\n  influence_radius: 5\n  capture_distance: 9\n", "c.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "signal.capture_distance");
    EXPECT_EQ(e.where().line, 3);
  }
}

}  // namespace
}  // namespace rbso
