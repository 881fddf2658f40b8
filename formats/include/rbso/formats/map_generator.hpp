#pragma once
/// @file
/// Seeded generators of paper-style worlds (paper Fig. 2: random axis-aligned rectangles in a box)
/// and of free positions for targets and robots.

#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"

#include <vector>

namespace rbso {

/// Parameters of a random-rectangle map. Sizes and gaps in map units.
struct RectMapSpec {
  Rect bounds{{0.0, 0.0}, {1000.0, 1000.0}};
  int count = 20;           ///< number of rectangles, >= 0
  double minSize = 40.0;    ///< smallest side length, > 0
  double maxSize = 160.0;   ///< largest side length, >= minSize
  double minGap = 30.0;     ///< minimum clearance between rectangles and to the bounds' edge, >= 0
  int maxAttempts = 10000;  ///< placement attempts before giving up on the remaining rectangles
};

/// Random axis-aligned rectangles placed by rejection so that every two are at least minGap apart
/// (and minGap from the bounds' edge). Deterministic for a given Rng state.
/// @throws GeometryError when fewer than `count` rectangles fit within `maxAttempts` draws.
World generateRectMap(const RectMapSpec& spec, Rng& rng);

/// `n` points uniformly drawn where a disc of radius `clearance` is free in `world`, at least
/// `separation` apart from each other and from `avoid`. Deterministic for a given Rng state.
/// @throws GeometryError when the points do not fit (after a bounded number of draws).
std::vector<Vec2> sampleFreePoints(const World& world, int n, double clearance, double separation, Rng& rng,
                                   const std::vector<Vec2>& avoid = {});

/// As sampleFreePoints, but returns the points that fit (at most `n`) instead of throwing when
/// fewer fit: the same draws, so the first points equal sampleFreePoints'.
std::vector<Vec2> sampleFreePointsUpTo(const World& world, int n, double clearance, double separation,
                                       Rng& rng, const std::vector<Vec2>& avoid = {});

}  // namespace rbso
