#pragma once
/// @file
/// The targets' signal (paper eq. 1, SPEC section 2): s(d) = exp(-d / a^2) / (a sqrt(pi)) for
/// d <= R, else 0; the fitness at a point combines the targets that still broadcast.

#include "rbso/core/geometry.hpp"

#include <string>
#include <vector>

namespace rbso {

/// How the readings of several targets combine at one point.
enum class SignalCombine { Max, Sum };

/// Parameters of the signal model.
struct SignalParams {
  double a = 10.0;                 ///< attenuation coefficient, > 0 (paper Table 2: 10)
  double influenceRadius = 100.0;  ///< R, units, > 0: beyond it a target is silent
  double captureDistance = 10.0;   ///< epsilon, units, > 0 and <= R: capture when this close
  SignalCombine combine = SignalCombine::Max;
};

/// One sensor reading: the fitness and the target that produced it (-1: no signal).
struct SignalReading {
  double value = 0.0;
  int source = -1;
};

/// The signal of a fixed set of targets, some of which may have stopped broadcasting.
/// Thread-safe for concurrent reads; setActive() must not race with reads.
class SignalField {
 public:
  /// @throws ConfigError (key signal.*) when a parameter is out of range.
  SignalField(SignalParams params, std::vector<Vec2> targets);

  /// s(d) of one target at distance d >= 0.
  double strength(double d) const;
  /// The capture threshold sigma = s(epsilon): a reading above it means a target is within epsilon.
  double captureThreshold() const { return strength(params_.captureDistance); }
  /// Fitness at p over the broadcasting targets; `source` is the strongest contributor.
  SignalReading read(const Vec2& p) const;
  /// Index of a broadcasting target within epsilon of p (the nearest), or -1.
  int targetWithinCapture(const Vec2& p) const;

  void setActive(int target, bool active) { active_.at(target) = active; }
  bool active(int target) const { return active_.at(target); }
  const std::vector<Vec2>& targets() const { return targets_; }
  const SignalParams& params() const { return params_; }

 private:
  SignalParams params_;
  std::vector<Vec2> targets_;
  std::vector<bool> active_;
};

}  // namespace rbso
