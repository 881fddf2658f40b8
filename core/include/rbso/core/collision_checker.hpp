#pragma once
/// @file
/// The collision queries the mission engine and the planners need, as an interface declared in
/// core/ so that core/ links nothing above it. rbso::CollisionWorld (collision/, on FCL) is the
/// implementation.

#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <optional>
#include <vector>

namespace rbso {

/// Result of a range-sensor ray cast.
struct RayHit {
  double distance = 0.0;  ///< distance from the ray origin to the hit, units
  Vec2 point{0.0, 0.0};   ///< the hit point
  int obstacle = -1;      ///< index into World::obstacles; -1 for the map bounds
};

/// Static-obstacle and robot-robot collision queries. All queries are const and thread-safe;
/// setRobots() must not race with them.
class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  CollisionChecker() = default;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  /// The world the checker was built from.
  virtual const World& world() const = 0;
  /// True when a disc of radius r >= 0 at `center` lies within the bounds and overlaps no
  /// obstacle (touching counts as free).
  virtual bool discFree(const Vec2& center, double r) const = 0;
  /// True when the disc of radius r swept from a to b is free as discFree() is; exact for any
  /// segment length (nothing tunnels through a thin wall).
  virtual bool sweptDiscFree(const Vec2& a, const Vec2& b, double r) const = 0;
  /// Distance from p to the nearest obstacle (not the bounds); 0 inside one; +inf without any.
  virtual double obstacleDistance(const Vec2& p) const = 0;
  /// First obstacle or bounds edge hit along the ray within `range`; nullopt when none.
  virtual std::optional<RayHit> rayCast(const Vec2& origin, const Vec2& direction, double range) const = 0;
  /// Replaces the robot discs (centres, common radius r > 0).
  virtual void setRobots(const std::vector<Vec2>& centers, double r) = 0;
  /// Indices (ascending) of robots whose disc overlaps the disc of radius r at `center` (touching
  /// does not count), excluding robot `ignore` (-1: none).
  virtual std::vector<int> robotsOverlapping(const Vec2& center, double r, int ignore = -1) const = 0;
};

}  // namespace rbso
