#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/signal_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace rbso {
namespace {

TEST(SignalField, MatchesPaperEquationOne) {
  const SignalField f(SignalParams{}, {{0, 0}});
  const double a = 10.0;
  for (double d : {0.0, 1.0, 10.0, 50.0, 100.0}) {
    EXPECT_DOUBLE_EQ(f.strength(d), std::exp(-d / (a * a)) / (a * std::sqrt(M_PI))) << d;
  }
  EXPECT_EQ(f.strength(100.0001), 0.0);  // beyond R: silent
}

TEST(SignalField, CaptureThresholdIsTheSignalAtEpsilon) {
  const SignalField f(SignalParams{}, {{0, 0}});
  EXPECT_DOUBLE_EQ(f.captureThreshold(), f.strength(10.0));
  EXPECT_GT(f.read({9.9, 0}).value, f.captureThreshold());
  EXPECT_LT(f.read({10.1, 0}).value, f.captureThreshold());
  EXPECT_EQ(f.targetWithinCapture({9.9, 0}), 0);
  EXPECT_EQ(f.targetWithinCapture({10.1, 0}), -1);
}

// Property: with max, the reading equals the strongest single target and names it; with sum it
// is the total; silenced targets contribute nothing.
TEST(SignalField, CombinesBroadcastingTargetsByMaxOrSum) {
  const std::vector<Vec2> targets = {{0, 0}, {60, 0}, {30, 40}};
  SignalParams maxParams;
  SignalParams sumParams;
  sumParams.combine = SignalCombine::Sum;
  SignalField fmax(maxParams, targets), fsum(sumParams, targets);
  fmax.setActive(2, false);
  fsum.setActive(2, false);
  Rng rng(5);
  for (int i = 0; i < 10000; ++i) {
    const Vec2 p(rng.uniform(-120, 180), rng.uniform(-120, 160));
    const double s0 = fmax.strength((p - targets[0]).norm());
    const double s1 = fmax.strength((p - targets[1]).norm());
    const SignalReading r = fmax.read(p);
    EXPECT_DOUBLE_EQ(r.value, std::max(s0, s1));
    EXPECT_EQ(r.source, s0 == 0 && s1 == 0 ? -1 : (s0 >= s1 ? 0 : 1));
    EXPECT_NEAR(fsum.read(p).value, s0 + s1, 1e-15);
  }
}

TEST(SignalField, DecreasesWithDistance) {
  const SignalField f(SignalParams{}, {{0, 0}});
  for (double d = 0.0; d < 100.0; d += 0.5) EXPECT_GT(f.strength(d), f.strength(d + 0.5));
}

// The target grid must answer exactly what a loop over every target answers (bit for bit, sums
// included), for points inside, at the edge of and far outside the targets' box, with some
// targets silenced.
TEST(SignalField, GridReadingsEqualTheLoopOverEveryTarget) {
  for (SignalCombine combine : {SignalCombine::Max, SignalCombine::Sum}) {
    Rng rng(combine == SignalCombine::Max ? 71 : 72);
    std::vector<Vec2> targets;
    for (int i = 0; i < 400; ++i) targets.emplace_back(rng.uniform(0.0, 3000.0), rng.uniform(0.0, 2000.0));
    for (int i = 0; i < 20; ++i) targets.push_back(targets[static_cast<std::size_t>(i)]);  // duplicates
    SignalParams params;
    params.influenceRadius = 150.0;
    params.combine = combine;
    SignalField field(params, targets);
    for (int i = 0; i < 400; i += 7) field.setActive(i, false);
    for (int k = 0; k < 20000; ++k) {
      const Vec2 p(rng.uniform(-400.0, 3400.0), rng.uniform(-400.0, 2400.0));
      SignalReading expected;
      double strongest = 0.0;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        if (!field.active(static_cast<int>(i))) continue;
        const double s = field.strength((p - targets[i]).norm());
        if (s <= 0.0) continue;
        expected.value = combine == SignalCombine::Max ? std::max(expected.value, s) : expected.value + s;
        if (s > strongest) {
          strongest = s;
          expected.source = static_cast<int>(i);
        }
      }
      const SignalReading got = field.read(p);
      ASSERT_EQ(got.value, expected.value) << p.transpose();
      ASSERT_EQ(got.source, expected.source) << p.transpose();
    }
  }
}

TEST(SignalField, RefusesOutOfRangeParameters) {
  SignalParams p;
  p.a = 0;
  EXPECT_THROW(SignalField(p, {}), ConfigError);
  p = SignalParams{};
  p.captureDistance = 200;
  EXPECT_THROW(SignalField(p, {}), ConfigError);
}

}  // namespace
}  // namespace rbso
