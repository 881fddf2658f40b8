#pragma once
/// @file
/// Writers of a run's files: results.json and trajectory.csv (both atomic), and the resolved
/// configuration as JSON.

#include "rbso/engine/mission.hpp"
#include "rbso/formats/scenario.hpp"

#include <string>
#include <utility>
#include <vector>

namespace rbso {

/// Dotted (key, YAML value text) pairs, as resolvedSettings() gives.
using Settings = std::vector<std::pair<std::string, std::string>>;

/// Facts about a run that the record does not hold.
struct RunInfo {
  std::string version;    ///< rbso version
  double wallTime = 0.0;  ///< s, of the whole run
  Settings config;        ///< fully resolved configuration (scenario + components' parameters)
};

/// The results.json document (docs/algorithm.md §8, issue 3's field list) as text.
std::string resultsJson(const Scenario& scenario, const RunRecord& record, const RunInfo& info);

/// trajectory.csv: header "step,robot,x,y", one row per robot per step from step 0; numbers in
/// shortest round-trip form, so a reader recovers the exact positions.
std::string trajectoryCsv(const RunRecord& record, int robots);
/// The pieces of trajectory.csv, for writing it as the mission runs: the header line, and the
/// rows of one step (appended to `out`).
std::string trajectoryCsvHeader();
void appendTrajectoryCsvRows(std::string& out, int step, const std::vector<Vec2>& positions);

/// Writes `resultsJson` to DIR/results.json and `trajectoryCsv` to DIR/trajectory.csv atomically
/// (trajectory only when recorded and `writeTrajectory`: a trajectory recorded only to draw
/// pictures is not written). Creates DIR.
void writeRunFiles(const std::string& dir, const Scenario& scenario, const RunRecord& record,
                   const RunInfo& info, bool writeTrajectory = true);

}  // namespace rbso
