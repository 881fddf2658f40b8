// Faults in the mission (README "Faults"): robots that fail for good, and noisy readings. Every
// property is checked from the recorded trajectory, the failure list and the trace.

#include "rbso/core/error.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <gtest/gtest.h>

#include <set>

namespace rbso {
namespace {

const std::string kPaper = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";

ParamEntries overrides(const std::vector<std::string>& settings) {
  ParamEntries out;
  for (const std::string& s : settings) {
    const std::size_t eq = s.find('=');
    out.push_back({s.substr(0, eq), s.substr(eq + 1), {"--set", 0}});
  }
  return out;
}

struct Traced {
  RunRecord record;
  std::vector<IterationRecord> iterations;
};

Traced runPaper(const std::vector<std::string>& settings) {
  MissionSetup setup(loadScenario(kPaper, overrides(settings)));
  Traced run;
  MissionOptions options;
  options.onIteration = [&](const IterationRecord& it) { run.iterations.push_back(it); };
  run.record = setup.run(options);
  return run;
}

Vec2 at(const RunRecord& r, int robots, int step, int robot) {
  return r.trajectory[static_cast<std::size_t>(step) * robots + robot];
}

// A failed robot stays exactly where it was before the moves of its failure step, to the end.
void expectFailedRobotsStayPut(const RunRecord& r, int robots) {
  const int recorded = static_cast<int>(r.trajectory.size()) / robots;
  for (const FailureEvent& f : r.failures) {
    const int from = std::max(0, f.step - 1);
    ASSERT_LT(from, recorded);
    EXPECT_EQ(at(r, robots, from, f.robot), f.position) << "robot " << f.robot;
    for (int s = from; s < recorded; ++s) {
      ASSERT_EQ(at(r, robots, s, f.robot), f.position) << "robot " << f.robot << " moved at step " << s;
    }
  }
}

TEST(Faults, AScheduledFailureStopsTheRobotForGood) {
  const Traced run = runPaper({"seed=3", "faults.failures=[{robot: 3, step: 1000}, {robot: 7, step: 0}]"});
  const RunRecord& r = run.record;
  ASSERT_EQ(r.failures.size(), 2u);
  EXPECT_EQ(r.failures[0].robot, 7);  // in failure order
  EXPECT_EQ(r.failures[0].step, 0);
  EXPECT_EQ(r.failures[1].robot, 3);
  EXPECT_EQ(r.failures[1].step, 1000);
  EXPECT_TRUE(r.failures[0].scheduled && r.failures[1].scheduled);
  EXPECT_EQ(r.failures[0].position, r.robotStarts[7]);
  expectFailedRobotsStayPut(r, 20);
  // Robot 3 did move before its failure (so the check above is not vacuous).
  EXPECT_NE(at(r, 20, 0, 3), at(r, 20, 999, 3));
  // The strategy and allocation saw the live robots only.
  for (const IterationRecord& it : run.iterations) {
    const bool afterThree = it.step >= 1000;
    ASSERT_EQ(it.robots.size(), afterThree ? 18u : 19u) << "iteration " << it.iteration;
    EXPECT_EQ(it.positions.size(), it.robots.size());
    EXPECT_EQ(it.goals.size(), it.robots.size());
    EXPECT_EQ(it.assignment.size(), it.robots.size());
    const std::set<int> rows(it.robots.begin(), it.robots.end());
    EXPECT_EQ(rows.count(7), 0u);
    EXPECT_EQ(rows.count(3), afterThree ? 0u : 1u);
    for (std::size_t k = 0; k < it.robots.size(); ++k)
      EXPECT_EQ(it.positions[k], at(r, 20, it.step, it.robots[k]));
  }
  // Nobody drove through the failed robots.
  EXPECT_EQ(r.robotRobotCollisions, 0);
  EXPECT_EQ(r.robotObstacleCollisions, 0);
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const int step = static_cast<int>(k / 20), robot = static_cast<int>(k % 20);
    for (const FailureEvent& f : r.failures) {
      if (robot != f.robot && step >= f.step) {
        EXPECT_GE((r.trajectory[k] - f.position).norm(), 10.0 - 1e-9);
      }
    }
  }
}

TEST(Faults, RandomFailuresHitLiveRobotsAtTheRateAndNeverMoveAgain) {
  const Traced run = runPaper({"seed=5", "faults.failure_rate=0.0005"});
  const RunRecord& r = run.record;
  ASSERT_FALSE(r.failures.empty());
  std::set<int> failed;
  for (const FailureEvent& f : r.failures) {
    EXPECT_FALSE(f.scheduled);
    EXPECT_GE(f.step, 1);
    EXPECT_TRUE(failed.insert(f.robot).second) << "robot " << f.robot << " failed twice";
  }
  expectFailedRobotsStayPut(r, 20);
  // Expected failures over the run: about 20 * steps * rate while robots live; a loose two-sided check.
  const double expected = 20.0 * (1.0 - std::pow(1.0 - 0.0005, r.steps));
  EXPECT_GT(static_cast<double>(r.failures.size()), 0.25 * expected);
  EXPECT_LT(static_cast<double>(r.failures.size()), 2.0 * expected + 3.0);
  // Same seed, same failures.
  const Traced again = runPaper({"seed=5", "faults.failure_rate=0.0005"});
  ASSERT_EQ(again.record.failures.size(), r.failures.size());
  for (std::size_t k = 0; k < r.failures.size(); ++k) {
    EXPECT_EQ(again.record.failures[k].robot, r.failures[k].robot);
    EXPECT_EQ(again.record.failures[k].step, r.failures[k].step);
  }
}

TEST(Faults, WithAllButOneRobotFailedTheMissionRunsToItsEnd) {
  std::string list = "[";
  for (int i = 1; i < 20; ++i)
    list += (i > 1 ? ", " : "") + std::string("{robot: ") + std::to_string(i) + ", step: 0}";
  const Traced run = runPaper({"seed=2", "mission.max_steps=3000", "faults.failures=" + list + "]"});
  const RunRecord& r = run.record;
  EXPECT_EQ(r.failures.size(), 19u);
  EXPECT_TRUE(r.steps == 3000 || r.targetsFound() == static_cast<int>(r.targets.size()));
  ASSERT_FALSE(run.iterations.empty());
  for (const IterationRecord& it : run.iterations) {
    ASSERT_EQ(it.robots, std::vector<int>{0});
    EXPECT_EQ(it.goals.size(), 1u);
  }
  EXPECT_NE(at(r, 20, 0, 0), at(r, 20, r.steps, 0));  // the live robot searched
  expectFailedRobotsStayPut(r, 20);
}

TEST(Faults, WhenEveryRobotHasFailedTheMissionEnds) {
  std::string list = "[";
  for (int i = 0; i < 20; ++i)
    list += (i > 0 ? ", " : "") + std::string("{robot: ") + std::to_string(i) + ", step: 700}";
  const Traced run = runPaper({"seed=2", "faults.failures=" + list + "]"});
  EXPECT_EQ(run.record.failures.size(), 20u);
  EXPECT_EQ(run.record.steps, 700);  // the step whose moves nobody made
  expectFailedRobotsStayPut(run.record, 20);
}

TEST(Faults, AnEmptyFaultsSectionChangesNothing) {
  const Traced plain = runPaper({"seed=4"});
  const Traced zero = runPaper({"seed=4", "faults.failure_rate=0", "faults.sensor_noise=0"});
  EXPECT_EQ(plain.record.trajectory, zero.record.trajectory);
  EXPECT_EQ(plain.record.steps, zero.record.steps);
  EXPECT_TRUE(zero.record.failures.empty());
  for (const IterationRecord& it : zero.iterations) EXPECT_TRUE(it.robots.empty());
}

TEST(Faults, SensorNoiseIsGaussianOnTheReadingsAndReproducible) {
  const Traced plain = runPaper({"seed=6"});
  const Traced noisy = runPaper({"seed=6", "faults.sensor_noise=1e-3"});
  const Traced again = runPaper({"seed=6", "faults.sensor_noise=1e-3"});
  EXPECT_EQ(noisy.record.trajectory, again.record.trajectory);
  // The first iteration's pbest fitness is each robot's noisy reading at its start: it differs from
  // the exact reading by the noise, whose sample spread over the robots is about the deviation.
  ASSERT_FALSE(plain.iterations.empty() || noisy.iterations.empty());
  const std::vector<double>& exact = plain.iterations[0].fitness;
  const std::vector<double>& read = noisy.iterations[0].fitness;
  ASSERT_EQ(exact.size(), read.size());
  double sum = 0.0, sq = 0.0;
  int differ = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    const double d = read[i] - exact[i];
    differ += d != 0.0;
    sum += d;
    sq += d * d;
  }
  EXPECT_EQ(differ, 20);
  const double sd = std::sqrt(sq / 20.0 - (sum / 20.0) * (sum / 20.0));
  EXPECT_GT(sd, 0.4e-3);
  EXPECT_LT(sd, 1.8e-3);
}

TEST(Faults, BadFaultSettingsAreLocatedErrors) {
  auto expectRefused = [](const std::vector<std::string>& settings, const std::string& key) {
    try {
      loadScenario(kPaper, overrides(settings));
      ADD_FAILURE() << "accepted " << settings.back();
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
  };
  expectRefused({"faults.failures=[{robot: 20, step: 5}]"}, "faults.failures[0].robot");
  expectRefused({"faults.failures=[{robot: -1, step: 5}]"}, "faults.failures[0].robot");
  expectRefused({"faults.failures=[{robot: 1, step: 20001}]"}, "faults.failures[0].step");
  expectRefused({"faults.failures=[{robot: 1, step: 5}, {robot: 1, step: 9}]"}, "faults.failures[1].robot");
  expectRefused({"faults.failures=[{robot: 1}]"}, "faults.failures[0]");
  expectRefused({"faults.failures=[{robot: 1, step: 2, when: 3}]"}, "faults.failures[0]");
  expectRefused({"faults.failures=3"}, "faults.failures");
  expectRefused({"faults.failure_rate=1.5"}, "faults.failure_rate");
  expectRefused({"faults.sensor_noise=-1"}, "faults.sensor_noise");
  expectRefused({"faults.noise=1"}, "faults.noise");
  expectRefused({"faults=1"}, "faults");
}

TEST(Faults, TheSectionRoundTripsThroughTheResolvedScenario) {
  const Scenario s = loadScenario(
      kPaper, overrides({"faults.failures=[{robot: 3, step: 1000}]", "faults.sensor_noise=0.25"}));
  const Scenario back = parseScenario(scenarioToYaml(s), "back.yaml");
  EXPECT_TRUE(back.faults.given);
  ASSERT_EQ(back.faults.failures.size(), 1u);
  EXPECT_EQ(back.faults.failures[0].robot, 3);
  EXPECT_EQ(back.faults.failures[0].step, 1000);
  EXPECT_EQ(back.faults.sensorNoise, 0.25);
  EXPECT_EQ(back.faults.failureRate, 0.0);
  // Without a faults section nothing about faults is resolved (outputs stay as they were).
  for (const auto& [key, value] : resolvedSettings(loadScenario(kPaper)))
    EXPECT_NE(key.rfind("faults", 0), 0u) << key;
}

}  // namespace
}  // namespace rbso
