#pragma once
/// @file
/// The data `rbso bench` keeps per finished run (one line of runs.jsonl) and per config, shared by the
/// experiment runner and the report writers (summary.csv, OMPL benchmark logs, plots). Internal to
/// the experiments module (experiments/src).

#include "rbso/core/format.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace rbso::experiment {

/// One finished run: a line of runs.jsonl.
struct RunRecord {
  std::string scenario;    ///< scenario label: its file name without extension, unique in the experiment
  std::string config;      ///< config name
  std::uint64_t seed = 0;  ///< the mission seed (the run's `rbso run --seed`)
  nlohmann::json results;  ///< the run's results.json content (see core/run_output.hpp); null when failed
  std::string error;       ///< why the run failed ("" when it finished): the message `rbso run` prints
  bool failed() const { return !error.empty(); }
};

/// A config of the experiment: its name and its overrides as dotted scenario keys with values, in
/// file order (e.g. {"planner.name", "rrtstar"}, {"planner.time_limit", "0.05"}).
struct ConfigInfo {
  std::string name;
  std::vector<std::pair<std::string, std::string>> settings;
};

using rbso::shortestText;

/// Linear-interpolation quantile (q in [0, 1]) of unsorted values; 0 for none (bench_stats.cpp:
/// out of line, since gcc 12 -O3 warns falsely about the inlined copy).
double quantile(std::vector<double> values, double q);

/// Simulated seconds of each capture of a run, ascending (results.captures[].step x mission.dt).
inline std::vector<double> captureTimes(const RunRecord& run) {
  const double dt = run.results.at("config").at("mission").at("dt").get<double>();
  std::vector<double> times;
  for (const auto& c : run.results.at("captures")) times.push_back(c.at("step").get<double>() * dt);
  std::sort(times.begin(), times.end());
  return times;
}

/// Targets found by simulated time t (captures at or before t).
inline int targetsFoundBy(const std::vector<double>& captureTimes, double t) {
  return static_cast<int>(std::upper_bound(captureTimes.begin(), captureTimes.end(), t) -
                          captureTimes.begin());
}

}  // namespace rbso::experiment
