#include "rbso/formats/map_generator.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <string>

namespace rbso {
namespace {

/// Euclidean distance between two axis-aligned rectangles (0 when they overlap or touch).
double rectGap(const Rect& a, const Rect& b) {
  const double dx = std::max({0.0, a.min.x() - b.max.x(), b.min.x() - a.max.x()});
  const double dy = std::max({0.0, a.min.y() - b.max.y(), b.min.y() - a.max.y()});
  return std::hypot(dx, dy);
}

bool finite(double v) { return std::isfinite(v); }

std::string num(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void checkSpec(const RectMapSpec& spec) {
  validate(spec.bounds);
  if (spec.count < 0) throw GeometryError("random rectangle map: count must be >= 0");
  if (!finite(spec.minSize) || !(spec.minSize > 0.0)) {
    throw GeometryError("random rectangle map: min_size must be a finite number > 0");
  }
  if (!finite(spec.maxSize) || spec.maxSize < spec.minSize) {
    throw GeometryError("random rectangle map: max_size must be a finite number >= min_size");
  }
  if (!finite(spec.minGap) || spec.minGap < 0.0) {
    throw GeometryError("random rectangle map: min_gap must be a finite number >= 0");
  }
  if (spec.maxAttempts < 0) throw GeometryError("random rectangle map: max_attempts must be >= 0");
}

}  // namespace

World generateRectMap(const RectMapSpec& spec, Rng& rng) {
  checkSpec(spec);
  World world;
  world.name = "random-rects";
  world.bounds = spec.bounds;

  const double gap = spec.minGap;
  std::vector<Rect> placed;
  placed.reserve(static_cast<std::size_t>(spec.count));
  int attempts = 0;
  while (static_cast<int>(placed.size()) < spec.count && attempts < spec.maxAttempts) {
    ++attempts;
    // Always draw four numbers per attempt, so the stream does not depend on which test failed.
    const double w = rng.uniform(spec.minSize, spec.maxSize);
    const double h = rng.uniform(spec.minSize, spec.maxSize);
    const double ux = rng.uniform();
    const double uy = rng.uniform();
    const double xLo = spec.bounds.min.x() + gap;
    const double xHi = spec.bounds.max.x() - gap - w;
    const double yLo = spec.bounds.min.y() + gap;
    const double yHi = spec.bounds.max.y() - gap - h;
    if (xHi < xLo || yHi < yLo) continue;  // this size does not fit the box at all
    const Vec2 lo(xLo + ux * (xHi - xLo), yLo + uy * (yHi - yLo));
    const Rect candidate{lo, lo + Vec2(w, h)};
    const bool clear = std::all_of(placed.begin(), placed.end(),
                                   [&](const Rect& r) { return rectGap(r, candidate) >= gap; });
    if (clear) placed.push_back(candidate);
  }
  if (static_cast<int>(placed.size()) < spec.count) {
    throw GeometryError("random rectangle map: only " + std::to_string(placed.size()) + " of " +
                        std::to_string(spec.count) + " rectangles fit within " +
                        std::to_string(spec.maxAttempts) +
                        " attempts (fewer or smaller rectangles, a smaller gap or larger bounds)");
  }
  world.obstacles.assign(placed.begin(), placed.end());
  return world;
}

std::vector<Vec2> sampleFreePointsUpTo(const World& world, int n, double clearance, double separation,
                                       Rng& rng, const std::vector<Vec2>& avoid) {
  if (n < 0) throw GeometryError("free points: count must be >= 0");
  if (!finite(clearance) || clearance < 0.0) {
    throw GeometryError("free points: clearance must be a finite number >= 0");
  }
  if (!finite(separation) || separation < 0.0) {
    throw GeometryError("free points: separation must be a finite number >= 0");
  }
  validate(world.bounds);

  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(n));
  if (n == 0) return points;

  const Rect& b = world.bounds;
  const double xLo = b.min.x() + clearance, xHi = b.max.x() - clearance;
  const double yLo = b.min.y() + clearance, yHi = b.max.y() - clearance;
  const long long maxDraws = 1000LL * n + 10000;
  if (xHi >= xLo && yHi >= yLo) {
    const double sep2 = separation * separation;
    const auto farFrom = [&](const Vec2& p, const std::vector<Vec2>& others) {
      return std::all_of(others.begin(), others.end(),
                         [&](const Vec2& q) { return (p - q).squaredNorm() >= sep2; });
    };
    // The placed points in a hash grid of cells just over `separation` wide: a draw is compared
    // with the points of the 3 x 3 cells around it, which hold all those closer than `separation`
    // (the same answer as comparing with every point, in O(1) instead of O(n)).
    const double cell = separation * (1.0 + 1e-9);
    std::unordered_map<std::uint64_t, std::vector<Vec2>> grid;
    const auto cellOf = [&](const Vec2& p, int dx, int dy) {
      const auto ix = static_cast<std::int64_t>(std::floor((p.x() - b.min.x()) / cell)) + dx;
      const auto iy = static_cast<std::int64_t>(std::floor((p.y() - b.min.y()) / cell)) + dy;
      return (static_cast<std::uint64_t>(ix) << 32) ^ static_cast<std::uint64_t>(iy & 0xffffffff);
    };
    const bool hashed = separation > 0.0;
    const auto farFromPlaced = [&](const Vec2& p) {
      if (!hashed) return true;  // no separation: nothing is too close
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const auto it = grid.find(cellOf(p, dx, dy));
          if (it != grid.end() && !farFrom(p, it->second)) return false;
        }
      }
      return true;
    };
    for (long long draw = 0; draw < maxDraws && static_cast<int>(points.size()) < n; ++draw) {
      const Vec2 p(rng.uniform(xLo, xHi), rng.uniform(yLo, yHi));
      if (farFromPlaced(p) && farFrom(p, avoid) && world.discFree(p, clearance)) {
        points.push_back(p);
        if (hashed) grid[cellOf(p, 0, 0)].push_back(p);
      }
    }
  }
  return points;
}

std::vector<Vec2> sampleFreePoints(const World& world, int n, double clearance, double separation, Rng& rng,
                                   const std::vector<Vec2>& avoid) {
  std::vector<Vec2> points = sampleFreePointsUpTo(world, n, clearance, separation, rng, avoid);
  if (static_cast<int>(points.size()) < n) {
    const long long maxDraws = 1000LL * n + 10000;
    throw GeometryError("free points: only " + std::to_string(points.size()) + " of " + std::to_string(n) +
                        " points with clearance " + num(clearance) + " and separation " + num(separation) +
                        " fit in " +
                        (world.name.empty() ? std::string("the map") : "map '" + world.name + "'") +
                        " after " + std::to_string(maxDraws) + " draws");
  }
  return points;
}

}  // namespace rbso
