#pragma once
/// @file
/// The targets' signal (paper eq. 1, docs/algorithm.md §2): s(d) = exp(-d / a^2) / (a sqrt(pi)) for
/// d <= R, else 0; the fitness at a point combines the targets that still broadcast.

#include "rbso/core/geometry.hpp"

#include <algorithm>
#include <cmath>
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

/// The signal of a fixed set of targets, some of which may have stopped broadcasting. Targets are
/// kept in a uniform grid (cells of side >= R), so a reading visits only the targets near it.
/// Not thread-safe (readings share a scratch buffer): one instance per mission.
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

  /// Calls f(index) in ascending index order for every target that may lie within the influence
  /// radius R of p (a superset from the target grid: cells of side >= R, the 3 x 3 around p), so
  /// f can do exactly what a loop over all targets would, in the same order, at O(1) expected cost.
  template <class F>
  void forEachCandidate(const Vec2& p, F&& f) const {
    candidates_.clear();
    const long cx = cellOf(p.x(), originX_), cy = cellOf(p.y(), originY_);
    for (long y = std::max(0L, cy - 1); y <= std::min(cellsY_ - 1, cy + 1); ++y) {
      for (long x = std::max(0L, cx - 1); x <= std::min(cellsX_ - 1, cx + 1); ++x) {
        const std::size_t cell = static_cast<std::size_t>(y * cellsX_ + x);
        candidates_.insert(candidates_.end(), items_.begin() + cellStart_[cell],
                           items_.begin() + cellStart_[cell + 1]);
      }
    }
    std::sort(candidates_.begin(), candidates_.end());
    for (int t : candidates_) f(t);
  }

  void setActive(int target, bool active) { active_.at(target) = active; }
  bool active(int target) const { return active_.at(target); }
  const std::vector<Vec2>& targets() const { return targets_; }
  const SignalParams& params() const { return params_; }

 private:
  long cellOf(double coordinate, double origin) const {
    const double k = std::floor((coordinate - origin) / cellSize_);
    return static_cast<long>(std::clamp(k, -1.0, static_cast<double>(std::max(cellsX_, cellsY_))));
  }

  SignalParams params_;
  std::vector<Vec2> targets_;
  std::vector<bool> active_;
  // The target grid: cell (x, y) holds items_[cellStart_[y * cellsX_ + x] ...] (ascending indices).
  double originX_ = 0.0, originY_ = 0.0, cellSize_ = 1.0;
  long cellsX_ = 1, cellsY_ = 1;
  std::vector<int> cellStart_, items_;
  mutable std::vector<int> candidates_;
};

}  // namespace rbso
