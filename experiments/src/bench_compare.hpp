#pragma once
/// @file
/// comparisons.csv of `rbso bench`: every pair of configs compared per scenario and metric, on
/// the runs paired by seed (same placements). Internal to the experiments module.

#include "bench_data.hpp"

#include <string>
#include <vector>

namespace rbso::experiment {

/// The metrics compared, in this order: steps_to_all (a run that missed a target counts as
/// mission.max_steps, as summary.csv does), targets_found, path_length (path_length_total) and
/// planning_time (planning.time_s, s).
const std::vector<std::string>& comparedMetrics();
/// One run's value of a metric of comparedMetrics().
double metricOf(const RunRecord& run, const std::string& metric);

/// One row of comparisons.csv: config_a against config_b (a before b in the experiment's order).
struct Comparison {
  std::string scenario, metric, configA, configB;
  int n = 0;                         ///< seeds both configs finished
  double medianDiff = 0.0;           ///< median of a - b over those seeds
  double ciLow = 0.0, ciHigh = 0.0;  ///< its 95 % percentile bootstrap interval (10,000 resamples, seed 1)
  double wilcoxonP = 1.0;  ///< two-sided Wilcoxon signed-rank test on the differences (bench_stats.hpp)
  double pHolm = 1.0;      ///< Holm-adjusted over the pairs of the scenario and metric
  double a12 = 0.5;        ///< Vargha-Delaney A12 over all finished runs of a and of b
};

/// The comparisons of every scenario (manifest order), metric and pair of configs, over the
/// finished runs (failed ones have no results). Pairs without a common seed have n = 0 and NaN
/// statistics.
std::vector<Comparison> compareConfigs(const std::vector<RunRecord>& runs, const nlohmann::json& manifest);

/// comparisons.csv: the header `scenario,metric,config_a,config_b,n,median_diff,ci_low,ci_high,
/// wilcoxon_p,p_holm,a12` and one line per comparison (NaN written as an empty cell).
std::string comparisonsCsv(const std::vector<Comparison>& rows);

}  // namespace rbso::experiment
