#pragma once
/// @file
/// Pictures of a run: snapshots like the paper's Fig. 3 (hollow robots, targets green until found
/// then red, the paths driven so far as lines) and a plot of targets found against time.

#include "rbso/engine/mission.hpp"
#include "rbso/core/world.hpp"

#include <string>

namespace rbso {

/// The world at `step` (clamped to the recorded steps): robot paths from step 0, robots as hollow
/// circles of radius `robotRadius`, targets red once captured at or before `step`, else green.
/// Needs a recorded trajectory.
std::string renderSnapshotSvg(const World& world, const RunRecord& record, int robots, int step,
                              double robotRadius);

/// One iteration of a trace (docs/algorithm.md §8, `--trace`): pbest positions as dots coloured by group,
/// group centres ringed, the generated goals as crosses, a line from each robot's position to its
/// assigned goal, and the targets (green: still broadcasting at the iteration's start).
std::string renderIterationSvg(const World& world, const IterationRecord& iteration,
                               const std::vector<Vec2>& targets, const std::vector<bool>& targetFound,
                               double robotRadius);

/// Targets found against simulated time (s), a step line from 0 to the run's end.
std::string renderProgressSvg(const RunRecord& record, double dt, const std::string& title);

}  // namespace rbso
