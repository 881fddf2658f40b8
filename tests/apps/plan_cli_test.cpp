// `rbso plan`, `rbso planners` and `rbso run --planner` for every registered planner, as a user runs them.

#include "rbso/core/geometry.hpp"
#include "rbso/formats/map_io.hpp"

#include "cli_helpers.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <chrono>
#include <thread>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using rbso::test::slurp;
using Outcome = rbso::test::CliOutcome;

fs::path scratch() { return rbso::test::processScratch(); }

Outcome rbsoCli(const std::string& args) { return rbso::test::runRbso(args); }

const std::string kMap = std::string(RBSO_SOURCE_DIR) + "/maps/paper-map.yaml";

std::vector<std::string> plannerNames() {
  const Outcome o = rbsoCli("planners --json");
  EXPECT_EQ(o.code, 0) << o.err;
  std::vector<std::string> names;
  for (const json& p : json::parse(o.out)) names.push_back(p["name"]);
  return names;
}

TEST(PlanCli, JsonPathJoinsStartAndGoalAndIsCollisionFree) {
  const Outcome o = rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --radius 5 --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_TRUE(j["solved"].get<bool>());
  EXPECT_EQ(j["status"], "exact_solution");
  const json& path = j["path"];
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), json::array({20.0, 20.0}));
  EXPECT_EQ(path.back(), json::array({980.0, 980.0}));
  const rbso::World world = rbso::loadMap(kMap);
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const rbso::Vec2 a(path[i - 1][0], path[i - 1][1]), b(path[i][0], path[i][1]);
    length += (b - a).norm();
    for (const rbso::Shape& s : world.obstacles) EXPECT_GE(rbso::segmentDistance(s, a, b), 5.0 - 1e-9) << i;
  }
  EXPECT_NEAR(j["length"].get<double>(), length, 1e-6);
  // The default planner (Bug2) bounds its length: above the straight line (the diagonal crosses
  // obstacles), never above the path.
  EXPECT_GT(j["length_bound"].get<double>(), std::hypot(960.0, 960.0) + 1.0);
  EXPECT_LE(j["length_bound"].get<double>(), j["length"].get<double>());
}

TEST(PlanCli, StartInCollisionOrOutsideIsBadInput) {
  // (350, 350) lies inside the first rectangle of the paper map.
  for (const char* start : {"350,350", "2000,450", "-1,500"}) {
    const Outcome o = rbsoCli("plan --map '" + kMap + "' --start " + std::string(start) + " --goal 980,980");
    EXPECT_EQ(o.code, 2) << start;
    EXPECT_NE(o.err.find(":0: --start: "), std::string::npos) << o.err;
  }
  EXPECT_EQ(rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 350,350").code, 2);
  EXPECT_EQ(rbsoCli("plan --map '" + kMap + "' --start 20 --goal 980,980").code, 2);
  EXPECT_EQ(rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --planner nope").code, 2);
  EXPECT_EQ(rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --param nosuch=1").code, 2);
}

// A point robot (--radius 0) is a valid request: geodesic cuts closer round the corners than for a
// disc, bug plans too; a negative radius is bad input.
TEST(PlanCli, RadiusZeroIsAPointRobot) {
  const Outcome o =
      rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --radius 0 --planner geodesic --json");
  ASSERT_EQ(o.code, 0) << o.err;
  const json j = json::parse(o.out);
  ASSERT_TRUE(j["solved"].get<bool>());
  const double disc = json::parse(
      rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --radius 5 --planner geodesic --json")
          .out)["length"];
  EXPECT_LT(j["length"].get<double>(), disc);  // the point cuts closer round the corners
  EXPECT_GE(j["length"].get<double>(), std::hypot(960.0, 960.0) - 1e-9);
  const Outcome bug =
      rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --radius 0 --planner bug --json");
  ASSERT_EQ(bug.code, 0) << bug.err;
  EXPECT_TRUE(json::parse(bug.out)["solved"].get<bool>());
  EXPECT_EQ(rbsoCli("plan --map '" + kMap + "' --start 20,20 --goal 980,980 --radius -1").code, 2);
}

TEST(PlanCli, EveryPlannerReportsAnEnclosedGoalUnsolvedAndExitsOne) {
  // A closed room (walls 10 thick) around the goal.
  const fs::path map = scratch() / "room.yaml";
  std::ofstream(map) << "bounds: {min: [0, 0], max: [400, 400]}\n"
                        "obstacles:\n"
                        "  - rect: {min: [200, 200], max: [300, 210]}\n"
                        "  - rect: {min: [200, 290], max: [300, 300]}\n"
                        "  - rect: {min: [200, 200], max: [210, 300]}\n"
                        "  - rect: {min: [290, 200], max: [300, 300]}\n";
  for (const std::string& name : plannerNames()) {
    const Outcome o = rbsoCli("plan --map '" + map.string() + "' --start 50,50 --goal 250,250 --planner " +
                              name + " --time-limit 0.2 --json");
    ASSERT_EQ(o.code, 1) << name << ": " << o.err;  // not solved: a failed run, the answer printed
    const json j = json::parse(o.out);
    EXPECT_FALSE(j["solved"].get<bool>()) << name;
    EXPECT_NE(j["status"], "exact_solution") << name;
  }
}

// A single query runs until solved or until its limit: rrtstar is not stopped by the missions'
// iteration cap (500 iterations end on this zig-zag map with an approximate solution), and an
// explicit --param iterations=N still caps it.
TEST(PlanCli, ASingleQueryUsesItsTimeLimitNotTheMissionIterationCap) {
  const fs::path map = scratch() / "zigzag.yaml";
  std::ofstream(map) << "bounds: {min: [0, 0], max: [1000, 1000]}\n"
                        "obstacles:\n"
                        "  - rect: {min: [150, 0], max: [170, 900]}\n"
                        "  - rect: {min: [330, 100], max: [350, 1000]}\n"
                        "  - rect: {min: [510, 0], max: [530, 900]}\n"
                        "  - rect: {min: [690, 100], max: [710, 1000]}\n"
                        "  - rect: {min: [850, 0], max: [870, 900]}\n";
  const std::string query =
      "plan --map '" + map.string() + "' --start 50,50 --goal 950,50 --planner rrtstar ";
  const Outcome full = rbsoCli(query + "--time-limit 5 --json");
  ASSERT_EQ(full.code, 0) << full.err;
  EXPECT_EQ(json::parse(full.out)["status"], "exact_solution");
  const Outcome capped = rbsoCli(query + "--time-limit 5 --param iterations=50 --json");
  EXPECT_EQ(capped.code, 1) << capped.err;  // not solved: a failed run, its answer still printed
  EXPECT_NE(json::parse(capped.out)["status"], "exact_solution");
  EXPECT_FALSE(json::parse(capped.out)["solved"].get<bool>());
}

// SIGINT during a query stops it at once: exit 130 and one line, not the end of the 600 s limit.
// Runs `rbso ARGS` in the background, sends it SIGINT after `afterMs`, and returns its exit code
// (-1 when it did not end within 30 s) and stderr.
std::pair<int, std::string> interruptedRun(const std::string& name, const std::string& args, int afterMs) {
  const fs::path dir = scratch() / name;
  fs::create_directories(dir);
  const std::string pidFile = (dir / "pid").string(), rcFile = (dir / "rc").string(),
                    err = (dir / "err").string();
  fs::remove(rcFile);
  fs::remove(pidFile);
  const std::string command = "sh -c \"'" + std::string(RBSO_BINARY) + "' " + args + " >/dev/null 2>'" + err +
                              "' & echo \\$! >'" + pidFile + "'; wait \\$!; echo \\$? >'" + rcFile + "'\" &";
  EXPECT_EQ(std::system(command.c_str()), 0);
  pid_t pid = 0;
  for (int i = 0; i < 1000 && pid == 0; ++i) {
    std::ifstream(pidFile) >> pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GT(pid, 0);
  if (pid <= 0) return {-1, ""};
  std::this_thread::sleep_for(std::chrono::milliseconds(afterMs));  // under way
  EXPECT_EQ(::kill(pid, SIGINT), 0);
  int rc = -1;
  for (int i = 0; i < 3000 && rc < 0; ++i) {  // up to 30 s
    std::ifstream(rcFile) >> rc;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return {rc, slurp(err)};
}

// SIGINT during a query stops it at once: exit 130 and one line, not the end of the 600 s limit.
TEST(PlanCli, SigintStopsAQuery) {
  const auto [rc, err] = interruptedRun(
      "sigint", "plan --map '" + kMap + "' --start 20,20 --goal 980,980 --planner rrtstar --time-limit 600",
      500);
  EXPECT_EQ(rc, 130);
  EXPECT_EQ(err, "rbso plan: interrupted\n");
}

// SIGINT during a mission stops it at its next step: exit 130, one line, and the output folder
// keeps the run it held before (nothing of the interrupted run is published).
TEST(RunCli, SigintStopsAMissionAndPublishesNothing) {
  const fs::path out = scratch() / "sigint-run-out";
  fs::remove_all(out);
  const std::string paper = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  ASSERT_EQ(
      rbsoCli("run '" + paper + "' --seed 1 --set mission.max_steps=100 --out '" + out.string() + "'").code,
      0);
  const std::string before = slurp(out / "trajectory.csv");
  const auto [rc, err] = interruptedRun("sigint-run",
                                        "run '" + paper +
                                            "' --seed 2 --set signal.capture_distance=0.001 "
                                            "--set mission.max_steps=100000000 --out '" +
                                            out.string() + "'",
                                        700);
  EXPECT_EQ(rc, 130);
  EXPECT_EQ(rbso::test::lineCount(err), 1) << err;
  EXPECT_NE(err.find("rbso run: interrupted"), std::string::npos) << err;
  EXPECT_EQ(json::parse(slurp(out / "results.json"))["seed"], 1);
  EXPECT_EQ(slurp(out / "trajectory.csv"), before);
}

TEST(PlannersCli, ListsEveryPlannerWithItsParameters) {
  const Outcome o = rbsoCli("planners --json");
  ASSERT_EQ(o.code, 0);
  const json all = json::parse(o.out);
  ASSERT_GE(all.size(), 5u);
  for (const json& p : all) {
    EXPECT_FALSE(p["name"].get<std::string>().empty());
    EXPECT_FALSE(p["summary"].get<std::string>().empty()) << p["name"];
    for (const json& param : p["params"]) {
      EXPECT_FALSE(param["key"].get<std::string>().empty());
      EXPECT_TRUE(param.contains("default"));
      EXPECT_TRUE(param.contains("range"));
    }
  }
  const Outcome text = rbsoCli("planners");
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("bug"), std::string::npos);
}

// A short mission with every registered planner: it runs, and nothing overlaps.
TEST(RunCli, EveryRegisteredPlannerRunsAMission) {
  const fs::path scenario = scratch() / "small.yaml";
  std::ofstream(scenario) << "map: " << kMap << "\n"
                          << "swarm: {robots: 4}\ntargets: {random: 3}\n"
                             "mission: {max_steps: 400, max_steps_per_iteration: 200}\n";
  for (const std::string& name : plannerNames()) {
    const fs::path out = scratch() / ("run-" + name);
    const Outcome o = rbsoCli("run '" + scenario.string() + "' --planner " + name +
                              " --no-trajectory --out '" + out.string() + "'");
    ASSERT_EQ(o.code, 0) << name << ": " << o.err;
    const json r = json::parse(slurp(out / "results.json"));
    EXPECT_EQ(r["config"]["planner"]["name"], name);
    EXPECT_EQ(r["collisions"]["robot_robot"].get<int>(), 0) << name;
    EXPECT_EQ(r["collisions"]["robot_obstacle"].get<int>(), 0) << name;
    EXPECT_GT(r["steps"].get<int>(), 0) << name;
  }
}

}  // namespace
