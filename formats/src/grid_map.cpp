#include "rbso/formats/grid_map.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace rbso {
namespace {

// A block of blocked cells: [minor0, minor1) x [major0, major1) in (minor, major) index space.
struct Block {
  int minor0, minor1, major0, major1;
};

// Greedy exact cover of the blocked cells by rectangles: runs along the minor axis, stacked along
// the major axis while the identical run continues. `blocked(major, minor)`.
template <class Blocked>
std::vector<Block> mergeRuns(int majorCount, int minorCount, const Blocked& blocked) {
  struct Active {
    int minor0, minor1, major0;
  };
  std::vector<Block> out;
  std::vector<Active> active, next;
  std::vector<std::pair<int, int>> runs;
  for (int major = 0; major <= majorCount; ++major) {
    runs.clear();
    if (major < majorCount) {
      for (int m = 0; m < minorCount;) {
        if (!blocked(major, m)) {
          ++m;
          continue;
        }
        const int start = m;
        while (m < minorCount && blocked(major, m)) ++m;
        runs.emplace_back(start, m);
      }
    }
    // Both lists are sorted by their start and hold disjoint runs: one merge walk.
    next.clear();
    std::size_t i = 0;
    for (const auto& [a, b] : runs) {
      while (i < active.size() && active[i].minor0 < a) {
        out.push_back({active[i].minor0, active[i].minor1, active[i].major0, major});
        ++i;
      }
      if (i < active.size() && active[i].minor0 == a && active[i].minor1 == b) {
        next.push_back(active[i]);
        ++i;
      } else {
        next.push_back({a, b, major});
      }
    }
    for (; i < active.size(); ++i)
      out.push_back({active[i].minor0, active[i].minor1, active[i].major0, major});
    std::swap(active, next);
  }
  return out;
}

}  // namespace

GridMap::GridMap(int width, int height, std::vector<CellState> cells, double resolution, const Vec2& origin,
                 bool unknownFree)
    : width_(width),
      height_(height),
      cells_(std::move(cells)),
      resolution_(resolution),
      origin_(origin),
      unknownFree_(unknownFree) {
  if (width < 1 || height < 1) throw GeometryError("grid: width and height must be >= 1");
  if (static_cast<std::int64_t>(width) * height > kMaxCells) {
    throw GeometryError("grid: " + std::to_string(width) + " x " + std::to_string(height) +
                        " cells exceed the limit of " + std::to_string(kMaxCells));
  }
  if (cells_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    throw GeometryError("grid: expected " + std::to_string(static_cast<std::int64_t>(width) * height) +
                        " cell states, got " + std::to_string(cells_.size()));
  }
  if (!std::isfinite(resolution) || !(resolution > 0.0)) {
    throw GeometryError("grid: resolution must be a finite number > 0");
  }
  if (!std::isfinite(origin.x()) || !std::isfinite(origin.y())) {
    throw GeometryError("grid: origin must be finite");
  }
  try {
    validate(bounds());  // origin + cells x resolution within rbso's coordinate range
  } catch (const GeometryError& ex) {
    throw GeometryError(std::string("grid: its extent (origin + cells x resolution): ") + ex.what());
  }
  // Every cell must have a positive extent with its centre strictly inside, in double arithmetic
  // (a tiny resolution next to a huge origin would collapse cells).
  auto check = [&](int n, double o) {
    for (int k = 0; k < n; ++k) {
      const double lo = o + k * resolution_, hi = o + (k + 1) * resolution_,
                   mid = o + (k + 0.5) * resolution_;
      if (!(lo < mid && mid < hi) || !std::isfinite(hi)) {
        throw GeometryError(
            "grid: resolution too small for the origin (cells would not have a positive size)");
      }
    }
  };
  check(width_, origin_.x());
  check(height_, origin_.y());
}

std::int64_t GridMap::count(CellState s) const { return std::count(cells_.begin(), cells_.end(), s); }

std::int64_t GridMap::freeCells() const {
  return std::count_if(cells_.begin(), cells_.end(), [&](CellState s) { return !isBlocked(s); });
}

Rect GridMap::cellBox(int col, int row) const {
  const int j = height_ - 1 - row;  // rows counted from the bottom
  return {{xEdge(col), yEdge(j)}, {xEdge(col + 1), yEdge(j + 1)}};
}

Vec2 GridMap::cellCentre(int col, int row) const {
  const int j = height_ - 1 - row;
  return {origin_.x() + (col + 0.5) * resolution_, origin_.y() + (j + 0.5) * resolution_};
}

std::optional<std::pair<int, int>> GridMap::cellAt(const Vec2& p) const {
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return std::nullopt;
  const Rect b = bounds();
  if (p.x() < b.min.x() || p.x() > b.max.x() || p.y() < b.min.y() || p.y() > b.max.y()) return std::nullopt;
  // An estimate, then corrected against the exact edges.
  auto locate = [&](double v, int n, auto edge) {
    int k = static_cast<int>(std::clamp(std::floor((v - edge(0)) / resolution_), 0.0, n - 1.0));
    while (k > 0 && v < edge(k)) --k;
    while (k < n - 1 && v >= edge(k + 1)) ++k;
    return k;
  };
  const int col = locate(p.x(), width_, [&](int k) { return xEdge(k); });
  const int j = locate(p.y(), height_, [&](int k) { return yEdge(k); });
  return std::make_pair(col, height_ - 1 - j);
}

std::vector<Rect> GridMap::blockedRectangles() const {
  std::vector<std::uint8_t> b(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) b[i] = isBlocked(cells_[i]) ? 1 : 0;
  const auto w = static_cast<std::size_t>(width_);
  const std::vector<Block> byRows =
      mergeRuns(height_, width_, [&](int row, int col) { return b[row * w + col] != 0; });
  const std::vector<Block> byCols =
      mergeRuns(width_, height_, [&](int col, int row) { return b[row * w + col] != 0; });
  std::vector<Rect> out;
  if (byRows.size() <= byCols.size()) {
    out.reserve(byRows.size());
    for (const Block& k : byRows) {  // minor = col, major = row
      out.push_back(
          {{xEdge(k.minor0), yEdge(height_ - k.major1)}, {xEdge(k.minor1), yEdge(height_ - k.major0)}});
    }
  } else {
    out.reserve(byCols.size());
    for (const Block& k : byCols) {  // minor = row, major = col
      out.push_back(
          {{xEdge(k.major0), yEdge(height_ - k.minor1)}, {xEdge(k.major1), yEdge(height_ - k.minor0)}});
    }
  }
  return out;
}

World GridMap::toWorld(const std::string& name) const {
  World w;
  w.name = name;
  w.bounds = bounds();
  for (const Rect& r : blockedRectangles()) w.obstacles.emplace_back(r);
  return w;
}

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// True when segments [p, q] and [a, b] cross at a point interior to both (not touching).
bool properlyCross(const Vec2& p, const Vec2& q, const Vec2& a, const Vec2& b) {
  const double d1 = cross(q - p, a - p), d2 = cross(q - p, b - p);
  const double d3 = cross(b - a, p - a), d4 = cross(b - a, q - a);
  return ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
         ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0));
}

// True when the shape and the cell (an axis-aligned square) overlap with positive area.
bool overlapsCell(const Shape& shape, const Rect& cell, const Vec2& centre) {
  return std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return s.min.x() < cell.max.x() && cell.min.x() < s.max.x() && s.min.y() < cell.max.y() &&
                 cell.min.y() < s.max.y();
        } else if constexpr (std::is_same_v<T, Circle>) {
          return distance(Shape{cell}, s.center) < s.radius;
        } else {
          // The boundary enters the open cell (a vertex inside it, or an edge crossing one of the
          // cell's edges), or the cell's centre lies in the polygon.
          const std::vector<Vec2>& v = s.vertices();
          for (const Vec2& p : v) {
            if (p.x() > cell.min.x() && p.x() < cell.max.x() && p.y() > cell.min.y() && p.y() < cell.max.y())
              return true;
          }
          if (contains(shape, centre)) return true;
          const Vec2 corners[4] = {
              cell.min, {cell.max.x(), cell.min.y()}, cell.max, {cell.min.x(), cell.max.y()}};
          for (std::size_t i = 0; i < v.size(); ++i) {
            const Vec2& a = v[i];
            const Vec2& b = v[(i + 1) % v.size()];
            for (int k = 0; k < 4; ++k) {
              if (properlyCross(a, b, corners[k], corners[(k + 1) % 4])) return true;
            }
          }
          return false;
        }
      },
      shape);
}

}  // namespace

GridMap rasterize(const World& world, double resolution, RasterRule rule) {
  if (!std::isfinite(resolution) || !(resolution > 0.0)) {
    throw GeometryError("rasterize: resolution must be a finite number > 0");
  }
  validate(world.bounds);
  auto cellsAlong = [&](double extent, const char* axis) {
    const double n = std::round(extent / resolution);
    if (!(n >= 1.0) || n > static_cast<double>(GridMap::kMaxCells) ||
        std::abs(n * resolution - extent) > 1e-9 * std::max(extent, resolution)) {
      throw GeometryError(std::string("rasterize: the bounds' ") + axis + " extent " +
                          std::to_string(extent) + " is not a whole number of cells of " +
                          std::to_string(resolution));
    }
    return static_cast<int>(n);
  };
  const int w = cellsAlong(world.bounds.width(), "x");
  const int h = cellsAlong(world.bounds.height(), "y");
  if (static_cast<std::int64_t>(w) * h > GridMap::kMaxCells) {
    throw GeometryError("rasterize: " + std::to_string(w) + " x " + std::to_string(h) +
                        " cells exceed the limit of " + std::to_string(GridMap::kMaxCells));
  }
  // A free grid first, to use its exact cell geometry; then each obstacle marks its cells (by
  // `rule`), looking only at the cells under its bounding box (one cell of margin).
  const GridMap frame(w, h, std::vector<CellState>(static_cast<std::size_t>(w) * h, CellState::Free),
                      resolution, world.bounds.min);
  std::vector<CellState> cells = frame.cells();
  for (const Shape& s : world.obstacles) {
    const Rect box = boundingBox(s);
    auto range = [&](double lo, double hi, int n, double o) {
      const double a = std::floor((lo - o) / resolution) - 1.0, b = std::ceil((hi - o) / resolution) + 1.0;
      return std::make_pair(static_cast<int>(std::clamp(a, 0.0, n - 1.0)),
                            static_cast<int>(std::clamp(b, 0.0, n - 1.0)));
    };
    const auto [c0, c1] = range(box.min.x(), box.max.x(), w, world.bounds.min.x());
    const auto [j0, j1] = range(box.min.y(), box.max.y(), h, world.bounds.min.y());
    if (box.max.x() < world.bounds.min.x() || box.max.y() < world.bounds.min.y() ||
        box.min.x() > world.bounds.max.x() || box.min.y() > world.bounds.max.y()) {
      continue;
    }
    for (int j = j0; j <= j1; ++j) {
      const int row = h - 1 - j;
      for (int c = c0; c <= c1; ++c) {
        const std::size_t i = static_cast<std::size_t>(row) * w + c;
        if (cells[i] != CellState::Free) continue;
        const Vec2 centre = frame.cellCentre(c, row);
        // The cell, shrunk by 1e-9 of a cell: an obstacle that only touches it (a cell-aligned
        // rectangle next door, up to rounding of the cell's edges) does not block it.
        const Vec2 half(0.5 * resolution * (1.0 - 2e-9), 0.5 * resolution * (1.0 - 2e-9));
        const bool blocked = rule == RasterRule::Centre
                                 ? contains(s, centre)
                                 : overlapsCell(s, Rect{centre - half, centre + half}, centre);
        if (blocked) cells[i] = CellState::Occupied;
      }
    }
  }
  return GridMap(w, h, std::move(cells), resolution, world.bounds.min);
}

}  // namespace rbso
