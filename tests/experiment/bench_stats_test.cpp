// The bench statistics against hand computations (the exact null distribution of the signed-rank
// sum for small n is counted by hand below) and textbook definitions. python/tests compares the
// Wilcoxon p-values of a whole experiment with SciPy's.
#include "bench_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rbso::experiment {
namespace {

// Subsets of {1..5} by sum 0..15: 1 1 1 2 2 3 3 3 3 3 3 2 2 1 1 1 (32 in all); of {1..4} by sum
// 0..10: 1 1 1 2 2 2 2 2 1 1 1 (16).
TEST(Wilcoxon, ExactForSmallSamplesWithoutZeros) {
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({1, 2, 3, 4, 5}), 2.0 / 32.0);  // R+ = 15: P(R+ >= 15) = 1/32
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({-1, -2, -3, -4, -5}), 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({1, -2, 3, -4, 5}), 26.0 / 32.0);  // R+ = 9: 2 P(R+ <= 6) = 26/32
  // Tied magnitudes share ranks (1.5, 1.5, 3, 4): R+ = 7 of n = 4, 2 P(R+ >= 7) = 10/16.
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({1, 1, -2, 3}), 10.0 / 16.0);
  // R+ at the centre of the distribution: p = 1.
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({1, -2, -3, 4}), 1.0);  // R+ = 5 = (10 / 2)
}

TEST(Wilcoxon, OneDifferenceAllZeroAndNone) {
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({3}), 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({-3}), 1.0);
  EXPECT_DOUBLE_EQ(wilcoxonTwoSided({0, 0, 0}), 1.0);
  EXPECT_TRUE(std::isnan(wilcoxonTwoSided({})));
}

TEST(Wilcoxon, ZerosSwitchToTheNormalApproximationWithoutThem) {
  // {0, 1, 2, 3}: the zero dropped, n = 3, T = min(6, 0) = 0, mean 3, variance 3*4*7/24 = 3.5.
  const double z = (0.0 - 3.0) / std::sqrt(3.5);
  EXPECT_NEAR(wilcoxonTwoSided({0, 1, 2, 3}), std::erfc(std::abs(z) / std::sqrt(2.0)), 1e-15);
  // Ties correct the variance: {0, 1, 1, -1, 2}: ranks 2, 2, 2, 4; R+ = 8, R- = 2, n = 4;
  // variance (4*5*9 - 0.5*3*(9-1)) / 24 = (180 - 12) / 24 = 7.
  const double zt = (2.0 - 5.0) / std::sqrt(7.0);
  EXPECT_NEAR(wilcoxonTwoSided({0, 1, 1, -1, 2}), std::erfc(std::abs(zt) / std::sqrt(2.0)), 1e-15);
}

TEST(Wilcoxon, MoreThanFiftyUsesTheApproximation) {
  std::vector<double> d;
  for (int i = 1; i <= 60; ++i) d.push_back(i % 3 == 0 ? -i : i);
  // R- = 3 + 6 + ... + 60 = 630; n = 60: mean 915, variance 60*61*121/24 = 18452.5.
  const double z = (630.0 - 915.0) / std::sqrt(18452.5);
  EXPECT_NEAR(wilcoxonTwoSided(d), std::erfc(std::abs(z) / std::sqrt(2.0)), 1e-14);
}

TEST(Holm, AdjustsInRankOrderAndStaysMonotone) {
  const std::vector<double> p = holmAdjusted({0.01, 0.04, 0.03});
  // sorted 0.01, 0.03, 0.04 -> 3 x 0.01, max(0.03, 2 x 0.03), max(0.06, 1 x 0.04)
  EXPECT_DOUBLE_EQ(p[0], 0.03);
  EXPECT_DOUBLE_EQ(p[2], 0.06);
  EXPECT_DOUBLE_EQ(p[1], 0.06);
  EXPECT_EQ(holmAdjusted({0.5, 0.9}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(holmAdjusted({0.2}), (std::vector<double>{0.2}));
  EXPECT_TRUE(holmAdjusted({}).empty());
}

TEST(A12, CountsWinsAndHalfTies) {
  EXPECT_DOUBLE_EQ(varghaDelaneyA12({1, 2, 3}, {2, 2}), 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(varghaDelaneyA12({3, 4}, {1, 2}), 1.0);
  EXPECT_DOUBLE_EQ(varghaDelaneyA12({1, 2}, {3, 4}), 0.0);
  EXPECT_DOUBLE_EQ(varghaDelaneyA12({5, 5}, {5}), 0.5);
  EXPECT_DOUBLE_EQ(varghaDelaneyA12({}, {1}), 0.5);
  // A12(a, b) + A12(b, a) = 1
  const std::vector<double> a{1, 4, 4, 7, 9}, b{2, 4, 8};
  EXPECT_DOUBLE_EQ(varghaDelaneyA12(a, b) + varghaDelaneyA12(b, a), 1.0);
}

TEST(BootstrapMedian, DeterministicInsideTheDataAndAroundTheMedian) {
  const std::vector<double> v{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5};
  const MedianInterval a = bootstrapMedian(v, 2000, 42), b = bootstrapMedian(v, 2000, 42);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  EXPECT_DOUBLE_EQ(a.median, 4.0);
  EXPECT_LE(a.low, a.median);
  EXPECT_GE(a.high, a.median);
  EXPECT_GE(a.low, 1.0);
  EXPECT_LE(a.high, 9.0);
  EXPECT_LT(a.low, a.high);
  const MedianInterval same = bootstrapMedian({7, 7, 7}, 500, 1);
  EXPECT_EQ(same.low, 7.0);
  EXPECT_EQ(same.high, 7.0);
  const MedianInterval one = bootstrapMedian({2.5}, 500, 1);
  EXPECT_EQ(one.median, 2.5);
  EXPECT_EQ(one.low, 2.5);
  // The 50 % interval lies inside the 95 % one, and for n = 101 both lie well inside the quartiles.
  std::vector<double> w;
  for (int i = 0; i < 101; ++i) w.push_back(i);
  const MedianInterval i95 = bootstrapMedian(w, 4000, 7), i50 = bootstrapMedian(w, 4000, 7, 0.5);
  EXPECT_LE(i95.low, i50.low);
  EXPECT_GE(i95.high, i50.high);
  EXPECT_GT(i95.low, 25.0);  // far inside the quartiles for n = 101
  EXPECT_LT(i95.high, 75.0);
}

TEST(ExpectedRunningTime, TotalStepsOverSuccesses) {
  EXPECT_DOUBLE_EQ(expectedRunningTime({100, 200, 20000}, 2), 20300.0 / 2.0);
  EXPECT_DOUBLE_EQ(expectedRunningTime({100}, 1), 100.0);
  EXPECT_TRUE(std::isinf(expectedRunningTime({20000, 20000}, 0)));
}

}  // namespace
}  // namespace rbso::experiment
