#include "rbso/core/signal_field.hpp"

#include "rbso/core/error.hpp"

#include <cmath>

namespace rbso {

SignalField::SignalField(SignalParams params, std::vector<Vec2> targets)
    : params_(params), targets_(std::move(targets)), active_(targets_.size(), true) {
  const SourceLocation here{"signal", 0};
  if (!(params_.a > 0.0) || !std::isfinite(params_.a)) throw ConfigError(here, "signal.a", "must be > 0");
  if (!(params_.influenceRadius > 0.0) || !std::isfinite(params_.influenceRadius)) {
    throw ConfigError(here, "signal.influence_radius", "must be > 0");
  }
  if (!(params_.captureDistance > 0.0) || !(params_.captureDistance <= params_.influenceRadius)) {
    throw ConfigError(here, "signal.capture_distance", "must be > 0 and <= influence_radius");
  }
}

double SignalField::strength(double d) const {
  if (d > params_.influenceRadius) return 0.0;
  const double a = params_.a;
  return std::exp(-d / (a * a)) / (a * std::sqrt(M_PI));
}

SignalReading SignalField::read(const Vec2& p) const {
  SignalReading reading;
  double strongest = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    if (!active_[i]) continue;
    const double s = strength((p - targets_[i]).norm());
    if (s <= 0.0) continue;
    reading.value = params_.combine == SignalCombine::Max ? std::max(reading.value, s) : reading.value + s;
    if (s > strongest) {
      strongest = s;
      reading.source = static_cast<int>(i);
    }
  }
  return reading;
}

int SignalField::targetWithinCapture(const Vec2& p) const {
  int best = -1;
  double bestDistance = params_.captureDistance;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const double d = (p - targets_[i]).norm();
    if (active_[i] && d <= bestDistance) {
      best = static_cast<int>(i);
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace rbso
