#pragma once
// A conservative raster of a world's obstacles, for the geodesic planner's visibility tests: a cell
// is marked when it lies entirely inside one rectangle or circle of the world. A robot centre on a
// marked cell is inside an obstacle, so a segment that touches one is blocked for a disc of any
// radius. On large maps most candidate segments of the visibility graph are blocked, and walking
// the raster from one end finds that in a few cells, where the exact tests would query every
// obstacle near a long segment. Unmarked cells say nothing (polygons are not rasterised), so the
// raster only ever answers "blocked" early; it never changes a result. Internal to planning/.
// Hand-written: a grid traversal (Amanatides & Woo, "A fast voxel traversal algorithm for ray
// tracing", Eurographics 1987) over a bit raster is all it needs.

#include "rbso/core/world.hpp"

#include <cstdint>
#include <vector>

namespace rbso {

class ObstacleRaster {
 public:
  /// At most `maxCellsPerAxis` cells along the longer side of the bounds; square cells.
  explicit ObstacleRaster(const World& world, int maxCellsPerAxis = 2048);

  /// True only when the closed segment a-b touches a marked cell (confirmed against the cell's box),
  /// i.e. passes through an obstacle: then no disc can sweep along it.
  bool blocks(const Vec2& a, const Vec2& b) const;

  /// Marked cells (for tests and statistics).
  std::size_t marked() const { return marked_; }
  /// The box of cell (ix, iy).
  Rect cell(int ix, int iy) const;

 private:
  bool at(int ix, int iy) const { return cells_[static_cast<std::size_t>(iy) * nx_ + ix] != 0; }
  void markInside(const Rect& r);
  void markInside(const Circle& c);

  Vec2 origin_{0.0, 0.0};
  double size_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> cells_;
  std::size_t marked_ = 0;
};

}  // namespace rbso
