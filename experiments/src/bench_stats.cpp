#include "bench_stats.hpp"

#include "bench_data.hpp"
#include "rbso/core/rng.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace rbso::experiment {
namespace {

// Average ranks (1-based) of `values`, ties sharing the mean of their ranks (scipy.stats.rankdata).
std::vector<double> averageRanks(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

// P(R+ = r), r = 0 .. n(n+1)/2, under the null: SciPy's recursion, halving as it goes.
std::vector<double> signedRankDistribution(std::size_t n) {
  std::vector<double> c{1.0};
  for (std::size_t k = 1; k <= n; ++k) {
    std::vector<double> next(k * (k + 1) / 2 + 1, 0.0);
    const std::size_t m = c.size();
    for (std::size_t i = 0; i < m; ++i) next[i] += 0.5 * c[i];
    for (std::size_t i = 0; i < m; ++i) next[next.size() - m + i] += 0.5 * c[i];
    c = std::move(next);
  }
  return c;
}

double normalUpperTail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

}  // namespace

double wilcoxonTwoSided(const std::vector<double>& differences) {
  if (differences.empty()) return std::numeric_limits<double>::quiet_NaN();
  const bool anyZero = std::any_of(differences.begin(), differences.end(), [](double d) { return d == 0.0; });
  const bool exact = differences.size() <= 50 && !anyZero;
  std::vector<double> d;
  for (double v : differences) {
    if (exact || v != 0.0) d.push_back(v);
  }
  if (d.empty()) return 1.0;  // every difference zero: no evidence either way (SciPy raises)
  std::vector<double> magnitudes(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) magnitudes[i] = std::abs(d[i]);
  const std::vector<double> ranks = averageRanks(magnitudes);
  double plus = 0.0, minus = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0.0 ? plus : minus) += d[i] != 0.0 ? ranks[i] : 0.0;
  const double count = static_cast<double>(d.size());
  if (exact) {
    const std::vector<double> pmf = signedRankDistribution(d.size());
    const auto r = static_cast<std::size_t>(plus);  // truncated, as SciPy's int(r_plus)
    if (r == (pmf.size() - 1) / 2) return 1.0;
    double less = 0.0, greater = 0.0;
    for (std::size_t k = 0; k <= r; ++k) less += pmf[k];
    for (std::size_t k = r; k < pmf.size(); ++k) greater += pmf[k];
    return std::clamp(2.0 * std::min(less, greater), 0.0, 1.0);
  }
  const double t = std::min(plus, minus);
  const double mean = count * (count + 1.0) * 0.25;
  double var = count * (count + 1.0) * (2.0 * count + 1.0);
  std::vector<double> sorted = ranks;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i]) ++j;
    const double ties = static_cast<double>(j - i + 1);
    if (ties > 1.0) var -= 0.5 * ties * (ties * ties - 1.0);
    i = j + 1;
  }
  const double se = std::sqrt(var / 24.0);
  if (se == 0.0) return 1.0;
  const double z = (t - mean) / se;
  return std::min(1.0, 2.0 * normalUpperTail(std::abs(z)));
}

std::vector<double> holmAdjusted(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> out(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[order[k]]));
    out[order[k]] = running;
  }
  return out;
}

double varghaDelaneyA12(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) return 0.5;
  double wins = 0.0;
  for (double x : a) {
    for (double y : b) wins += x > y ? 1.0 : x == y ? 0.5 : 0.0;
  }
  return wins / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

MedianInterval bootstrapMedian(const std::vector<double>& values, int resamples, std::uint64_t seed,
                               double level) {
  MedianInterval out;
  if (values.empty()) return out;
  out.median = out.low = out.high = quantile(values, 0.5);
  if (resamples < 1) return out;
  Rng rng(seed);
  std::vector<double> medians;
  medians.reserve(static_cast<std::size_t>(resamples));
  std::vector<double> sample(values.size());
  for (int b = 0; b < resamples; ++b) {
    for (double& v : sample) v = values[rng.index(values.size())];
    medians.push_back(quantile(sample, 0.5));
  }
  out.low = quantile(medians, 0.5 * (1.0 - level));
  out.high = quantile(medians, 0.5 * (1.0 + level));
  return out;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double k = (static_cast<double>(values.size()) - 1.0) * q;
  const std::size_t lo = static_cast<std::size_t>(k);
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (values[hi] - values[lo]) * (k - static_cast<double>(lo));
}

double expectedRunningTime(const std::vector<double>& stepsOfEveryRun, int successes) {
  if (successes <= 0) return std::numeric_limits<double>::infinity();
  return std::accumulate(stepsOfEveryRun.begin(), stepsOfEveryRun.end(), 0.0) / successes;
}

}  // namespace rbso::experiment
