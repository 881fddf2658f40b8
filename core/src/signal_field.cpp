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
  // The target grid over the targets' bounding box: cells of side R (larger when that would make
  // more than ~1M cells). A point outside the box clamps to the edge cells, which still hold every
  // target within R of it.
  const double R = params_.influenceRadius;
  double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Vec2& t = targets_[i];
    if (!std::isfinite(t.x()) || !std::isfinite(t.y()))
      throw Error("signal: target " + std::to_string(i) + " is not finite");
    minX = i == 0 ? t.x() : std::min(minX, t.x());
    minY = i == 0 ? t.y() : std::min(minY, t.y());
    maxX = i == 0 ? t.x() : std::max(maxX, t.x());
    maxY = i == 0 ? t.y() : std::max(maxY, t.y());
  }
  // A hair over R, so that rounding in the cell index can never put a target within R of a point
  // two cells away from it.
  cellSize_ = std::max({R, (maxX - minX) / 1000.0, (maxY - minY) / 1000.0}) * (1.0 + 1e-9);
  originX_ = minX;
  originY_ = minY;
  cellsX_ = static_cast<long>(std::floor((maxX - minX) / cellSize_)) + 1;
  cellsY_ = static_cast<long>(std::floor((maxY - minY) / cellSize_)) + 1;
  std::vector<std::size_t> cellOfTarget(targets_.size());
  cellStart_.assign(static_cast<std::size_t>(cellsX_ * cellsY_) + 1, 0);
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const long cx = std::min(cellsX_ - 1, cellOf(targets_[i].x(), originX_));
    const long cy = std::min(cellsY_ - 1, cellOf(targets_[i].y(), originY_));
    cellOfTarget[i] = static_cast<std::size_t>(cy * cellsX_ + cx);
    ++cellStart_[cellOfTarget[i] + 1];
  }
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  items_.resize(targets_.size());
  std::vector<int> fill(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < targets_.size(); ++i)
    items_[static_cast<std::size_t>(fill[cellOfTarget[i]]++)] = static_cast<int>(i);
}

double SignalField::strength(double d) const {
  if (d > params_.influenceRadius) return 0.0;
  const double a = params_.a;
  return std::exp(-d / (a * a)) / (a * std::sqrt(M_PI));
}

SignalReading SignalField::read(const Vec2& p) const {
  // Targets beyond R contribute exactly 0, so visiting the candidates in index order gives the
  // same value (sums included, bit for bit) and the same source as a loop over every target.
  SignalReading reading;
  double strongest = 0.0;
  forEachCandidate(p, [&](int i) {
    if (!active_[static_cast<std::size_t>(i)]) return;
    const double s = strength((p - targets_[static_cast<std::size_t>(i)]).norm());
    if (s <= 0.0) return;
    reading.value = params_.combine == SignalCombine::Max ? std::max(reading.value, s) : reading.value + s;
    if (s > strongest) {
      strongest = s;
      reading.source = i;
    }
  });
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
