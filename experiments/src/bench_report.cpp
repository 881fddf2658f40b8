#include "bench_report.hpp"

#include "bench_compare.hpp"
#include "bench_plots.hpp"
#include "bench_stats.hpp"
#include "ompl_log.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/file_io.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iomanip>
#include <map>
#include <numeric>
#include <sstream>

namespace rbso::experiment {
namespace {

namespace fs = std::filesystem;

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// The resolved configuration of a run (results.config) as dotted key = value, seed left out: what
// is common to all the runs of a config.
void flattenConfig(const nlohmann::json& node, const std::string& prefix,
                   std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [key, value] : node.items()) {
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    if (full == "seed") continue;
    if (value.is_object()) {
      flattenConfig(value, full, out);
    } else {
      out.emplace_back(full, value.is_string() ? value.get<std::string>() : value.dump());
    }
  }
}

// The configs of one scenario, in manifest order, with the settings of their first run (the
// overrides when a config has no run yet).
std::vector<ConfigInfo> configsOf(const std::string& scenario, const std::vector<RunRecord>& runs,
                                  const nlohmann::json& manifest) {
  std::vector<ConfigInfo> configs;
  for (const auto& c : manifest.at("configs")) {
    ConfigInfo info;
    info.name = c.at("name").get<std::string>();
    const RunRecord* first = nullptr;
    for (const RunRecord& r : runs) {
      if (r.scenario == scenario && r.config == info.name && (first == nullptr || r.seed < first->seed))
        first = &r;
    }
    if (first != nullptr) {
      flattenConfig(first->results.at("config"), "", info.settings);
    } else {
      for (const auto& [key, value] : c.at("overrides").items())
        info.settings.emplace_back(key, value.get<std::string>());
    }
    configs.push_back(std::move(info));
  }
  return configs;
}

std::vector<RunRecord> runsOf(const std::string& scenario, const std::vector<RunRecord>& runs) {
  std::vector<RunRecord> out;
  for (const RunRecord& r : runs) {
    if (r.scenario == scenario) out.push_back(r);
  }
  return out;
}

std::string nowText() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

// The comparisons as tables, one per scenario and metric.
void comparisonsMarkdown(std::ostringstream& o, const std::vector<Comparison>& rows) {
  if (rows.empty()) return;
  o << "## Comparisons\n\n"
       "Configs paired by seed (same placements): median of the differences a - b with its 95 % bootstrap "
       "interval, the two-sided Wilcoxon signed-rank p-value, Holm-adjusted over the pairs of a table, and "
       "the Vargha-Delaney A12 = P(a > b) + P(a = b) / 2 (comparisons.csv has every digit).\n";
  std::string table;
  for (const Comparison& c : rows) {
    if (table != c.scenario + "/" + c.metric) {
      table = c.scenario + "/" + c.metric;
      o << "\n### " << c.scenario << ": " << c.metric << "\n\n"
        << "| a | b | n | median a - b [95 % CI] | p | p (Holm) | A12 "
           "|\n|---|---|---:|---:|---:|---:|---:|\n";
    }
    const auto num = [](double v, int decimals) {
      return std::isnan(v) ? std::string("-") : fixedText(v, decimals);
    };
    const auto pText = [&](double p) {
      if (std::isnan(p) || p >= 1e-3) return num(p, 4);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.1e", p);
      return std::string(buf);
    };
    const int d = c.metric == "planning_time" ? 3 : c.metric == "targets_found" ? 1 : 0;
    o << "| " << c.configA << " | " << c.configB << " | " << c.n << " | " << num(c.medianDiff, d) << " ["
      << num(c.ciLow, d) << ", " << num(c.ciHigh, d) << "] | " << pText(c.wilcoxonP) << " | "
      << pText(c.pHolm) << " | " << num(c.a12, 2) << " |\n";
  }
  o << "\n";
}

std::string reportMarkdown(const std::vector<SummaryRow>& rows, const std::vector<Comparison>& comparisons,
                           std::vector<RunRecord> failed, const std::vector<std::string>& plots,
                           const ReportContext& context) {
  std::ostringstream o;
  o << "# " << context.manifest.at("name").get<std::string>() << "\n\n";
  o << "rbso " << context.version << " bench, " << context.host << " (" << context.cpuInfo << "), seeds "
    << context.manifest.at("seeds").front() << "-" << context.manifest.at("seeds").back() << " ("
    << context.manifest.at("seeds").size() << "), shard " << context.manifest.at("shard").get<std::string>()
    << ".\n\n";
  o << "Steps to all: median and quartiles over the runs, a run that missed a target counted as\n"
       "`mission.max_steps`. Path length: units driven by all robots. Times: seconds per run.\n\n";
  o << "ERT: expected running time to find all targets, the steps of all runs over the runs that found "
       "all.\n\n";
  o << "| scenario | config | runs | found all | steps to all (median [q1, q3]) | ERT steps | targets found "
       "| path length (mean) | planning s | wall s | collisions |\n";
  o << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  o << std::fixed;
  for (const SummaryRow& r : rows) {
    o << "| " << r.scenario << " | " << r.config << " | " << r.runs << " | " << std::setprecision(0)
      << 100.0 * r.foundAllRate << "% | " << r.stepsMedian << " [" << r.stepsQ1 << ", " << r.stepsQ3 << "] | "
      << (std::isinf(r.ertSteps) ? std::string("inf") : fixedText(r.ertSteps, 0)) << " | "
      << std::setprecision(2) << r.targetsFoundMean << " | " << std::setprecision(0) << r.pathLengthMean
      << " | " << std::setprecision(2) << r.planningTimeMean << " | " << r.wallTimeMean << " | "
      << r.collisions << " |\n";
  }
  o << "\n";
  comparisonsMarkdown(o, comparisons);
  if (!failed.empty()) {
    std::sort(failed.begin(), failed.end(), [](const RunRecord& a, const RunRecord& b) {
      return std::tie(a.scenario, a.config, a.seed) < std::tie(b.scenario, b.config, b.seed);
    });
    o << "## Failed runs\n\n"
      << failed.size()
      << " runs failed; they are left out of the statistics above and run again when the experiment is "
         "run again into this folder.\n\n| scenario | config | seed | error |\n|---|---|---:|---|\n";
    for (const RunRecord& r : failed) {
      std::string error = r.error;
      for (char& ch : error) {
        if (ch == '|' || ch == '\n') ch = ' ';
      }
      o << "| " << r.scenario << " | " << r.config << " | " << r.seed << " | " << error << " |\n";
    }
    o << "\n";
  }
  for (const std::string& p : plots) o << "![" << p << "](plots/" << p << ")\n\n";
  return o.str();
}

}  // namespace

std::vector<SummaryRow> summarise(const std::vector<RunRecord>& runs, const nlohmann::json& manifest) {
  std::vector<SummaryRow> rows;
  for (const auto& s : manifest.at("scenarios")) {
    for (const auto& c : manifest.at("configs")) {
      SummaryRow row;
      row.scenario = s.at("label").get<std::string>();
      row.config = c.at("name").get<std::string>();
      std::vector<double> steps, targets, length, planning, wall, simulated;
      int foundAll = 0;
      // In seed order, so that sums (means) do not depend on the order runs.jsonl was written in.
      std::vector<const RunRecord*> mine;
      for (const RunRecord& r : runs) {
        if (r.scenario == row.scenario && r.config == row.config) mine.push_back(&r);
      }
      std::sort(mine.begin(), mine.end(),
                [](const RunRecord* a, const RunRecord* b) { return a->seed < b->seed; });
      for (const RunRecord* r : mine) {
        const nlohmann::json& res = r->results;
        ++row.runs;
        const bool all = !res.at("steps_to_all").is_null();
        foundAll += all ? 1 : 0;
        steps.push_back(all ? res.at("steps_to_all").get<double>()
                            : res.at("config").at("mission").at("max_steps").get<double>());
        simulated.push_back(res.at("steps").get<double>());
        targets.push_back(res.at("targets_found").get<double>());
        length.push_back(res.at("path_length_total").get<double>());
        planning.push_back(res.at("planning").at("time_s").get<double>());
        wall.push_back(res.at("wall_time_s").get<double>());
        row.collisions += res.at("collisions").at("robot_robot").get<long long>() +
                          res.at("collisions").at("robot_obstacle").get<long long>();
      }
      row.foundAllRate = row.runs > 0 ? static_cast<double>(foundAll) / row.runs : 0.0;
      row.ertSteps = expectedRunningTime(simulated, foundAll);
      row.stepsQ1 = quantile(steps, 0.25);
      row.stepsMedian = quantile(steps, 0.5);
      row.stepsQ3 = quantile(steps, 0.75);
      row.targetsFoundMean = mean(targets);
      row.pathLengthMean = mean(length);
      row.pathLengthMedian = quantile(length, 0.5);
      row.planningTimeMean = mean(planning);
      row.wallTimeMean = mean(wall);
      rows.push_back(std::move(row));
    }
  }
  return rows;
}

std::string summaryCsv(const std::vector<SummaryRow>& rows) {
  std::ostringstream o;
  o << "scenario,config,runs,found_all_rate,steps_to_all_median,steps_to_all_q1,steps_to_all_q3,"
       "targets_found_mean,path_length_mean,path_length_median,planning_time_mean_s,wall_time_mean_s,"
       "collisions,failed_runs,ert_steps\n";
  for (const SummaryRow& r : rows) {
    o << r.scenario << ',' << r.config << ',' << r.runs << ',' << shortestText(r.foundAllRate) << ','
      << shortestText(r.stepsMedian) << ',' << shortestText(r.stepsQ1) << ',' << shortestText(r.stepsQ3)
      << ',' << shortestText(r.targetsFoundMean) << ',' << shortestText(r.pathLengthMean) << ','
      << shortestText(r.pathLengthMedian) << ',' << shortestText(r.planningTimeMean) << ','
      << shortestText(r.wallTimeMean) << ',' << r.collisions << ',' << r.failedRuns << ','
      << (std::isinf(r.ertSteps) ? std::string("inf") : shortestText(r.ertSteps)) << '\n';
  }
  return o.str();
}

std::vector<SummaryRow> writeReports(const fs::path& dir, const std::vector<RunRecord>& records,
                                     const ReportContext& context) {
  // Failed runs have no results: they are counted and listed, and left out of every statistic.
  std::vector<RunRecord> runs, failed;
  for (const RunRecord& r : records) (r.failed() ? failed : runs).push_back(r);
  std::vector<SummaryRow> rows = summarise(runs, context.manifest);
  for (SummaryRow& row : rows) {
    row.failedRuns = static_cast<int>(std::count_if(failed.begin(), failed.end(), [&](const RunRecord& r) {
      return r.scenario == row.scenario && r.config == row.config;
    }));
  }
  writeFileAtomically((dir / "summary.csv").string(), summaryCsv(rows));
  std::error_code ec;
  fs::create_directories(dir / "plots", ec);
  if (ec) throw Error("cannot create " + (dir / "plots").string() + ": " + ec.message());
  std::vector<std::string> plotNames;
  for (const auto& s : context.manifest.at("scenarios")) {
    const std::string label = s.at("label").get<std::string>();
    const std::vector<RunRecord> mine = runsOf(label, runs);
    const std::vector<ConfigInfo> configs = configsOf(label, runs, context.manifest);
    OmplLogContext log;
    log.experimentName = context.manifest.at("name").get<std::string>();
    log.rbsoVersion = context.version;
    log.host = context.host;
    log.startedAt = nowText();
    log.setupText = "scenario " + label + " (" + s.at("path").get<std::string>() + ")\n" +
                    (context.experimentText.empty() ? context.manifest.dump(2) : context.experimentText);
    log.cpuInfo = context.cpuInfo;
    log.randomSeed = context.manifest.at("seeds").front().get<std::uint64_t>();
    for (const RunRecord& r : mine) log.secondsSpent += r.results.at("wall_time_s").get<double>();
    writeFileAtomically((dir / (label + ".log")).string(), omplBenchmarkLog(log, configs, mine));
    for (const PlotFile& plot : benchPlots(label, configs, mine)) {
      writeFileAtomically((dir / "plots" / plot.name).string(), plot.svg);
      plotNames.push_back(plot.name);
    }
  }
  const std::vector<Comparison> comparisons = compareConfigs(runs, context.manifest);
  writeFileAtomically((dir / "comparisons.csv").string(), comparisonsCsv(comparisons));
  writeFileAtomically((dir / "report.md").string(),
                      reportMarkdown(rows, comparisons, failed, plotNames, context));
  return rows;
}

}  // namespace rbso::experiment
