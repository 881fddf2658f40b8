// The experiment file of rbso bench, and the summary rows derived from run records.
#include "bench_report.hpp"
#include "rbso/core/error.hpp"
#include "rbso/experiments/bench.hpp"
#include "rbso/formats/experiment.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace rbso {
namespace {

Experiment parse(const std::string& text) { return parseExperiment(text, "exp/dir/test.yaml"); }

// The "<file>:<line>: <key>: " start of the error `text` raises.
std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// `text` is refused with a message starting with `prefix`.
void expectError(const std::string& text, const std::string& prefix) {
  const std::string message = errorOf(text);
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << "expected: " << prefix << "\n   got: " << message;
}

TEST(Experiment, ReadsScenariosSeedsAndConfigs) {
  const Experiment ex = parse(
      "name: paper-planners\n"
      "scenarios: [../maps/paper.yaml, /abs/office.yaml]\n"
      "seeds: {from: 3, to: 6}\n"
      "configs:\n"
      "  - {name: bug, planner: {name: bug}}\n"
      "  - name: rrtstar\n"
      "    planner: {name: rrtstar, time_limit: 0.05}\n"
      "    allocation: {cost: path_length}\n"
      "    targets: [[1, 2], [3, 4]]\n");
  EXPECT_EQ(ex.name, "paper-planners");
  ASSERT_EQ(ex.scenarios.size(), 2u);
  EXPECT_EQ(ex.scenarios[0].label, "paper");
  EXPECT_EQ(ex.scenarios[0].path, "exp/maps/paper.yaml");  // relative to the experiment's folder
  EXPECT_EQ(ex.scenarios[1].path, "/abs/office.yaml");
  EXPECT_EQ(ex.seeds, (std::vector<std::uint64_t>{3, 4, 5, 6}));
  ASSERT_EQ(ex.configs.size(), 2u);
  EXPECT_EQ(ex.configs[0].name, "bug");
  ASSERT_EQ(ex.configs[0].overrides.size(), 1u);
  EXPECT_EQ(ex.configs[0].overrides[0].key, "planner.name");
  EXPECT_EQ(ex.configs[0].overrides[0].value, "bug");
  EXPECT_EQ(ex.configs[0].overrides[0].where.line, 5);
  const ParamEntries& r = ex.configs[1].overrides;
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].key, "planner.name");
  EXPECT_EQ(r[1].key, "planner.time_limit");
  EXPECT_EQ(r[1].value, "0.05");
  EXPECT_EQ(r[1].where.line, 7);
  EXPECT_EQ(r[2].key, "allocation.cost");
  EXPECT_EQ(r[3].key, "targets.listed");
  EXPECT_EQ(r[3].value, "[[1, 2], [3, 4]]");
}

TEST(Experiment, SeedListsAreSortedAndChecked) {
  const Experiment ex = parse("name: a\nscenarios: [s.yaml]\nseeds: [7, 2, 30]\nconfigs: [{name: c}]\n");
  EXPECT_EQ(ex.seeds, (std::vector<std::uint64_t>{2, 7, 30}));
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [7, 2, 7]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:3: seeds[2]: seed 7 is listed twice");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [-1]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:3: seeds[0]: expected an integer in [0, 2^64 - 1], got '-1'");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: {from: 5, to: 4}\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:3: seeds.to: is smaller than seeds.from");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: {from: 1, upto: 4}\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:3: seeds.upto: unknown key");
}

TEST(Experiment, SeedsSpanWhatRbsoRunTakesAndARangeEndingAtTheLargestStops) {
  // The seeds of `rbso run --seed`: [0, 2^64 - 1], so seeds past INT64_MAX are distinct runs.
  const Experiment ex = parse(
      "name: a\nscenarios: [s.yaml]\nseeds: {from: 18446744073709551614, to: 18446744073709551615}\n"
      "configs: [{name: c}]\n");
  EXPECT_EQ(ex.seeds, (std::vector<std::uint64_t>{18446744073709551614ULL, 18446744073709551615ULL}));
  const Experiment mid = parse(
      "name: a\nscenarios: [s.yaml]\nseeds: [9223372036854775807, 9223372036854775808]\nconfigs: [{name: "
      "c}]\n");
  EXPECT_EQ(mid.seeds, (std::vector<std::uint64_t>{9223372036854775807ULL, 9223372036854775808ULL}));
  expectError(
      "name: a\nscenarios: [s.yaml]\nseeds: {from: 1, to: 18446744073709551616}\nconfigs: [{name: c}]\n",
      "exp/dir/test.yaml:3: seeds.to: expected an integer in [0, 2^64 - 1], got '18446744073709551616'");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [+3]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:3: seeds[0]: expected an integer in [0, 2^64 - 1], got '+3'");
}

TEST(Experiment, BadNamesAndShapesAreLocated) {
  const std::string tail = "scenarios: [s.yaml]\nseeds: [1]\nconfigs: [{name: c}]\n";
  expectError("name: two words\n" + tail, "exp/dir/test.yaml:1: name: 'two words' is not a plain name");
  expectError("name: ..\n" + tail, "exp/dir/test.yaml:1: name: '..' is not a plain name");
  expectError("name: a\nextra: 1\n" + tail, "exp/dir/test.yaml:2: extra: unknown key");
  expectError("scenarios: [s.yaml]\nseeds: [1]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:1: name: missing");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [1]\nconfigs: [{name: c}, {name: c}]\n",
              "exp/dir/test.yaml:4: configs[1].name: config 'c' is defined twice");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [1]\nconfigs:\n  - {name: c, plannr: {name: bug}}\n",
              "exp/dir/test.yaml:5: configs[0].plannr: unknown key");
  expectError("name: a\nscenarios: [s.yaml]\nseeds: [1]\nconfigs:\n  - {planner: {name: bug}}\n",
              "exp/dir/test.yaml:5: configs[0].name: missing");
  expectError("name: a\nscenarios: [x/s.yaml, y/s.map]\nseeds: [1]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:2: scenarios[1]: two scenarios are called 's'");
  expectError("name: a\nscenarios: []\nseeds: [1]\nconfigs: [{name: c}]\n",
              "exp/dir/test.yaml:2: scenarios: expected a non-empty list");
}

experiment::RunRecord record(const std::string& config, std::uint64_t seed, const nlohmann::json& stepsToAll,
                             int found, double length, int collisions) {
  experiment::RunRecord r;
  r.scenario = "paper";
  r.config = config;
  r.seed = seed;
  r.results = {{"steps_to_all", stepsToAll},
               {"steps", stepsToAll.is_null() ? nlohmann::json(20000) : stepsToAll},
               {"targets_found", found},
               {"path_length_total", length},
               {"planning", {{"time_s", 0.5}}},
               {"wall_time_s", 2.0},
               {"collisions", {{"robot_robot", collisions}, {"robot_obstacle", 0}}},
               {"config", {{"mission", {{"max_steps", 20000}, {"dt", 0.1}}}}}};
  return r;
}

TEST(BenchSummary, RowsPerScenarioAndConfigWithMissedRunsCountedAsMaxSteps) {
  const nlohmann::json manifest = {{"scenarios", {{{"label", "paper"}, {"path", "maps/paper.yaml"}}}},
                                   {"configs",
                                    {{{"name", "bug"}, {"overrides", nlohmann::json::object()}},
                                     {{"name", "prm"}, {"overrides", nlohmann::json::object()}}}}};
  const std::vector<experiment::RunRecord> runs = {record("bug", 1, 8000, 10, 100.0, 0),
                                                   record("bug", 2, nullptr, 9, 200.0, 1),
                                                   record("bug", 3, 4000, 10, 300.0, 2)};
  const auto rows = experiment::summarise(runs, manifest);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].config, "bug");
  EXPECT_EQ(rows[0].runs, 3);
  EXPECT_NEAR(rows[0].foundAllRate, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(rows[0].stepsMedian, 8000.0);  // {4000, 8000, 20000}
  EXPECT_DOUBLE_EQ(rows[0].stepsQ1, 6000.0);
  EXPECT_DOUBLE_EQ(rows[0].stepsQ3, 14000.0);
  EXPECT_NEAR(rows[0].targetsFoundMean, 29.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(rows[0].pathLengthMean, 200.0);
  EXPECT_EQ(rows[0].collisions, 3);
  EXPECT_EQ(rows[1].config, "prm");
  EXPECT_EQ(rows[1].runs, 0);
  const std::string csv = experiment::summaryCsv(rows);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "scenario,config,runs,found_all_rate,steps_to_all_median,steps_to_all_q1,steps_to_all_q3,"
            "targets_found_mean,path_length_mean,path_length_median,planning_time_mean_s,wall_time_mean_s,"
            "collisions,failed_runs,ert_steps");
  // ERT: (4000 + 8000 + 20000) steps over the 2 runs that found all.
  EXPECT_DOUBLE_EQ(rows[0].ertSteps, 16000.0);
  EXPECT_TRUE(std::isinf(rows[1].ertSteps));  // no runs, none found all
  EXPECT_NE(
      csv.find(
          "\npaper,bug,3,0.6666666666666666,8000,6000,14000,9.666666666666666,200,200,0.5,2,3,0,16000\n"),
      std::string::npos)
      << csv;
}

TEST(BenchSummary, DoesNotDependOnTheOrderOfTheRecords) {
  const nlohmann::json manifest = {{"scenarios", {{{"label", "paper"}, {"path", "p.yaml"}}}},
                                   {"configs", {{{"name", "bug"}, {"overrides", nlohmann::json::object()}}}}};
  // Floating-point sums depend on their order: (1e16 + 1) + 1 == 1e16, but (1 + 1) + 1e16 == 1e16 + 2.
  std::vector<experiment::RunRecord> runs = {record("bug", 1, 8000, 10, 1e16, 0),
                                             record("bug", 2, 8000, 10, 1.0, 0),
                                             record("bug", 3, 8000, 10, 1.0, 0)};
  const std::string forward = experiment::summaryCsv(experiment::summarise(runs, manifest));
  std::reverse(runs.begin(), runs.end());
  EXPECT_EQ(experiment::summaryCsv(experiment::summarise(runs, manifest)), forward);
}

}  // namespace
}  // namespace rbso

namespace rbso {
namespace {

// Bug, except that it refuses to plan for a swarm whose first query starts left of x = 500: runs
// of some seeds fail in the middle of an experiment, deterministically.
class LeftShyPlanner : public Planner {
 public:
  explicit LeftShyPlanner(const PlannerContext& c)
      : Planner(c.collision, "left_shy planner"),
        bug_(plannerRegistry().create("bug", {c.collision, {}, c.seed}, {}, "planner")) {}
  PlannerCaps caps() const override { return bug_->caps(); }
  std::vector<ParamInfo> params() const override { return {}; }

 protected:
  PlanResult solve(const PlanRequest& q, const StopCondition& stop) override {
    if (first_) {
      first_ = false;
      if (q.start.x() < 500.0) throw Error("left_shy planner: refusing a start at x < 500");
    }
    return bug_->plan(q, stop);
  }

 private:
  std::unique_ptr<Planner> bug_;
  bool first_ = true;
};

std::vector<std::string> linesOf(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(BenchFailures, AFailedRunIsRecordedWithItsErrorAndTheOthersGoOn) {
  registerBuiltins();
  plannerRegistry().add("left_shy_for_test",
                        [](const PlannerContext& c) { return std::make_unique<LeftShyPlanner>(c); });
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "rbso_bench_failures";
  fs::remove_all(dir);
  const std::string text = "name: failures\nscenarios: [" + std::string(RBSO_SOURCE_DIR) +
                           "/maps/paper.yaml]\nseeds: {from: 1, to: 8}\nconfigs:\n"
                           "  - {name: bug, mission: {max_steps: 600}}\n"
                           "  - {name: shy, mission: {max_steps: 600}, planner: {name: left_shy_for_test}, "
                           "allocation: {evaluation: full}}\n";
  const Experiment ex = parseExperiment(text, (dir / "failures.yaml").string());
  BenchOptions options;
  options.outDir = (dir / "out").string();
  options.jobs = 2;
  const BenchOutcome first = runExperiment(ex, options);
  EXPECT_EQ(first.ran, 16u);  // every run ran, failed ones included
  ASSERT_FALSE(first.failures.empty());
  ASSERT_LT(first.failures.size(), 8u) << "the planner should refuse only some seeds";
  int failedLines = 0, finishedLines = 0;
  for (const std::string& line : linesOf(dir / "out" / "runs.jsonl")) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.contains("error")) {
      ++failedLines;
      EXPECT_EQ(j["config"], "shy");
      EXPECT_FALSE(j.contains("results"));
      EXPECT_NE(j["error"].get<std::string>().find("refusing a start at x < 500"), std::string::npos);
    } else {
      ++finishedLines;
    }
  }
  EXPECT_EQ(failedLines, static_cast<int>(first.failures.size()));
  EXPECT_EQ(finishedLines, 16 - failedLines);
  for (const BenchSummaryRow& row : first.summary) {
    EXPECT_EQ(row.failedRuns, row.config == "shy" ? failedLines : 0);
    EXPECT_EQ(row.runs, row.config == "shy" ? 8 - failedLines : 8);  // statistics over finished runs
  }
  std::ifstream report(dir / "out" / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("## Failed runs"), std::string::npos);
  EXPECT_NE(md.find("| paper | shy | " + std::to_string(first.failures.front().seed) + " | "),
            std::string::npos)
      << md;

  // Run again: the failed runs (and only they) are tried again; they fail again, and the folder
  // still counts each once.
  const BenchOutcome second = runExperiment(ex, options);
  EXPECT_EQ(second.ran, first.failures.size());
  EXPECT_EQ(second.skipped, 16u - first.failures.size());
  EXPECT_EQ(second.failures.size(), first.failures.size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rbso
