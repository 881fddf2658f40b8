#pragma once
/// @file
/// The OMPL benchmark log of one scenario of a `rbso bench` experiment (docs/algorithm.md §9), the text that
/// `ompl_benchmark_statistics` reads into the SQLite database Planner Arena shows. Internal to the
/// experiments module (experiments/src).

#include "bench_data.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rbso::experiment {

/// The experiment-wide lines of an OMPL benchmark log. The parser keeps only the last word of the
/// name, version and host lines, so whitespace in those becomes '_' (and an empty one "unknown").
struct OmplLogContext {
  std::string experimentName;    ///< "Experiment <name>"
  std::string rbsoVersion;       ///< "rbso version <v>"
  std::string host;              ///< "Running on <host>"
  std::string startedAt;         ///< "Starting at <date>", e.g. "2026-12-13 06:50:00"
  std::string setupText;         ///< the first <<<| |>>> block (may be multi-line)
  std::string cpuInfo;           ///< the second <<<| |>>> block (may be multi-line)
  std::uint64_t randomSeed = 0;  ///< "<seed> is the random seed"
  double maxSecondsPerRun = 0;   ///< "<t> seconds per run"
  double maxMemoryMb = 0;        ///< "<m> MB per run"
  double secondsSpent = 0;       ///< "<t> seconds spent to collect the data"
};

/// Progress samples per mission horizon: a run's progress is sampled every
/// config.mission.max_steps x dt / kOmplProgressSamples simulated seconds, from 0 up to (not at) its
/// simulated_time_s, plus one sample at simulated_time_s. A grid time within a thousandth of a
/// period of the end is left out, so no two samples of a run share a time.
inline constexpr int kOmplProgressSamples = 50;

/// The OMPL benchmark log of the runs of ONE scenario: one planner "rbso_<config>" per config, in
/// the order of `configs`, with common properties "config = <name>" then the config's settings, and
/// one run line per run of that config, sorted by seed (stable for equal seeds). The experiment
/// properties num_robots and num_targets come from the first run written (0 without runs);
/// "<n> runs per planner" is the largest run count of a config.
/// Run properties: time REAL (wall_time_s), status ENUM (status|found all|found some|found none),
/// solved BOOLEAN, seed INTEGER, targets found INTEGER, targets total INTEGER, steps to first
/// INTEGER, steps to half INTEGER, steps to all INTEGER, steps INTEGER, simulated time REAL, total
/// path length REAL, planning time REAL, planning queries INTEGER, planning failures INTEGER,
/// collisions INTEGER, stuck events INTEGER, iterations INTEGER; a missing, null or non-finite
/// value is written empty. Progress properties: time REAL (simulated seconds), targets found INTEGER.
/// @throws std::invalid_argument if a run's config is not in `configs`, a config name repeats or the
///         runs are of more than one scenario.
/// @throws nlohmann::json::exception if a run's results lack config.mission.dt or max_steps,
///         captures[].step or simulated_time_s (needed for its progress).
std::string omplBenchmarkLog(const OmplLogContext& context, const std::vector<ConfigInfo>& configs,
                             const std::vector<RunRecord>& runs);

}  // namespace rbso::experiment
