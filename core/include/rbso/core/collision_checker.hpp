#pragma once
/// @file
/// The collision queries the mission engine and the planners need, as an interface declared in
/// core/ so that core/ links nothing above it. rbso::CollisionWorld (collision/, on FCL) is the
/// implementation.

#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <vector>

namespace rbso {

/// The static-obstacle queries planners and the mission engine ask, and nothing else (ray casts
/// and robot discs are rbso::CollisionWorld's own). All queries are const and thread-safe.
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
};

}  // namespace rbso
