#pragma once
// The one CollisionChecker test double: core's exact geometry (linear scans), the reference the
// planners and strategies are tested against, independent of FCL. Touching counts as free, up to a
// slack of 1e-13 of the map's scale (the same convention as rbso::CollisionWorld). Counts its
// discFree() calls (strategy tests check termination with it).

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rbso::test {

class ExactChecker : public CollisionChecker {
 public:
  explicit ExactChecker(World world) : world_(std::move(world)) {
    double scale = 1.0;
    auto widen = [&](const Rect& r) {
      scale = std::max({scale, r.min.cwiseAbs().maxCoeff(), r.max.cwiseAbs().maxCoeff()});
    };
    widen(world_.bounds);
    for (const Shape& s : world_.obstacles) widen(boundingBox(s));
    slack_ = 1e-13 * scale;
  }

  const World& world() const override { return world_; }

  bool discFree(const Vec2& c, double r) const override {
    ++discQueries;
    if (!inBounds(c, r)) return false;
    for (const Shape& s : world_.obstacles) {
      if (distance(s, c) < r - slack_) return false;
    }
    return true;
  }

  bool sweptDiscFree(const Vec2& a, const Vec2& b, double r) const override {
    if (!inBounds(a, r) || !inBounds(b, r)) return false;
    for (const Shape& s : world_.obstacles) {
      if (segmentDistance(s, a, b) < r - slack_) return false;
    }
    return true;
  }

  double obstacleDistance(const Vec2& p) const override {
    double best = std::numeric_limits<double>::infinity();
    for (const Shape& s : world_.obstacles) best = std::min(best, distance(s, p));
    return best;
  }

  mutable long discQueries = 0;  ///< number of discFree() calls

 private:
  bool inBounds(const Vec2& c, double r) const {
    const Rect& b = world_.bounds;
    return c.x() - r >= b.min.x() && c.x() + r <= b.max.x() && c.y() - r >= b.min.y() &&
           c.y() + r <= b.max.y();
  }

  World world_;
  double slack_ = 0.0;
};

/// An obstacle-free square map [0, side]^2.
inline World openWorld(double side) {
  World w;
  w.name = "open";
  w.bounds = {{0.0, 0.0}, {side, side}};
  return w;
}

// The independent check of a planned path: every segment keeps the disc at least r - 1e-9 from
// every obstacle (exact core geometry) and inside the bounds (both ends, the bounds being convex).
inline bool pathClear(const World& world, const std::vector<Vec2>& path, double r,
                      std::string* why = nullptr) {
  const double tol = 1e-9;
  auto inside = [&](const Vec2& p) {
    const Rect& b = world.bounds;
    return p.x() - r >= b.min.x() - tol && p.x() + r <= b.max.x() + tol && p.y() - r >= b.min.y() - tol &&
           p.y() + r <= b.max.y() + tol;
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!inside(path[i])) {
      if (why) *why = "point " + std::to_string(i) + " leaves the bounds";
      return false;
    }
    if (i == 0) continue;
    for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
      const double d = segmentDistance(world.obstacles[k], path[i - 1], path[i]);
      if (d < r - tol) {
        if (why) {
          *why = "segment " + std::to_string(i - 1) + " comes " + std::to_string(r - d) +
                 " too close to obstacle " + std::to_string(k);
        }
        return false;
      }
    }
  }
  return true;
}

}  // namespace rbso::test
