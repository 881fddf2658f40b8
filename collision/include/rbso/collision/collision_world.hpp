#pragma once
/// @file
/// The collision world of a map on FCL: obstacles as exact FCL shapes (rectangles as boxes,
/// circles as spheres, polygons as a flat, non-closed mesh of their triangles at z = 0, so FCL's
/// closed-form sphere-triangle test applies and fcl#418, a shape inside a closed mesh being
/// missed, cannot happen), a dynamic AABB tree over them, and a second tree over robot discs for
/// robot-robot queries. Swept discs are capsules, met by libccd's MPR against boxes and triangles
/// with a tolerance far below the touching slack.
///
/// The 2-D world is embedded in 3-D at z = 0: obstacles are prisms (or flat triangles) through
/// z = 0, a robot disc is a sphere and a swept disc is a capsule lying in the plane. Their
/// intersections with the prisms are exactly the 2-D ones, since the plane z = 0 is where the round
/// shapes are widest.
///
/// All queries are const and thread-safe: OMPL calls validity checkers from several threads.
/// setRobots() is the only mutator and must not race with queries.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace rbso {

/// Result of a range-sensor ray cast.
struct RayHit {
  double distance = 0.0;  ///< distance from the ray origin to the hit, units
  Vec2 point{0.0, 0.0};   ///< the hit point
  int obstacle = -1;      ///< index into World::obstacles; -1 for the map bounds
};

/// Collision queries against the static obstacles of one World and a set of robot discs.
class CollisionWorld final : public CollisionChecker {
 public:
  /// Builds FCL objects for every obstacle of `world` (copied; the world need not outlive this).
  explicit CollisionWorld(const World& world);
  ~CollisionWorld() override;

  const World& world() const override;

  /// True when a disc of radius r >= 0 at `center` lies within the bounds and overlaps no obstacle
  /// (touching counts as free).
  bool discFree(const Vec2& center, double r) const override;

  /// True when the disc of radius r swept from `a` to `b` (a capsule) is free as discFree() is;
  /// exact for any segment length, so nothing tunnels through a thin wall.
  bool sweptDiscFree(const Vec2& a, const Vec2& b, double r) const override;

  /// Distance from `p` to the nearest obstacle (the bounds' edge is not an obstacle here);
  /// 0 when p is inside one; +infinity for a map without obstacles.
  double obstacleDistance(const Vec2& p) const override;

  /// First obstacle or bounds edge hit by the ray from `origin` along `direction` (any non-zero
  /// length) within `range`; nullopt when nothing is hit. Distance 0 when origin is blocked.
  std::optional<RayHit> rayCast(const Vec2& origin, const Vec2& direction, double range) const;

  /// Replaces the robot discs (centres, common radius r > 0).
  void setRobots(const std::vector<Vec2>& centers, double r);

  /// Indices (ascending) of the robots whose disc overlaps the disc of radius r at `center`
  /// (touching does not count), excluding robot `ignore` (-1: none).
  std::vector<int> robotsOverlapping(const Vec2& center, double r, int ignore = -1) const;

  /// Number of FCL collision objects built for the obstacles.
  std::size_t objectCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbso
