// `rbso run --trace`: iterations.jsonl checked against the properties docs/algorithm.md §8 promises.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("rbso_trace_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  return dir;
}

int rbsoCli(const std::string& args) {
  const std::string cmd = std::string("'") + RBSO_BINARY + "' " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

std::vector<json> readTrace(const fs::path& file) {
  std::ifstream in(file);
  std::vector<json> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(json::parse(line));
  return lines;
}

// Minimum total cost over all permutations (the matrix is square and small).
double bruteForceOptimum(const json& costs) {
  const int n = static_cast<int>(costs.size());
  std::vector<int> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  double best = 1e300;
  do {
    double total = 0.0;
    for (int i = 0; i < n; ++i) total += costs[i][perm[i]].get<double>();
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Trace, IterationsLogPartitionsRobotsAndAssignsOptimally) {
  const fs::path dir = scratch("small");
  const fs::path scenario = dir / "small.yaml";
  std::ofstream(scenario) << "map: " << RBSO_SOURCE_DIR << "/maps/paper-map.yaml\n"
                          << "seed: 3\nswarm: {robots: 7}\ntargets: {random: 4}\n"
                             "mission: {max_steps: 3000, max_steps_per_iteration: 300}\n";
  ASSERT_EQ(rbsoCli("run '" + scenario.string() + "' --trace --no-trajectory --out '" +
                    (dir / "out").string() + "'"),
            0);
  const std::vector<json> trace = readTrace(dir / "out" / "iterations.jsonl");
  std::ifstream resultsFile(dir / "out" / "results.json");
  const json results = json::parse(resultsFile);
  ASSERT_EQ(static_cast<int>(trace.size()), results["iterations"].get<int>());
  ASSERT_GE(trace.size(), 2u);
  int previousStep = -1;
  for (const json& it : trace) {
    SCOPED_TRACE("iteration " + std::to_string(it["iteration"].get<int>()));
    for (const char* key :
         {"iteration", "step", "pbest", "fitness", "groups", "centers", "goals", "costs", "assignment"}) {
      ASSERT_TRUE(it.contains(key)) << key;
    }
    EXPECT_GT(it["step"].get<int>(), previousStep);
    previousStep = it["step"];
    const int n = 7;
    ASSERT_EQ(it["pbest"].size(), static_cast<std::size_t>(n));
    ASSERT_EQ(it["fitness"].size(), static_cast<std::size_t>(n));
    ASSERT_EQ(it["goals"].size(), static_cast<std::size_t>(n));
    // Groups partition the robots.
    std::vector<int> members;
    for (const json& g : it["groups"]) {
      EXPECT_FALSE(g.empty());
      for (const json& r : g) members.push_back(r);
    }
    std::sort(members.begin(), members.end());
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(members, all);
    // Every centre is a member of its group with that group's highest fitness.
    ASSERT_EQ(it["centers"].size(), it["groups"].size());
    for (std::size_t g = 0; g < it["groups"].size(); ++g) {
      const int c = it["centers"][g];
      double best = -1.0;
      bool member = false;
      for (const json& r : it["groups"][g]) {
        best = std::max(best, it["fitness"][r.get<int>()].get<double>());
        member = member || r.get<int>() == c;
      }
      EXPECT_TRUE(member);
      EXPECT_EQ(it["fitness"][c].get<double>(), best);
    }
    // The assignment is a permutation whose total equals the brute-force optimum over `costs`.
    const json& costs = it["costs"];
    ASSERT_EQ(costs.size(), static_cast<std::size_t>(n));
    std::vector<int> assignment = it["assignment"].get<std::vector<int>>();
    std::vector<int> sorted = assignment;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, all);
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(costs[i].size(), static_cast<std::size_t>(n));
      total += costs[i][assignment[i]].get<double>();
    }
    EXPECT_NEAR(total, bruteForceOptimum(costs), 1e-9 * std::max(1.0, total));
  }
}

// Lazy allocation (the default): `costs` holds planned lengths where `exact` says so and a lower
// bound elsewhere (the straight-line distance, or Bug2's length bound where the allocator refined
// it); every assigned pair is planned; results.json counts the same queries, rounds and refined
// bounds per iteration. With the full evaluation, everything is exact.
TEST(Trace, LazyCostsArePlannedWhereMarkedExactAndBoundsElsewhere) {
  const fs::path dir = scratch("lazy");
  const std::string paper = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  int refinedSeen = 0;
  for (const std::string evaluation : {"lazy", "full"}) {
    const fs::path out = dir / evaluation;
    ASSERT_EQ(rbsoCli("run '" + paper + "' --seed 4 --set swarm.robots=12 --set mission.max_steps=4000 " +
                      "--set allocation.evaluation=" + evaluation + " --trace --no-trajectory --out '" +
                      out.string() + "'"),
              0);
    const std::vector<json> trace = readTrace(out / "iterations.jsonl");
    std::ifstream resultsFile(out / "results.json");
    const json results = json::parse(resultsFile);
    ASSERT_EQ(results["allocation"]["queries_per_iteration"].size(), trace.size());
    int inexact = 0;
    for (std::size_t k = 0; k < trace.size(); ++k) {
      const json& it = trace[k];
      SCOPED_TRACE(evaluation + ", iteration " + std::to_string(k));
      const json &costs = it["costs"], &exact = it["exact"], &goals = it["goals"],
                 &positions = it["positions"];
      ASSERT_EQ(exact.size(), costs.size());
      int planned = 0;
      for (std::size_t i = 0; i < costs.size(); ++i) {
        ASSERT_EQ(exact[i].size(), costs[i].size());
        for (std::size_t j = 0; j < costs[i].size(); ++j) {
          const double d = std::hypot(goals[j][0].get<double>() - positions[i][0].get<double>(),
                                      goals[j][1].get<double>() - positions[i][1].get<double>());
          const double c = costs[i][j];
          if (exact[i][j].get<bool>()) {
            ++planned;
            EXPECT_GE(c, d * (1 - 1e-12));
          } else {
            ++inexact;
            // The distance, or Bug2's length bound above it (equal to the planner's own and never
            // above the planned cost: tests/allocation/lazy_missions_test.cpp).
            EXPECT_GE(c, d * (1 - 1e-12));
            if (c > d * (1 + 1e-12)) ++refinedSeen;
          }
        }
        const int assigned = it["assignment"][i];
        EXPECT_TRUE(exact[i][assigned].get<bool>()) << "robot " << i;
      }
      // path_length with Bug: one query per planned pair, and at most one more per robot (an assigned
      // pair planned again because its path was dropped to bound memory).
      EXPECT_GE(it["queries"].get<int>(), planned);
      EXPECT_LE(it["queries"].get<int>(), planned + static_cast<int>(costs.size()));
      EXPECT_EQ(results["allocation"]["queries_per_iteration"][k], it["queries"]);
      EXPECT_EQ(results["allocation"]["rounds_per_iteration"][k], it["allocation_rounds"]);
      if (evaluation == "full") {
        EXPECT_EQ(results["allocation"]["bounds_per_iteration"][k], 0);
      }
      EXPECT_GE(it["allocation_rounds"].get<int>(), evaluation == "lazy" ? 2 : 1);
      if (evaluation == "full") {
        EXPECT_EQ(it["allocation_rounds"].get<int>(), 1);
      }
    }
    if (evaluation == "lazy") {
      EXPECT_GT(inexact, 0);      // something was left unplanned
      EXPECT_GT(refinedSeen, 0);  // and some of it priced by Bug2's bound
    } else {
      EXPECT_EQ(inexact, 0);
    }
  }
}

TEST(Trace, IsOffByDefault) {
  const fs::path dir = scratch("off");
  ASSERT_EQ(rbsoCli("run '" + std::string(RBSO_SOURCE_DIR) +
                    "/maps/office.yaml' --set mission.max_steps=200 "
                    "--no-trajectory --out '" +
                    (dir / "out").string() + "'"),
            0);
  EXPECT_FALSE(fs::exists(dir / "out" / "iterations.jsonl"));
  EXPECT_TRUE(fs::exists(dir / "out" / "results.json"));
}

}  // namespace
