#pragma once
// A CollisionChecker test double on rbso::World's exact geometry (linear scans), so the strategy
// tests do not depend on the FCL collision world.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/world.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace rbso::test {

class ExactChecker : public CollisionChecker {
 public:
  explicit ExactChecker(World world) : world_(std::move(world)) {}
  const World& world() const override { return world_; }
  bool discFree(const Vec2& center, double r) const override {
    ++discQueries;
    return world_.discFree(center, r);
  }
  bool sweptDiscFree(const Vec2& a, const Vec2& b, double r) const override {
    if (!discFree(a, r) || !discFree(b, r)) return false;  // bounds are convex: the ends suffice
    for (const Shape& s : world_.obstacles) {
      if (segmentDistance(s, a, b) < r) return false;
    }
    return true;
  }
  double obstacleDistance(const Vec2& p) const override {
    double best = std::numeric_limits<double>::infinity();
    for (const Shape& s : world_.obstacles) best = std::min(best, distance(s, p));
    return best;
  }
  std::optional<RayHit> rayCast(const Vec2& origin, const Vec2& direction, double range) const override {
    std::optional<RayHit> best;
    const Vec2 u = direction.normalized();
    for (int i = 0; i < static_cast<int>(world_.obstacles.size()); ++i) {
      const auto t = rayHit(world_.obstacles[i], origin, u, range);
      if (t && (!best || *t < best->distance)) best = RayHit{*t, origin + *t * u, i};
    }
    return best;
  }
  void setRobots(const std::vector<Vec2>& centers, double r) override {
    robots_ = centers;
    robotRadius_ = r;
  }
  std::vector<int> robotsOverlapping(const Vec2& center, double r, int ignore) const override {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(robots_.size()); ++i) {
      if (i != ignore && (robots_[i] - center).norm() < r + robotRadius_) out.push_back(i);
    }
    return out;
  }

  mutable long discQueries = 0;  ///< number of discFree() calls, for termination checks

 private:
  World world_;
  std::vector<Vec2> robots_;
  double robotRadius_ = 0.0;
};

/// An obstacle-free square map [0, side]^2.
inline World openWorld(double side) {
  World w;
  w.name = "open";
  w.bounds = {{0.0, 0.0}, {side, side}};
  return w;
}

}  // namespace rbso::test
