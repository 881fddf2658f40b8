#include "bench_report.hpp"

#include "bench_plots.hpp"
#include "ompl_log.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/file_io.hpp"

#include <algorithm>
#include <chrono>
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

std::string reportMarkdown(const std::vector<SummaryRow>& rows, std::vector<RunRecord> failed,
                           const std::vector<std::string>& plots, const ReportContext& context) {
  std::ostringstream o;
  o << "# " << context.manifest.at("name").get<std::string>() << "\n\n";
  o << "rbso " << context.version << " bench, " << context.host << " (" << context.cpuInfo << "), seeds "
    << context.manifest.at("seeds").front() << "-" << context.manifest.at("seeds").back() << " ("
    << context.manifest.at("seeds").size() << "), shard " << context.manifest.at("shard").get<std::string>()
    << ".\n\n";
  o << "Steps to all: median and quartiles over the runs, a run that missed a target counted as\n"
       "`mission.max_steps`. Path length: units driven by all robots. Times: seconds per run.\n\n";
  o << "| scenario | config | runs | found all | steps to all (median [q1, q3]) | targets found | path "
       "length "
       "(mean) | planning s | wall s | collisions |\n";
  o << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  o << std::fixed;
  for (const SummaryRow& r : rows) {
    o << "| " << r.scenario << " | " << r.config << " | " << r.runs << " | " << std::setprecision(0)
      << 100.0 * r.foundAllRate << "% | " << r.stepsMedian << " [" << r.stepsQ1 << ", " << r.stepsQ3 << "] | "
      << std::setprecision(2) << r.targetsFoundMean << " | " << std::setprecision(0) << r.pathLengthMean
      << " | " << std::setprecision(2) << r.planningTimeMean << " | " << r.wallTimeMean << " | "
      << r.collisions << " |\n";
  }
  o << "\n";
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
      std::vector<double> steps, targets, length, planning, wall;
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
        targets.push_back(res.at("targets_found").get<double>());
        length.push_back(res.at("path_length_total").get<double>());
        planning.push_back(res.at("planning").at("time_s").get<double>());
        wall.push_back(res.at("wall_time_s").get<double>());
        row.collisions += res.at("collisions").at("robot_robot").get<long long>() +
                          res.at("collisions").at("robot_obstacle").get<long long>();
      }
      row.foundAllRate = row.runs > 0 ? static_cast<double>(foundAll) / row.runs : 0.0;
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
       "collisions,failed_runs\n";
  for (const SummaryRow& r : rows) {
    o << r.scenario << ',' << r.config << ',' << r.runs << ',' << shortestText(r.foundAllRate) << ','
      << shortestText(r.stepsMedian) << ',' << shortestText(r.stepsQ1) << ',' << shortestText(r.stepsQ3)
      << ',' << shortestText(r.targetsFoundMean) << ',' << shortestText(r.pathLengthMean) << ','
      << shortestText(r.pathLengthMedian) << ',' << shortestText(r.planningTimeMean) << ','
      << shortestText(r.wallTimeMean) << ',' << r.collisions << ',' << r.failedRuns << '\n';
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
  writeFileAtomically((dir / "report.md").string(), reportMarkdown(rows, failed, plotNames, context));
  return rows;
}

}  // namespace rbso::experiment
