// The paper scenario run through the CLI for seeds 1-100, checked from its output files with this
// test's own geometry: no robot ever overlaps another robot or an obstacle, captures happen where
// the trajectory says, and the same seed gives the same run.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct P {
  double x, y;
};

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rbso_paper_runs_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

int runRbso(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string("'") + RBSO_BINARY + "' " + args + " >'" + log.string() + "' 2>&1 </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

json readJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// trajectory.csv as [step][robot].
std::vector<std::vector<P>> readTrajectory(const fs::path& p, int robots) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,robot,x,y");
  std::vector<std::vector<P>> steps;
  while (std::getline(in, line)) {
    long step = 0, robot = 0;
    double x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%ld,%ld,%lf,%lf", &step, &robot, &x, &y) != 4) {
      ADD_FAILURE() << "bad row: " << line;
      break;
    }
    if (static_cast<long>(steps.size()) <= step) steps.resize(static_cast<std::size_t>(step) + 1);
    EXPECT_EQ(static_cast<long>(steps[step].size()), robot) << "rows out of order at step " << step;
    steps[step].push_back({x, y});
  }
  for (const auto& s : steps) EXPECT_EQ(static_cast<int>(s.size()), robots);
  return steps;
}

// Distance from a point to an axis-aligned box (0 inside): this test's own geometry.
double boxDistance(const P& p, const json& rect) {
  const double x0 = rect["min"][0], y0 = rect["min"][1], x1 = rect["max"][0], y1 = rect["max"][1];
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
  const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return std::hypot(dx, dy);
}

struct Checked {
  int steps = 0;
  int found = 0;
  int total = 0;
};

Checked runAndCheck(int seed, const std::string& map = "paper.yaml", const std::string& extra = "") {
  const fs::path out = scratch(map + "-seed" + std::to_string(seed));
  const std::string scenario = std::string(RBSO_SOURCE_DIR) + "/maps/" + map;
  const int code = runRbso(
      "run '" + scenario + "' --seed " + std::to_string(seed) + " --out '" + out.string() + "' " + extra,
      out / "log.txt");
  EXPECT_EQ(code, 0) << std::ifstream(out / "log.txt").rdbuf();
  const json results = readJson(out / "results.json");
  const double r = results["robot_radius"];
  const int robots = results["config"]["swarm"]["robots"];
  const auto traj = readTrajectory(out / "trajectory.csv", robots);
  EXPECT_EQ(static_cast<int>(traj.size()), results["steps"].get<int>() + 1);

  const json& world = results["world"];
  const bool large = robots > 50;  // robot pairs through a sort on x, not all pairs
  const double bx0 = world["bounds"]["min"][0], by0 = world["bounds"]["min"][1];
  const double bx1 = world["bounds"]["max"][0], by1 = world["bounds"]["max"][1];
  std::vector<json> rects;
  for (const json& o : world["obstacles"]) {
    EXPECT_TRUE(o.contains("rect")) << "the paper map has rectangles only";
    rects.push_back(o["rect"]);
  }
  int robotRobot = 0, robotObstacle = 0, outside = 0;
  for (const auto& positions : traj) {
    for (int i = 0; i < robots; ++i) {
      const P& p = positions[i];
      if (p.x - r < bx0 - 1e-9 || p.x + r > bx1 + 1e-9 || p.y - r < by0 - 1e-9 || p.y + r > by1 + 1e-9)
        ++outside;
      for (const json& rect : rects) robotObstacle += boxDistance(p, rect) < r - 1e-9;
      if (large) continue;
      for (int j = i + 1; j < robots; ++j) {
        robotRobot += std::hypot(p.x - positions[j].x, p.y - positions[j].y) < 2 * r - 1e-9;
      }
    }
    if (!large) continue;
    std::vector<P> byX = positions;
    std::sort(byX.begin(), byX.end(), [](const P& a, const P& b) { return a.x < b.x; });
    for (std::size_t i = 0; i < byX.size(); ++i) {
      for (std::size_t j = i + 1; j < byX.size() && byX[j].x - byX[i].x < 2 * r; ++j) {
        robotRobot += std::hypot(byX[i].x - byX[j].x, byX[i].y - byX[j].y) < 2 * r - 1e-9;
      }
    }
  }
  EXPECT_EQ(robotRobot, 0) << "seed " << seed;
  EXPECT_EQ(robotObstacle, 0) << "seed " << seed;
  EXPECT_EQ(outside, 0) << "seed " << seed;
  EXPECT_EQ(results["collisions"]["robot_robot"].get<int>(), 0);
  EXPECT_EQ(results["collisions"]["robot_obstacle"].get<int>(), 0);

  // Every capture: the robot is within epsilon of its target at that step, per the trajectory.
  const double eps = results["config"]["signal"]["capture_distance"];
  for (const json& c : results["captures"]) {
    const int step = c["step"], robot = c["robot"], target = c["target"];
    const P& p = traj.at(step).at(robot);
    const double tx = world["targets"][target][0], ty = world["targets"][target][1];
    EXPECT_LE(std::hypot(p.x - tx, p.y - ty), eps + 1e-9) << "seed " << seed;
  }
  fs::remove_all(out);
  return {results["steps"].get<int>(), results["targets_found"].get<int>(),
          results["targets_total"].get<int>()};
}

class PaperRuns : public ::testing::TestWithParam<int> {};

// Seeds 10k+1 .. 10k+10 per test, so ctest can spread the 100 runs over the cores.
TEST_P(PaperRuns, NoOverlapsAndCapturesMatchTheTrajectory) {
  for (int seed = 10 * GetParam() + 1; seed <= 10 * GetParam() + 10; ++seed) {
    const Checked c = runAndCheck(seed);
    EXPECT_EQ(c.total, 10);
    EXPECT_GT(c.found, 0) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, PaperRuns, ::testing::Range(0, 10));

TEST(PaperRun, SameSeedGivesIdenticalCapturesAndSteps) {
  const std::string scenario = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  json first;
  for (int k = 0; k < 2; ++k) {
    const fs::path out = scratch("repeat" + std::to_string(k));
    ASSERT_EQ(runRbso("run '" + scenario + "' --seed 7 --no-trajectory --out '" + out.string() + "'",
                      out / "log.txt"),
              0);
    const json results = readJson(out / "results.json");
    if (k == 0) {
      first = results;
    } else {
      EXPECT_EQ(results["captures"], first["captures"]);
      EXPECT_EQ(results["steps"], first["steps"]);
      EXPECT_EQ(results["path_length_total"], first["path_length_total"]);
    }
  }
}

// 100 robots with lazy allocation and the indexed engine (robot grid, free balls, target grid):
// the same independent checks from the trajectory (robot pairs through a sweep on x).
TEST(LargeSwarm, NoOverlapsAndCapturesMatchTheTrajectoryWithAHundredRobots) {
  const Checked c = runAndCheck(1, "swarm-100.yaml", "--set mission.max_steps=1500");
  EXPECT_EQ(c.total, 50);
  EXPECT_GT(c.found, 0);
}

std::string sha256(const fs::path& file) {
  const std::string cmd = "sha256sum '" + file.string() + "'";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (pipe == nullptr) return "";
  char buffer[65] = {};
  const std::size_t got = std::fread(buffer, 1, 64, pipe);
  ::pclose(pipe);
  return std::string(buffer, got);
}

// The indexed engine answers every check exactly as the all-pairs engine of HEAD 7c8c7b4 did, so
// with the full evaluation (the allocation that engine had) the trajectories are byte for byte
// the same. The digests are of `rbso run maps/paper.yaml --seed S` trajectory.csv files written
// by the 7c8c7b4 binary.
TEST(FullEvaluation, IndexedEngineReproducesTheAllPairsEnginesTrajectories) {
  const char* digests[] = {"24040687ed8df0713e07cb9bf37657cd90ff8f02ca206a17cd67591e8003358f",
                           "3d89a8c403f8bf4c9c6f1666e3a07f7e72b67e094b9c3fc05332add4e8134c35",
                           "834a92734e90d4091c4731619aa7974d6638005dbea38c0ab7653d2a45244e75",
                           "5f4cbd3c6913dfda6a3d0c48edf5da3499517da51bae482b28b25ab3540ef487",
                           "00964800f7b50df5165ceb06ef6b14350664ef36d3abba509f1b4723a3a46d59"};
  const std::string scenario = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  for (int seed = 1; seed <= 5; ++seed) {
    const fs::path out = scratch("full-seed" + std::to_string(seed));
    ASSERT_EQ(runRbso("run '" + scenario + "' --seed " + std::to_string(seed) +
                          " --set allocation.evaluation=full --out '" + out.string() + "'",
                      out / "log.txt"),
              0);
    EXPECT_EQ(sha256(out / "trajectory.csv"), digests[seed - 1]) << "seed " << seed;
    fs::remove_all(out);
  }
}

// Lazy batches are planned on worker threads; the run must not depend on how many.
TEST(LazyEvaluation, TheThreadCountDoesNotChangeTheRun) {
  const std::string scenario = std::string(RBSO_SOURCE_DIR) + "/maps/swarm-100.yaml";
  json first;
  for (int threads : {1, 2, 3}) {
    const fs::path out = scratch("threads" + std::to_string(threads));
    ASSERT_EQ(
        runRbso("run '" + scenario + "' --no-trajectory --set mission.max_steps=2000 --set planner.threads=" +
                    std::to_string(threads) + " --out '" + out.string() + "'",
                out / "log.txt"),
        0);
    json results = readJson(out / "results.json");
    if (threads == 1) {
      first = results;
      continue;
    }
    EXPECT_EQ(results["captures"], first["captures"]) << threads;
    EXPECT_EQ(results["path_length_total"], first["path_length_total"]) << threads;
    EXPECT_EQ(results["allocation"]["queries_per_iteration"], first["allocation"]["queries_per_iteration"]);
    EXPECT_EQ(results["allocation"]["rounds_per_iteration"], first["allocation"]["rounds_per_iteration"]);
  }
}

}  // namespace
