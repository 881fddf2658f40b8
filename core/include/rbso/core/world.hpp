#pragma once
/// @file
/// The static world of a mission: bounds, obstacles and (optionally) targets and robot starts.

#include "rbso/core/geometry.hpp"

#include <string>
#include <vector>

namespace rbso {

/// A 2-D map: axis-aligned bounds and obstacles inside them, plus the targets and robot starts a
/// file may list. Obstacles may overlap each other and the bounds' edge; the region outside the
/// bounds counts as blocked.
struct World {
  std::string name;
  Rect bounds{{0.0, 0.0}, {1000.0, 1000.0}};
  std::vector<Shape> obstacles;
  std::vector<Vec2> targets;      ///< Listed targets (may be empty: the scenario places them).
  std::vector<Vec2> robotStarts;  ///< Listed robot starts (may be empty).

  /// True when p is inside the bounds and outside every obstacle (exact geometry; a linear scan,
  /// meant for validation, not for hot loops: use CollisionWorld there).
  bool pointFree(const Vec2& p) const;
  /// True when a disc of radius r centred at p lies inside the bounds and overlaps no obstacle
  /// (touching allowed). Exact geometry, linear scan.
  bool discFree(const Vec2& p, double r) const;
  /// Area of the bounds not covered by obstacles, estimated on a regular grid of `samples` points
  /// per axis (obstacles may overlap, so their areas cannot simply be summed).
  double freeArea(int samples = 400) const;
};

}  // namespace rbso
