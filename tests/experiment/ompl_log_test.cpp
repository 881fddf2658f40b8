// The OMPL benchmark log of `rbso bench`: its text has the shape of docs/algorithm.md §9, and
// ompl_benchmark_statistics (the judge) reads it into the right rows of its SQLite database.

#include "bench_data.hpp"
#include "ompl_log.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace rbso::experiment {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Every synthetic mission: horizon 1000 x 0.1 = 100 s, so progress is sampled every 2 s.
constexpr double kDt = 0.1;
constexpr int kMaxSteps = 1000;
constexpr int kTargets = 3;

// A results.json shaped like the real one (see /tmp/prm1/results.json in the brief), 20 robots
// looking for 3 targets; captures are at the given steps and the run stops after `steps`.
RunRecord makeRun(const std::string& config, std::uint64_t seed, const std::vector<int>& captureSteps,
                  int steps, double wallTime) {
  json captures = json::array();
  for (std::size_t i = 0; i < captureSteps.size(); ++i) {
    captures.push_back({{"step", captureSteps[i]}, {"target", i}, {"robot", 0}, {"position", {1.0, 2.0}}});
  }
  const int found = static_cast<int>(captureSteps.size());
  const json results = {
      {"captures", captures},
      {"collisions", {{"robot_obstacle", seed}, {"robot_robot", 1}}},
      {"config",
       {{"mission", {{"dt", kDt}, {"max_steps", kMaxSteps}, {"max_steps_per_iteration", 500}}},
        {"swarm", {{"robots", 20}, {"radius", 5}, {"speed", 10}}},
        {"targets", {{"random", kTargets}, {"listed", json::array()}}},
        {"planner", {{"name", config}}}}},
      {"iterations", 7},
      {"path_length_total", 1000.5 + static_cast<double>(seed)},
      {"planning", {{"failures", 0}, {"queries", 40}, {"time_s", 0.125 * static_cast<double>(seed)}}},
      {"rbso_version", "0.1.0"},
      {"seed", seed},
      {"simulated_time_s", steps * kDt},
      {"steps", steps},
      {"steps_to_all", found == kTargets ? json(captureSteps.back()) : json(nullptr)},
      {"steps_to_first", found > 0 ? json(captureSteps.front()) : json(nullptr)},
      {"steps_to_half", found >= 2 ? json(captureSteps[1]) : json(nullptr)},
      {"stuck_events", 2},
      {"targets_found", found},
      {"targets_total", kTargets},
      {"wall_time_s", wallTime},
      {"world", {{"name", "synthetic"}}},
  };
  return RunRecord{"field", config, seed, results, ""};
}

OmplLogContext makeContext() {
  OmplLogContext c;
  c.experimentName = "planner_comparison";
  c.rbsoVersion = "0.1.0";
  c.host = "testhost";
  c.startedAt = "2026-12-13 06:50:00";
  c.setupText = "experiment: planner_comparison\nscenario: field.yaml";
  c.cpuInfo = "model name : Test CPU\ncores : 2\n";
  c.randomSeed = 42;
  c.maxSecondsPerRun = 60;
  c.maxMemoryMb = 512;
  c.secondsSpent = 12.5;
  return c;
}

const std::vector<ConfigInfo> kConfigs = {
    {"prm", {{"planner.name", "prm"}, {"planner.time_limit", "0.05"}}},
    {"rrt", {{"planner.name", "rrtstar"}}},
};

// 2 configs x 3 seeds, shuffled. prm seed 2 finds 2 of 3 targets (steps to all null), rrt seed 1
// finds none (no captures); wall time 0.1 + 0.2 checks that values round-trip exactly.
std::vector<RunRecord> makeRuns() {
  return {
      makeRun("rrt", 3, {10, 20, 30}, 30, 0.25),     makeRun("prm", 3, {50, 120, 200}, 200, 0.75),
      makeRun("rrt", 1, {}, kMaxSteps, 1.5),         makeRun("prm", 1, {105, 250, 380}, 380, 0.1 + 0.2),
      makeRun("prm", 2, {105, 700}, kMaxSteps, 2.0), makeRun("rrt", 2, {400, 500, 600}, 600, 1.0),
  };
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& runLine) {
  std::vector<std::string> out;
  for (std::size_t begin = 0, end; (end = runLine.find("; ", begin)) != std::string::npos; begin = end + 2) {
    out.push_back(runLine.substr(begin, end - begin));
  }
  return out;
}

TEST(OmplLog, TextHasTheShapeOfTheSpec) {
  const std::string text = omplBenchmarkLog(makeContext(), kConfigs, makeRuns());
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\r'), std::string::npos);
  const std::vector<std::string> l = lines(text);
  const std::vector<std::string> header = {
      "rbso version 0.1.0",
      "Experiment planner_comparison",
      "2 experiment properties",
      "num_robots INTEGER = 20",
      "num_targets INTEGER = 3",
      "Running on testhost",
      "Starting at 2026-12-13 06:50:00",
      "<<<|",
      "experiment: planner_comparison",
      "scenario: field.yaml",
      "|>>>",
      "<<<|",
      "model name : Test CPU",
      "cores : 2",
      "|>>>",
      "42 is the random seed",
      "60 seconds per run",
      "512 MB per run",
      "3 runs per planner",
      "12.5 seconds spent to collect the data",
      "1 enum types",
      "status|found all|found some|found none",
      "2 planners",
  };
  ASSERT_GT(l.size(), header.size());
  for (std::size_t i = 0; i < header.size(); ++i) EXPECT_EQ(l[i], header[i]) << "line " << i + 1;

  const std::regex property("[a-z]+( [a-z]+)* (REAL|INTEGER|BOOLEAN|ENUM)");
  const std::regex progressSamples("([^,;]+,[^,;]*,;)+");
  const std::vector<std::string> required = {"time REAL",
                                             "status ENUM",
                                             "solved BOOLEAN",
                                             "targets found INTEGER",
                                             "steps to all INTEGER",
                                             "steps to first INTEGER",
                                             "total path length REAL",
                                             "planning time REAL",
                                             "collisions INTEGER"};
  std::size_t at = header.size();
  const auto next = [&]() { return at < l.size() ? l[at++] : std::string("<end of text>"); };
  for (const ConfigInfo& config : kConfigs) {
    EXPECT_EQ(next(), "rbso_" + config.name);
    EXPECT_EQ(next(), std::to_string(config.settings.size() + 1) + " common properties");
    EXPECT_EQ(next(), "config = " + config.name);
    for (const auto& [key, value] : config.settings) EXPECT_EQ(next(), key + " = " + value);

    const std::string count = next();
    ASSERT_TRUE(std::regex_match(count, std::regex("[0-9]+ properties for each run"))) << count;
    std::vector<std::string> properties;
    for (int i = std::stoi(count); i > 0; --i) properties.push_back(next());
    for (const std::string& p : properties) EXPECT_TRUE(std::regex_match(p, property)) << p;
    for (const std::string& r : required) {
      EXPECT_EQ(std::count(properties.begin(), properties.end(), r), 1) << r;
    }
    EXPECT_EQ(
        std::count_if(properties.begin(), properties.end(),
                      [](const std::string& p) { return p.size() > 5 && p.substr(p.size() - 5) == " ENUM"; }),
        1);
    const auto column = [&](const std::string& name) {
      return std::find(properties.begin(), properties.end(), name) - properties.begin();
    };

    EXPECT_EQ(next(), "3 runs");
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const std::string run = next();
      ASSERT_GE(run.size(), 2u);
      EXPECT_EQ(run.substr(run.size() - 2), "; ") << run;
      const std::vector<std::string> values = fields(run);
      ASSERT_EQ(values.size(), properties.size()) << run;
      EXPECT_EQ(values[column("seed INTEGER")], std::to_string(seed)) << "runs are sorted by seed";
      const bool unfinished = (config.name == "prm" && seed == 2) || (config.name == "rrt" && seed == 1);
      EXPECT_EQ(values[column("steps to all INTEGER")].empty(), unfinished) << run;
      EXPECT_EQ(values[column("solved BOOLEAN")], unfinished ? "0" : "1") << run;
    }

    EXPECT_EQ(next(), "2 progress properties for each run");
    EXPECT_EQ(next(), "time REAL");
    EXPECT_EQ(next(), "targets found INTEGER");
    EXPECT_EQ(next(), "3 runs");
    for (int run = 0; run < 3; ++run) {
      const std::string samples = next();
      EXPECT_TRUE(std::regex_match(samples, progressSamples)) << samples;
    }
    EXPECT_EQ(next(), ".");
  }
  EXPECT_EQ(at, l.size()) << "text after the last planner";
}

TEST(OmplLog, ValuesAreExactAndMissingOnesEmpty) {
  const std::string text = omplBenchmarkLog(makeContext(), kConfigs, makeRuns());
  const std::vector<std::string> l = lines(text);
  // prm seed 1 is the first run line; time, status and solved are its first three values.
  const auto first = std::find(l.begin(), l.end(), "3 runs");
  ASSERT_NE(first, l.end());
  EXPECT_EQ((first + 1)->substr(0, 30), "0.30000000000000004; 0; 1; 1; ");
  // rrt seed 1 found nothing: status "found none" (2) and no steps to first, half or all.
  const auto rrt = std::find(first + 1, l.end(), "rbso_rrt");
  ASSERT_NE(rrt, l.end());
  const auto rrtRuns = std::find(rrt, l.end(), "3 runs");
  ASSERT_NE(rrtRuns, l.end());
  const std::vector<std::string> values = fields(*(rrtRuns + 1));
  ASSERT_GT(values.size(), 1u) << *(rrtRuns + 1);
  EXPECT_EQ(values[1], "2");
  EXPECT_NE((rrtRuns + 1)->find("; 0; 3; ; ; ; 1000; 100; "), std::string::npos) << *(rrtRuns + 1);
}

TEST(OmplLog, RunsOfAnUnknownConfigOrAnotherScenarioThrow) {
  std::vector<RunRecord> runs = makeRuns();
  runs.push_back(makeRun("ghost", 1, {}, 10, 0.5));
  EXPECT_THROW(omplBenchmarkLog(makeContext(), kConfigs, runs), std::invalid_argument);

  runs = makeRuns();
  runs[4].scenario = "other";
  EXPECT_THROW(omplBenchmarkLog(makeContext(), kConfigs, runs), std::invalid_argument);

  EXPECT_THROW(omplBenchmarkLog(makeContext(), {kConfigs[0], kConfigs[0]}, {}), std::invalid_argument);
  EXPECT_NO_THROW(omplBenchmarkLog(makeContext(), kConfigs, makeRuns()));
}

// Runs ompl_benchmark_statistics on logs and reads the database it writes with sqlite3.
class OmplLogStatistics : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"ompl_benchmark_statistics", "sqlite3"}) {
      if (std::system(("command -v " + std::string(tool) + " >/dev/null 2>&1").c_str()) != 0) {
        GTEST_SKIP() << tool << " not on PATH (Debian packages ompl-demos, sqlite3): database not checked";
      }
    }
    dir_ = fs::temp_directory_path() / ("rbso_ompl_log_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    db_ = dir_ / "benchmark.db";
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // Output (stdout and stderr) and exit code of a shell command.
  static std::string shell(const std::string& command, int& code) {
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    if (!pipe) throw std::runtime_error("popen failed: " + command);
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
    const int status = ::pclose(pipe);
    code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
  }

  // Writes the log and turns it into the database; the script's output, for messages.
  std::string load(const std::string& log) {
    const fs::path file = dir_ / "field.log";
    std::ofstream(file, std::ios::binary) << log;
    int code = 0;
    const std::string out =
        shell("ompl_benchmark_statistics '" + file.string() + "' -d '" + db_.string() + "'", code);
    EXPECT_EQ(code, 0) << out;
    return out;
  }

  // Rows of a query, columns joined by '|', NULL printed as "NULL".
  std::vector<std::string> query(const std::string& sql) {
    const fs::path file = dir_ / "query.sql";
    std::ofstream(file) << ".nullvalue NULL\n" << sql << ";\n";
    int code = 0;
    const std::string out =
        shell("sqlite3 -batch -noheader '" + db_.string() + "' < '" + file.string() + "'", code);
    EXPECT_EQ(code, 0) << sql << "\n" << out;
    return lines(out);
  }

  fs::path dir_;
  fs::path db_;
};

using Rows = std::vector<std::string>;

TEST_F(OmplLogStatistics, ReadsTheRightRows) {
  const std::string out = load(omplBenchmarkLog(makeContext(), kConfigs, makeRuns()));
  EXPECT_EQ(out.find("Ignoring duplicate progress data"), std::string::npos) << out;

  EXPECT_EQ(query("SELECT name, seed, runcount, version, hostname, date, timelimit, memorylimit, totaltime, "
                  "num_robots, num_targets FROM experiments"),
            (Rows{"planner_comparison|42|3|rbso 0.1.0|testhost|2026-12-13 06:50:00|60.0|512.0|12.5|20|3"}));
  EXPECT_EQ(query("SELECT setup = 'experiment: planner_comparison\nscenario: field.yaml\n', "
                  "cpuinfo = 'model name : Test CPU\ncores : 2\n' FROM experiments"),
            (Rows{"1|1"}));
  EXPECT_EQ(query("SELECT id, name, instr(settings, 'planner.time_limit = 0.05') > 0, "
                  "instr(settings, 'config = rrt') > 0 FROM plannerConfigs ORDER BY id"),
            (Rows{"1|rbso_prm|1|0", "2|rbso_rrt|0|1"}));
  EXPECT_EQ(query("SELECT name, value, description FROM enums ORDER BY value"),
            (Rows{"status|0|found all", "status|1|found some", "status|2|found none"}));

  EXPECT_EQ(
      query("SELECT c.name, r.seed, r.status, r.solved, r.targets_found, r.steps_to_first, r.steps_to_all, "
            "r.collisions, r.planning_time, r.total_path_length, printf('%!.17g', r.time), typeof(r.time) "
            "FROM runs r JOIN plannerConfigs c ON c.id = r.plannerid ORDER BY r.id"),
      (Rows{"rbso_prm|1|0|1|3|105|380|2|0.125|1001.5|0.30000000000000004|real",
            "rbso_prm|2|1|0|2|105|NULL|3|0.25|1002.5|2.0|real",
            "rbso_prm|3|0|1|3|50|200|4|0.375|1003.5|0.75|real",
            "rbso_rrt|1|2|0|0|NULL|NULL|2|0.125|1001.5|1.5|real",
            "rbso_rrt|2|0|1|3|400|600|3|0.25|1002.5|1.0|real",
            "rbso_rrt|3|0|1|3|10|30|4|0.375|1003.5|0.25|real"}));

  // Samples every 2 s from 0 below the end, then the end: e.g. prm seed 1 ends at 38 s, so
  // 0, 2, ..., 36 and 38 (20 rows); runs to the horizon have 0..98 and 100 (51 rows).
  EXPECT_EQ(query("SELECT c.name, r.seed, count(*), min(p.time), max(p.time) FROM progress p "
                  "JOIN runs r ON r.id = p.runid JOIN plannerConfigs c ON c.id = r.plannerid "
                  "GROUP BY p.runid ORDER BY p.runid"),
            (Rows{"rbso_prm|1|20|0.0|38.0", "rbso_prm|2|51|0.0|100.0", "rbso_prm|3|11|0.0|20.0",
                  "rbso_rrt|1|51|0.0|100.0", "rbso_rrt|2|31|0.0|60.0", "rbso_rrt|3|3|0.0|3.0"}));
  // prm seed 1 captures at 10.5, 25 and 38 s.
  EXPECT_EQ(
      query("SELECT p.time, p.targets_found FROM progress p JOIN runs r ON r.id = p.runid "
            "WHERE r.plannerid = 1 AND r.seed = 1 AND p.time IN (10, 12, 24, 26, 36, 38) ORDER BY p.time"),
      (Rows{"10.0|0", "12.0|1", "24.0|1", "26.0|2", "36.0|2", "38.0|3"}));
  EXPECT_EQ(query("SELECT max(p.targets_found) FROM progress p JOIN runs r ON r.id = p.runid "
                  "WHERE r.plannerid = 2 AND r.seed = 1"),
            (Rows{"0"}));
}

TEST_F(OmplLogStatistics, ReadsALogWithoutRuns) {
  load(omplBenchmarkLog(makeContext(), kConfigs, {}));
  EXPECT_EQ(query("SELECT runcount, num_robots, num_targets FROM experiments"), (Rows{"0|0|0"}));
  EXPECT_EQ(query("SELECT name FROM plannerConfigs ORDER BY id"), (Rows{"rbso_prm", "rbso_rrt"}));
  EXPECT_EQ(query("SELECT count(*) FROM runs"), (Rows{"0"}));
}

}  // namespace
}  // namespace rbso::experiment
