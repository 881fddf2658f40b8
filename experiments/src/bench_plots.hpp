#pragma once
/// @file
/// The SVG charts `rbso bench` writes per scenario, and the numbers behind them: targets found over
/// simulated time (median line and interquartile band per config) and box plots of steps to all
/// targets and of total path length. Each chart is a self-contained SVG document (no external CSS
/// or fonts) with a white background, axes, a legend and one colour-blind-safe colour per config.
/// Internal to the experiments module (experiments/src).

#include "bench_data.hpp"

#include <string>
#include <vector>

namespace rbso::experiment {

/// Median and interquartile band of "targets found" against simulated time, per config.
struct ProgressSeries {
  std::string config;
  std::vector<double> time;  ///< simulated seconds: a grid shared by all configs, 0 to the longest run's end
  std::vector<double> median, q1, q3;  ///< over the config's runs at each grid time; empty when runs == 0
  int runs = 0;
};

/// One series per config, in `configs` order, over `runs` (those of one scenario; runs of configs not
/// listed are ignored, also for the horizon). The grid has `samples` (at least 2) evenly spaced times
/// from 0 to the latest end (simulated_time_s) of the listed configs' runs. At a grid time a run
/// counts its captures at or before it, so a run that ended earlier keeps its final count. The time
/// grid is empty when no listed config has runs.
std::vector<ProgressSeries> progressSeries(const std::vector<ConfigInfo>& configs,
                                           const std::vector<RunRecord>& runs, int samples = 101);

/// The empirical run-time distribution of one config: the fraction of its runs that had found every
/// target by step t, as a step function (points (steps[k], fraction[k]), vertical at each success).
struct RuntimeDistribution {
  std::string config;
  int runs = 0;
  double budget = 0.0;  ///< the largest mission.max_steps of its runs
  std::vector<double> steps, fraction;
};
std::vector<RuntimeDistribution> runtimeDistributions(const std::vector<ConfigInfo>& configs,
                                                      const std::vector<RunRecord>& runs);

/// Box-plot numbers of one config: min, q1, median, q3, max (Tukey whiskers at 1.5 IQR, outliers listed),
/// count.
struct BoxStats {
  std::string config;
  int count = 0;  ///< runs with a numeric value of the field; all numbers are 0 when none
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
  double whiskerLo = 0, whiskerHi = 0;  ///< the extreme values within 1.5 IQR of the box
  std::vector<double> outliers;         ///< the values beyond the whiskers, ascending
};

/// Box-plot numbers of the numeric top-level results key `field` (e.g. "steps_to_all",
/// "path_length_total"), one per config in `configs` order. Runs where the key is missing or not a
/// number are left out: for "steps_to_all" (null unless every target was found) that keeps only the
/// runs that found all targets. Quartiles interpolate linearly (see quantile()).
std::vector<BoxStats> boxStats(const std::vector<ConfigInfo>& configs, const std::vector<RunRecord>& runs,
                               const std::string& field);

/// A chart: its file name (e.g. "paper-targets-over-time.svg") and its SVG document.
struct PlotFile {
  std::string name;
  std::string svg;
};

/// The charts of one scenario, over the `runs` whose scenario is `scenario`:
/// "<scenario>-targets-over-time.svg" (targets found vs simulated time: median line and IQR band per
/// config), "<scenario>-steps-to-all.svg" (box plot of steps to all targets, over the runs that
/// found all; the subtitle and legend give the counts), "<scenario>-path-length.svg" (box plot of
/// the total path length) and "<scenario>-runtime-distribution.svg" (the fraction of runs that had
/// found all targets by step t).
/// A config without runs keeps its colour and legend entry ("no runs") and is drawn empty.
std::vector<PlotFile> benchPlots(const std::string& scenario, const std::vector<ConfigInfo>& configs,
                                 const std::vector<RunRecord>& runs);

}  // namespace rbso::experiment
