#pragma once
// The files `rbso bench` derives from runs.jsonl: summary.csv, one OMPL benchmark log per scenario,
// plots/*.svg and report.md. Internal to the rbso library.

#include "bench_data.hpp"
#include "rbso/experiments/bench.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace rbso::experiment {

/// What the reports say about where and how the data was collected.
struct ReportContext {
  nlohmann::json manifest;     ///< experiment.json: name, scenarios (label, path), configs, seeds, shard
  std::string experimentText;  ///< the experiment file's text (empty after a merge)
  std::string host;
  std::string cpuInfo;
  std::string version;  ///< rbso version
};

/// One row of summary.csv (public as rbso::BenchSummaryRow).
using SummaryRow = BenchSummaryRow;

/// Rows in manifest order (scenarios, then configs), including (scenario, config) pairs without runs.
std::vector<SummaryRow> summarise(const std::vector<RunRecord>& runs, const nlohmann::json& manifest);
/// summary.csv text: a header line and one line per row.
std::string summaryCsv(const std::vector<SummaryRow>& rows);

/// Writes summary.csv, <scenario>.log, plots/*.svg and report.md into `dir`, each atomically;
/// returns the summary rows.
std::vector<SummaryRow> writeReports(const std::filesystem::path& dir, const std::vector<RunRecord>& runs,
                                     const ReportContext& context);

}  // namespace rbso::experiment
