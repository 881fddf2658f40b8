#pragma once
/// @file
/// The statistics `rbso bench` compares configs with (comparisons.csv, report.md): paired by seed,
/// non-parametric, as the metaheuristics literature compares them. Written here: Debian has no C++
/// library with the Wilcoxon signed-rank test, and these are short. Each is tested against hand
/// computations and published examples, and the Wilcoxon test against Debian 12's SciPy 1.10
/// (tests/experiment/bench_stats_test.cpp). Internal to the experiments module.

#include <cstdint>
#include <vector>

namespace rbso::experiment {

/// Two-sided p-value of the Wilcoxon signed-rank test on paired differences, as
/// scipy.stats.wilcoxon(x, y) with its defaults gives it (SciPy 1.10: zero_method "wilcox",
/// no continuity correction, method "auto"):
/// - n <= 50 differences and none zero: the exact distribution of the positive-rank sum (tied
///   ranks averaged, the sum truncated to an integer, as SciPy does);
/// - otherwise: zero differences dropped, the normal approximation with the tie correction.
/// Returns 1 when every difference is zero (SciPy raises), NaN for no differences.
double wilcoxonTwoSided(const std::vector<double>& differences);

/// Holm-Bonferroni adjusted p-values, in the order given: with p sorted ascending, the k-th (from
/// 0) becomes max over j <= k of min(1, (m - j) p_j).
std::vector<double> holmAdjusted(const std::vector<double>& p);

/// Vargha-Delaney A12: P(a > b) + P(a = b) / 2 over all pairs of one value of a and one of b.
/// 0.5 when either is empty.
double varghaDelaneyA12(const std::vector<double>& a, const std::vector<double>& b);

/// The median of `values` with a percentile bootstrap confidence interval: `resamples` resamples
/// with replacement drawn by rbso's generator from `seed`, the interval's ends the (1 - level) / 2
/// and (1 + level) / 2 quantiles (linear interpolation) of the resampled medians.
struct MedianInterval {
  double median = 0.0, low = 0.0, high = 0.0;
};
MedianInterval bootstrapMedian(const std::vector<double>& values, int resamples, std::uint64_t seed,
                               double level = 0.95);

/// Expected running time (COCO / IOHprofiler): the steps of all runs over the number of runs that
/// reached the goal; infinity when none did.
double expectedRunningTime(const std::vector<double>& stepsOfEveryRun, int successes);

}  // namespace rbso::experiment
