#pragma once
/// @file
/// Occupancy grids (the cells of a ROS map_server, MovingAI or OMPL PPM map) and their exact
/// conversion to a World (docs/algorithm.md §1: "a point is in collision iff the cell under it is blocked").
///
/// World frame (docs/algorithm.md §9): the grid has `width` columns and `height` rows, row 0 at the TOP (the
/// first line of a MovingAI map, the first row of an image). With resolution s and origin o (the
/// lower-left corner of the grid), cell (col, row) covers
///   [o.x + col * s, o.x + (col + 1) * s] x [o.y + (height - 1 - row) * s, o.y + (height - row) * s],
/// so for MovingAI (s = 1, o = 0) cell (x, y) covers [x, x+1] x [H-1-y, H-y]. Every cell edge is
/// computed by one formula (o + k * s), so neighbouring cells and the rectangles merged from them share
/// their edges bit for bit.

#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rbso {

/// What a grid cell holds. Unknown cells (ROS maps: between the two thresholds) are blocked unless
/// the grid says they are free (GridMap::unknownFree()).
enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

/// A rectangular occupancy grid: the source of truth for grid-format maps. Immutable after
/// construction; cheap queries, thread-safe for reading.
class GridMap {
 public:
  /// The largest grid accepted (width * height), so that a file's claimed size is refused before
  /// anything is allocated for it: 1e8 cells (100 MB of cell states).
  static constexpr std::int64_t kMaxCells = 100'000'000;

  /// @param width columns, >= 1
  /// @param height rows, >= 1; width * height <= kMaxCells
  /// @param cells width * height states, row-major, row 0 the top row
  /// @param resolution side of a cell, units (metres for ROS, 1 for MovingAI / PPM), finite, > 0
  /// @param origin lower-left corner of the grid in the world, units, finite
  /// @param unknownFree treat Unknown cells as free (default: blocked)
  /// @throws GeometryError for a size out of range, a cells vector of the wrong length, or a
  ///         resolution / origin whose cell edges are not finite and strictly increasing.
  GridMap(int width, int height, std::vector<CellState> cells, double resolution = 1.0,
          const Vec2& origin = Vec2::Zero(), bool unknownFree = false);

  /// Columns, >= 1.
  int width() const { return width_; }
  /// Rows, >= 1 (row 0 at the top).
  int height() const { return height_; }
  /// Side of a cell, units, > 0.
  double resolution() const { return resolution_; }
  /// Lower-left corner of the grid in the world, units.
  const Vec2& origin() const { return origin_; }
  /// Whether Unknown cells count as free.
  bool unknownFree() const { return unknownFree_; }
  /// The states, row-major, row 0 the top row.
  const std::vector<CellState>& cells() const { return cells_; }

  /// State of cell (col, row); both must be in range (unchecked in release builds).
  CellState state(int col, int row) const { return cells_[index(col, row)]; }
  /// True when a point robot may not stand in cell (col, row): Occupied, or Unknown unless
  /// unknownFree().
  bool blocked(int col, int row) const { return isBlocked(state(col, row)); }
  /// Whether a cell in state `s` is blocked under this grid's unknown-cell rule.
  bool isBlocked(CellState s) const {
    return s == CellState::Occupied || (s == CellState::Unknown && !unknownFree_);
  }

  /// Number of cells in state `s`.
  std::int64_t count(CellState s) const;
  /// Number of cells a point robot may occupy (not blocked()).
  std::int64_t freeCells() const;

  /// x of the k-th vertical cell edge, k in [0, width]: origin.x + k * resolution.
  double xEdge(int k) const { return origin_.x() + k * resolution_; }
  /// y of the k-th horizontal cell edge counted from the BOTTOM, k in [0, height].
  double yEdge(int k) const { return origin_.y() + k * resolution_; }
  /// The grid's extent: the world bounds of its map.
  Rect bounds() const { return {{xEdge(0), yEdge(0)}, {xEdge(width_), yEdge(height_)}}; }
  /// The closed box cell (col, row) covers.
  Rect cellBox(int col, int row) const;
  /// Centre of cell (col, row).
  Vec2 cellCentre(int col, int row) const;
  /// The cell under p as (col, row): the one whose box [x0, x1) x [y0, y1) holds p (on the grid's
  /// right and top edges the border cell). std::nullopt when p is outside bounds() or not finite.
  std::optional<std::pair<int, int>> cellAt(const Vec2& p) const;

  /// The blocked cells merged into few disjoint axis-aligned rectangles whose union is exactly the
  /// blocked cells: runs of blocked cells along rows, stacked while identical runs continue on the
  /// next rows; the same is done along columns and the smaller of the two covers is kept.
  /// O(width * height). Deterministic.
  std::vector<Rect> blockedRectangles() const;

  /// The map as a World: bounds() and blockedRectangles() as Rect obstacles.
  World toWorld(const std::string& name) const;

 private:
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(col);
  }

  int width_;
  int height_;
  std::vector<CellState> cells_;
  double resolution_;
  Vec2 origin_;
  bool unknownFree_;
};

/// Which cells an obstacle blocks when a world becomes a grid.
enum class RasterRule {
  /// Every cell the obstacle overlaps with positive area (the default): conservative, nothing is
  /// lost (a 0.3-wide wall still blocks its cells), and a grid made by GridMap::toWorld comes back
  /// cell for cell.
  Overlap,
  /// The cells whose centre lies in the obstacle (boundary included): thinner obstacles may vanish.
  Centre,
};

/// The world as a grid of `resolution`-sized cells from the bounds' lower-left corner; a cell is
/// blocked by `rule`. Cost O(cells + sum over obstacles of the cells under their bounding boxes).
/// @param resolution side of a cell, units, finite, > 0; the bounds' width and height must be whole
///        multiples of it (to 1e-9 relative)
/// @throws GeometryError when the bounds are not a whole number of cells or the grid is too large.
GridMap rasterize(const World& world, double resolution, RasterRule rule = RasterRule::Overlap);

}  // namespace rbso
