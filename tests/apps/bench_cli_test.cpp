// rbso bench as a user runs it: bad experiments, the outputs, -j independence, kill -9 and resume,
// shards and merge.
#include "cli_helpers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>

#include <chrono>
#include <iostream>
#include <map>
#include <set>
#include <thread>
#include <tuple>

namespace rbso::test {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = RBSO_SOURCE_DIR;
const std::string kSmall = (kSource / "tests/data/bench/small.yaml").string();  // 2 configs x 6 seeds

std::vector<nlohmann::json> runLines(const fs::path& dir) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(slurp(dir / "runs.jsonl"));
  std::string line;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// A run's results without what depends on the machine's speed.
nlohmann::json timeless(nlohmann::json results) {
  results.erase("wall_time_s");
  results["planning"].erase("time_s");
  results["allocation"].erase("assignment_time_s");
  results["allocation"].erase("bound_time_s");
  return results;
}

using Key = std::tuple<std::string, std::string, std::uint64_t>;
std::map<Key, nlohmann::json> byKey(const std::vector<nlohmann::json>& lines) {
  std::map<Key, nlohmann::json> out;
  for (const auto& j : lines) {
    const Key k{j.at("scenario"), j.at("config"), j.at("seed")};
    EXPECT_EQ(out.count(k), 0u) << "duplicate record " << j.at("config") << " seed " << j.at("seed");
    out[k] = timeless(j.at("results"));
  }
  return out;
}

// summary.csv without its two timing columns (planning_time_mean_s, wall_time_mean_s).
std::string timelessSummary(const fs::path& dir) {
  std::istringstream in(slurp(dir / "summary.csv"));
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cellStream(line);
    std::string cell;
    while (std::getline(cellStream, cell, ',')) cells.push_back(cell);
    EXPECT_EQ(cells.size(), 15u) << line;
    if (cells.size() != 15u) continue;
    cells.erase(cells.begin() + 10, cells.begin() + 12);
    for (const std::string& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

TEST(BenchCli, BadExperimentsExit2WithOneLocatedLineAndRunNothing) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(kSource / "tests/data/bad-bench")) {
    const std::string path = entry.path().string();
    std::ifstream in(path);
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    ASSERT_EQ(first.rfind(tag, 0), 0u) << path << " has no '# expect:' line";
    const fs::path out = scratchDir("bad-bench-out");
    fs::remove_all(out);
    const CliOutcome o = runRbso("bench '" + path + "' --out '" + out.string() + "'");
    const std::string expected = first.substr(tag.size());
    EXPECT_EQ(o.code, 2) << path << "\n" << o.err;
    EXPECT_EQ(lineCount(o.err), 1) << path << "\n" << o.err;
    EXPECT_EQ(o.err.rfind(path + ":" + expected, 0), 0u)
        << "expected: " << path << ":" << expected << "\n   got: " << o.err;
    EXPECT_FALSE(fs::exists(out / "runs.jsonl")) << path;
    ++checked;
  }
  EXPECT_GE(checked, 10);
  // Bad command lines.
  EXPECT_EQ(runRbso("bench '" + kSmall + "' --shard 3/2").code, 2);
  EXPECT_EQ(runRbso("bench '" + kSmall + "' --shard x").code, 2);
  EXPECT_EQ(runRbso("bench").code, 2);
  EXPECT_EQ(runRbso("bench merge /no/such/folder --out /tmp/x").code, 2);
  const CliOutcome both = runRbso("bench '" + kSmall + "' merge /tmp --out /tmp/x");
  EXPECT_EQ(both.code, 2);
  EXPECT_NE(both.err.find("takes only FOLDERS and --out"), std::string::npos) << both.err;
  EXPECT_EQ(runRbso("bench '" + kSmall + "' -j -1").code, 2);
}

TEST(BenchCli, DamagedRecordsAndABusyFolderAreRefused) {
  const fs::path out = scratchDir("bench-damaged");
  ASSERT_EQ(runRbso("bench '" + kSmall + "' --out '" + out.string() + "'").code, 0);
  const std::string runs = slurp(out / "runs.jsonl");
  // A whole line that is valid JSON but no complete record: damage, not a torn write.
  std::ofstream(out / "runs.jsonl", std::ios::trunc)
      << runs.substr(0, runs.find('\n') + 1) << "{\"scenario\": \"paper\", \"config\": \"bug\", \"seed\": 2, "
      << "\"results\": null}\n"
      << runs.substr(runs.find('\n') + 1);
  const CliOutcome damaged = runRbso("bench '" + kSmall + "' --out '" + out.string() + "'");
  EXPECT_EQ(damaged.code, 2);
  EXPECT_EQ(damaged.err.rfind((out / "runs.jsonl").string() + ":2: runs: not a complete run record", 0), 0u)
      << damaged.err;
  EXPECT_EQ(lineCount(damaged.err), 1);

  // A complete record of another experiment (unknown config, scenario or seed): located exit 2,
  // for a resumed run and for merge (it used to be an internal error, exit 1).
  std::string first = runs.substr(0, runs.find('\n') + 1);
  using nlohmann::json;
  const json record = json::parse(first);
  for (const char* field : {"config", "scenario", "seed"}) {
    json changed = record;
    if (std::string(field) == "seed")
      changed["seed"] = 99;
    else
      changed[field] = "nosuch";
    const std::string to = changed.dump();
    const std::string line = to + "\n";
    std::ofstream(out / "runs.jsonl", std::ios::trunc) << line << runs.substr(runs.find('\n') + 1);
    for (const std::string& command : {"bench '" + kSmall + "' --out '" + out.string() + "'",
                                       "bench merge '" + out.string() + "' --out '" +
                                           (out.parent_path() / "bench-damaged-merged").string() + "'"}) {
      const CliOutcome o = runRbso(command);
      EXPECT_EQ(o.code, 2) << to << ": " << o.err;
      EXPECT_EQ(o.err.rfind((out / "runs.jsonl").string() + ":1: runs: ", 0), 0u) << o.err;
      EXPECT_EQ(lineCount(o.err), 1) << o.err;
    }
  }

  // Two invocations on one folder: the second is refused while the first holds it.
  const fs::path busy = scratchDir("bench-busy");
  const fs::path pidFile = busy / "pid";
  const std::string start = std::string("'") + RBSO_BINARY + "' bench '" + kSmall + "' -j 1 --out '" +
                            busy.string() + "' >/dev/null 2>&1 </dev/null & echo $! >'" + pidFile.string() +
                            "'";
  ASSERT_EQ(std::system(start.c_str()), 0);
  for (int i = 0; i < 6000 && lineCount(slurp(busy / "runs.jsonl")) < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const CliOutcome second = runRbso("bench '" + kSmall + "' --out '" + busy.string() + "'");
  pid_t pid = 0;
  std::ifstream(pidFile) >> pid;
  const bool firstStillRunning = pid > 0 && ::kill(pid, 0) == 0;
  if (pid > 0) ::kill(pid, SIGKILL);
  if (firstStillRunning) {
    EXPECT_EQ(second.code, 2) << second.err;
    EXPECT_NE(second.err.find("another rbso process is writing to this folder"), std::string::npos)
        << second.err;
  } else {
    std::cout << "[  SKIPPED ] the first bench finished before the second started: lock not checked\n";
  }
}

TEST(BenchCli, RunsEveryRunOnceLikeRbsoRunAndWritesTheReports) {
  const fs::path out = scratchDir("bench-full");
  const CliOutcome o = runRbso("bench '" + kSmall + "' -j 2 --out '" + out.string() + "'");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("ran            12 runs"), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("\n  paper/bug "), std::string::npos) << o.out;  // the summary table
  EXPECT_NE(o.out.find("\n  paper/geodesic_euclid "), std::string::npos) << o.out;
  const auto runs = byKey(runLines(out));
  ASSERT_EQ(runs.size(), 12u);
  for (const char* config : {"bug", "geodesic_euclid"}) {
    for (int seed = 1; seed <= 6; ++seed)
      EXPECT_EQ(runs.count({"paper", config, seed}), 1u) << config << seed;
  }
  // A bench run is `rbso run SCENARIO --seed S` with the config's overrides.
  const fs::path single = scratchDir("bench-single");
  const CliOutcome r = runRbso("run '" + (kSource / "maps/paper.yaml").string() +
                               "' --seed 4 --set planner.name=geodesic --set allocation.cost=euclidean "
                               "--set mission.max_steps=3000 --no-trajectory --out '" +
                               single.string() + "'");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json alone = timeless(nlohmann::json::parse(slurp(single / "results.json")));
  EXPECT_EQ(runs.at({"paper", "geodesic_euclid", 4}), alone);

  // Reports.
  const std::string summary = slurp(out / "summary.csv");
  EXPECT_EQ(lineCount(summary), 3) << summary;
  EXPECT_EQ(summary.find("paper,bug,6,"), summary.find('\n') + 1) << summary;
  EXPECT_NE(summary.find("\npaper,geodesic_euclid,6,"), std::string::npos) << summary;
  const std::string log = slurp(out / "paper.log");
  EXPECT_EQ(log.rfind("rbso version ", 0), 0u);
  EXPECT_NE(log.find("\nExperiment small-test\n"), std::string::npos);
  EXPECT_NE(log.find("\n2 planners\n"), std::string::npos);
  EXPECT_NE(log.find("\nrbso_bug\n"), std::string::npos);
  EXPECT_NE(log.find("\nrbso_geodesic_euclid\n"), std::string::npos);
  // The OMPL log is what Planner Arena's importer reads: 12 runs of 2 planner configs.
  if (std::system("command -v ompl_benchmark_statistics >/dev/null && command -v sqlite3 >/dev/null") == 0) {
    const fs::path db = out / "paper.db";
    const std::string import = "ompl_benchmark_statistics '" + (out / "paper.log").string() + "' -d '" +
                               db.string() + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(import.c_str()), 0);
    const fs::path counts = out / "counts.txt";
    const std::string query = "sqlite3 '" + db.string() +
                              "' 'select count(*) from runs; select count(*) from plannerConfigs; "
                              "select count(distinct runid) from progress;' >'" +
                              counts.string() + "'";
    ASSERT_EQ(std::system(query.c_str()), 0);
    EXPECT_EQ(slurp(counts), "12\n2\n12\n");
  } else {
    std::cout
        << "[  SKIPPED ] ompl_benchmark_statistics or sqlite3 not installed: OMPL log import not checked\n";
  }
  const std::string report = slurp(out / "report.md");
  EXPECT_EQ(report.rfind("# small-test\n", 0), 0u);
  EXPECT_NE(report.find("| paper | bug | 6 |"), std::string::npos) << report;
  int svgs = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) {
    EXPECT_EQ(e.path().extension(), ".svg");
    EXPECT_NE(report.find("(plots/" + e.path().filename().string() + ")"), std::string::npos);
    ++svgs;
  }
  EXPECT_GE(svgs, 3);

  // Rerunning finds everything done and runs nothing.
  const CliOutcome again = runRbso("bench '" + kSmall + "' --out '" + out.string() + "'");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("ran            0 runs"), std::string::npos) << again.out;
  EXPECT_NE(again.out.find("12 already done"), std::string::npos) << again.out;
  EXPECT_EQ(runLines(out).size(), 12u);

  // Another experiment in the same folder is refused.
  const fs::path other = scratchDir("bench-other") / "other.yaml";
  std::ofstream(other) << "name: other\nscenarios: [" << (kSource / "maps/paper.yaml").string()
                       << "]\nseeds: [1]\nconfigs: [{name: bug}]\n";
  const CliOutcome refused = runRbso("bench '" + other.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("the folder holds another experiment"), std::string::npos) << refused.err;
}

TEST(BenchCli, AFolderIsNotResumedAfterItsScenarioChanged) {
  // The same experiment (names, configs, seeds) over a copy of the paper scenario, then edited.
  const fs::path dir = scratchDir("bench-edited");
  fs::copy_file(kSource / "maps/paper-map.yaml", dir / "paper-map.yaml");
  const std::string scenario = slurp(kSource / "maps/paper.yaml");
  std::ofstream(dir / "paper.yaml") << scenario;
  std::ofstream(dir / "exp.yaml") << "name: edited\nscenarios: [paper.yaml]\nseeds: [1]\n"
                                  << "configs: [{name: bug, mission: {max_steps: 500}}]\n";
  const std::string bench =
      "bench '" + (dir / "exp.yaml").string() + "' --out '" + (dir / "out").string() + "'";
  ASSERT_EQ(runRbso(bench).code, 0);
  EXPECT_EQ(runRbso(bench).code, 0);  // unchanged: resumes (nothing to do)
  std::string edited7 = scenario;
  ASSERT_NE(edited7.find("robots: 20"), std::string::npos);
  edited7.replace(edited7.find("robots: 20"), 10, "robots: 7");
  std::ofstream(dir / "paper.yaml") << edited7;
  const CliOutcome edited = runRbso(bench);
  EXPECT_EQ(edited.code, 2) << edited.err;
  EXPECT_NE(edited.err.find("scenario content"), std::string::npos) << edited.err;
}

TEST(BenchCli, ResultsDoNotDependOnTheJobCount) {
  const fs::path one = scratchDir("bench-j1"), two = scratchDir("bench-j2");
  ASSERT_EQ(runRbso("bench '" + kSmall + "' -j 1 --out '" + one.string() + "'").code, 0);
  ASSERT_EQ(runRbso("bench '" + kSmall + "' -j 2 --out '" + two.string() + "'").code, 0);
  EXPECT_EQ(byKey(runLines(one)), byKey(runLines(two)));
  EXPECT_EQ(timelessSummary(one), timelessSummary(two));
}

TEST(BenchCli, KilledMidwayAndResumedGivesTheSameSummary) {
  const fs::path whole = scratchDir("bench-whole"), killed = scratchDir("bench-killed");
  ASSERT_EQ(runRbso("bench '" + kSmall + "' -j 1 --out '" + whole.string() + "'").code, 0);

  // Start, wait for a few finished runs, kill -9.
  const fs::path pidFile = killed / "pid";
  const std::string start = std::string("'") + RBSO_BINARY + "' bench '" + kSmall + "' -j 1 --out '" +
                            killed.string() + "' >/dev/null 2>&1 </dev/null & echo $! >'" + pidFile.string() +
                            "'";
  ASSERT_EQ(std::system(start.c_str()), 0);
  pid_t pid = 0;
  for (int i = 0; i < 500 && pid == 0; ++i) {
    std::ifstream(pidFile) >> pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_GT(pid, 0);
  std::size_t seen = 0;
  for (int i = 0; i < 6000 && seen < 3; ++i) {  // up to 60 s
    seen = static_cast<std::size_t>(lineCount(slurp(killed / "runs.jsonl")));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const std::size_t before = runLines(killed).size();
  EXPECT_GE(before, 3u);
  EXPECT_LT(before, 12u) << "the run finished before it was killed: the test proves nothing";
  EXPECT_FALSE(fs::exists(killed / "summary.csv"));
  // A torn record, as a kill in the middle of a write would leave.
  std::ofstream(killed / "runs.jsonl", std::ios::app) << "{\"scenario\": \"paper\", \"config\": \"bu";

  const CliOutcome resumed = runRbso("bench '" + kSmall + "' -j 2 --out '" + killed.string() + "'");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(before) + " already done"), std::string::npos) << resumed.out;
  EXPECT_EQ(byKey(runLines(killed)), byKey(runLines(whole)));  // 12 records, none torn or twice
  EXPECT_EQ(timelessSummary(killed), timelessSummary(whole));
}

TEST(BenchCli, ShardsMergeIntoTheWholeExperiment) {
  const fs::path whole = scratchDir("bench-unsharded");
  ASSERT_EQ(runRbso("bench '" + kSmall + "' --out '" + whole.string() + "'").code, 0);
  const fs::path a = scratchDir("bench-shard1"), b = scratchDir("bench-shard2"),
                 merged = scratchDir("bench-merged");
  const CliOutcome first = runRbso("bench '" + kSmall + "' --shard 1/2 --out '" + a.string() + "'");
  ASSERT_EQ(first.code, 0) << first.err;
  ASSERT_EQ(runRbso("bench '" + kSmall + "' --shard 2/2 --out '" + b.string() + "'").code, 0);
  // Run i (scenario, config, seed order) belongs to shard i % 2 + 1: bug seeds 1, 3, 5, geodesic 1, 3, 5.
  const auto shardRuns = byKey(runLines(a));
  ASSERT_EQ(shardRuns.size(), 6u);
  for (int seed : {1, 3, 5}) EXPECT_EQ(shardRuns.count({"paper", "bug", seed}), 1u) << seed;
  const CliOutcome m =
      runRbso("bench merge '" + a.string() + "' '" + b.string() + "' --out '" + merged.string() + "'");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_EQ(byKey(runLines(merged)), byKey(runLines(whole)));
  EXPECT_EQ(timelessSummary(merged), timelessSummary(whole));
  // Folders of different experiments do not merge.
  const CliOutcome mixed = runRbso("bench merge '" + a.string() + "' '" + scratchDir("empty").string() +
                                   "' --out '" + scratchDir("bench-mixed").string() + "'");
  EXPECT_EQ(mixed.code, 2);
}

}  // namespace
}  // namespace rbso::test
