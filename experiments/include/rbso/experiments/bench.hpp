#pragma once
/// @file
/// `rbso bench`: runs an experiment (core/experiment.hpp) and writes what a paper needs, into one
/// output folder:
/// - runs.jsonl: one JSON line per finished run, {scenario, config, seed, results} with `results`
///   the run's results.json; appended and flushed to disk (fdatasync) as each run ends. A rerun
///   skips the runs already there, so an interrupted experiment resumes where it stopped; a torn last
///   line (a kill during the write) is cut off on resume, and duplicates are never written.
/// - experiment.json: what the folder holds (name, scenarios, configs, seeds, shard); a rerun with
///   a different experiment is refused.
/// - summary.csv, <scenario>.log (OMPL benchmark log, Planner Arena's format), plots/*.svg and
///   report.md, rewritten atomically from runs.jsonl at the end of every invocation.
///
/// Every run is a mission with the scenario's settings, the config's overrides and `seed` set to
/// the listed seed, so it equals `rbso run SCENARIO --seed S --set ...` and does not depend on -j,
/// on the order of the runs or on sharding; configs compare on the same seeds (same placements).

#include "rbso/formats/experiment.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rbso {

/// How far an invocation has got (reported after each finished run, and once at the start).
struct BenchProgress {
  std::size_t done = 0;     ///< runs finished by this invocation (failed ones included)
  std::size_t failed = 0;   ///< of them, runs that failed (recorded with their error)
  std::size_t pending = 0;  ///< runs this invocation has to run (done included)
  std::size_t skipped = 0;  ///< runs found finished in runs.jsonl
  double elapsedSeconds = 0.0;
};

struct BenchOptions {
  std::string outDir;  ///< created when missing
  int jobs = 0;        ///< runs at a time; 0: one per hardware thread
  int shardIndex =
      1;  ///< run only runs i (0-based, in experiment order) with i % shardCount == shardIndex - 1
  int shardCount = 1;
  std::function<void(const BenchProgress&)> onProgress;  ///< called from one thread at a time
};

/// One (scenario, config) of summary.csv.
struct BenchSummaryRow {
  std::string scenario, config;
  int runs = 0;
  double foundAllRate = 0.0;                         ///< share of runs that found every target
  double stepsQ1 = 0, stepsMedian = 0, stepsQ3 = 0;  ///< steps to all; a run that missed counts as max_steps
  double targetsFoundMean = 0.0;
  double pathLengthMean = 0.0, pathLengthMedian = 0.0;
  double planningTimeMean = 0.0, wallTimeMean = 0.0;  ///< s per run
  long long collisions = 0;                           ///< robot-robot + robot-obstacle, over all runs
  int failedRuns = 0;  ///< runs that failed (not counted in `runs` or in any statistic)
  /// Expected running time to find all targets: the steps of all runs over the runs that found
  /// all (COCO's ERT); infinity when none did.
  double ertSteps = 0.0;
};

/// A run that failed: runs.jsonl holds its error instead of its results.
struct BenchFailure {
  std::string scenario, config;
  std::uint64_t seed = 0;
  std::string error;  ///< the message `rbso run` would print
};

struct BenchOutcome {
  std::size_t total = 0;                 ///< runs of the experiment (all shards)
  std::size_t inShard = 0;               ///< runs of this shard
  std::size_t ran = 0;                   ///< runs finished by this invocation
  std::size_t skipped = 0;               ///< runs already in runs.jsonl
  double seconds = 0.0;                  ///< wall time of the runs
  std::vector<BenchSummaryRow> summary;  ///< over every run in the folder, as in summary.csv
  std::vector<BenchFailure> failures;    ///< the folder's failed runs (this invocation's and earlier)
};

/// Checks every (scenario, config) once (a bad key, name or value is a ConfigError before anything
/// runs), then runs the pending runs and writes the reports. A run that fails (e.g. its seed's robots
/// do not fit, or a component throws) is recorded as failed with its error and the others go on; it
/// is tried again when the experiment is run again into the same folder.
/// @throws ConfigError / UnknownNameError / MapFormatError for bad input; Error for I/O problems.
BenchOutcome runExperiment(const Experiment& experiment, const BenchOptions& options);

/// Combines the folders of shards (or partial runs) of one experiment into `outDir`: runs.jsonl
/// without duplicates, experiment.json, and the reports.
/// @throws ConfigError when the folders hold different experiments or are not bench folders.
std::size_t mergeBenchFolders(const std::vector<std::string>& folders, const std::string& outDir);

}  // namespace rbso
