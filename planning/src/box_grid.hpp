#pragma once
// A uniform grid of boxes (private to planning/): FreeSpace's boundary edges (free_space.cpp) and
// the navigation mesh's triangles (nav_mesh.cpp). An item is given by two points, its box being
// theirs: an edge's end points, or the corners of a triangle's box.
//
// Written here rather than taken from a library because of the two queries every Bug step makes:
// the first boundary edge along a segment, and the edges nearest to a point. Boost.Geometry's
// R-tree (which FreeSpace used before) answers the first by collecting every edge box the segment
// crosses, along the whole segment, and the second by a k-nearest search with a heap; profiled on
// maps/swarm-300.yaml they were half the time of the mission. The grid visits the cells along a
// segment in order, so the search stops at the cell of the first hit, and it finds the nearest
// edges by rings of cells around the point. Box queries read the cells the box meets. The grid is
// also built in a fraction of an R-tree's time, which a geodesic planner's first query pays for
// its edges and its triangles.
//
// An item is stored in every cell its box, grown by `tol`, overlaps: a point within `tol` of an
// item's box lies in a cell that stores it. Each owner chooses the cell size as a multiple of the
// area per item (at most kMaxCells cells).

#include "rbso/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace rbso::planning_detail {

class BoxGrid {
 public:
  static constexpr double kMaxCells = 4.0e6;

  /// The grid of `items` (two points each, indexed by item id: an edge's end points, a box's
  /// corners); `tol` > 0. A cell covers `areaPerCell` times the area per item (at most kMaxCells
  /// cells): small cells for segment walks past sparse obstacles (a walk then tests fewer edges per
  /// cell it crosses), larger ones where items are dense and queried by point.
  BoxGrid(const std::vector<std::pair<Vec2, Vec2>>& items, double tol, double areaPerCell) {
    if (items.empty()) return;
    Vec2 lo = items.front().first, hi = lo;
    for (const auto& [a, b] : items) {
      lo = lo.cwiseMin(a).cwiseMin(b);
      hi = hi.cwiseMax(a).cwiseMax(b);
    }
    origin_ = lo - Vec2(2.0 * tol, 2.0 * tol);
    const Vec2 extent = hi - lo + Vec2(4.0 * tol, 4.0 * tol);
    const double area = extent.x() * extent.y();
    double side = std::sqrt(areaPerCell * area / static_cast<double>(items.size()));
    side = std::max({side, std::sqrt(area / kMaxCells), extent.maxCoeff() / 4096.0});
    cell_ = side;
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / side)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / side)));
    // Compressed rows: a count pass, then the item ids of each cell in ascending order.
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    forEachCell(items, tol, [&](std::size_t cell, int) { ++start_[cell + 1]; });
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    ids_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    forEachCell(items, tol, [&](std::size_t cell, int id) { ids_[fill[cell]++] = id; });
  }

  bool empty() const { return ids_.empty(); }

  /// Gives every cell that stores no edge a value: valueAt(p) for a point p of the cell, called
  /// once per 4-connected cluster of such cells. No boundary point lies in or within `tol` of such
  /// a cluster, so a question whose answer only changes across the boundary (which component a
  /// point is in) has one answer over the whole cluster.
  template <class ValueAt>
  void labelEdgeFreeCells(ValueAt&& valueAt) {
    const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
    edgeFreeValue_.assign(cells, kNoValue);
    std::vector<std::size_t> stack;
    for (std::size_t seed = 0; seed < cells; ++seed) {
      if (start_[seed] != start_[seed + 1] || edgeFreeValue_[seed] != kNoValue) continue;
      const int x = static_cast<int>(seed % nx_), y = static_cast<int>(seed / nx_);
      const int value = valueAt(Vec2(origin_ + Vec2((x + 0.5) * cell_, (y + 0.5) * cell_)));
      edgeFreeValue_[seed] = value;
      stack.assign(1, seed);
      while (!stack.empty()) {
        const std::size_t c = stack.back();
        stack.pop_back();
        const int cx = static_cast<int>(c % nx_), cy = static_cast<int>(c / nx_);
        const int nbr[4][2] = {{cx - 1, cy}, {cx + 1, cy}, {cx, cy - 1}, {cx, cy + 1}};
        for (const auto& [nx, ny] : nbr) {
          if (nx < 0 || nx >= nx_ || ny < 0 || ny >= ny_) continue;
          const std::size_t n = static_cast<std::size_t>(ny) * nx_ + nx;
          if (start_[n] != start_[n + 1] || edgeFreeValue_[n] != kNoValue) continue;
          edgeFreeValue_[n] = value;
          stack.push_back(n);
        }
      }
    }
  }

  /// The value labelEdgeFreeCells() gave the cell of p; none when p is outside the grid or its cell
  /// stores an edge.
  std::optional<int> edgeFreeValue(const Vec2& p) const {
    if (edgeFreeValue_.empty()) return std::nullopt;
    const Vec2 q = (p - origin_) / cell_;
    if (!(q.x() >= 0.0 && q.y() >= 0.0 && q.x() < nx_ && q.y() < ny_)) return std::nullopt;
    const int v = edgeFreeValue_[static_cast<std::size_t>(q.y()) * nx_ + static_cast<std::size_t>(q.x())];
    if (v == kNoValue) return std::nullopt;
    return v;
  }

  /// Calls visit(id) for the items of each cell the segment [a, b] meets, cell by cell in order
  /// along it (an edge in several cells is visited in each), and after each cell asks done(t): t is
  /// the segment parameter in [0, 1] where the segment leaves the cell; true ends the walk. Every
  /// edge within `tol` of a + t s has been visited once the walk has passed t.
  template <class Visit, class Done>
  void walk(const Vec2& a, const Vec2& b, Visit&& visit, Done&& done) const {
    if (empty()) return;
    const Vec2 s = b - a;
    // Clip to the grid's box (Liang-Barsky): no edge lies outside it.
    double t0 = 0.0, t1 = 1.0;
    const Vec2 top = origin_ + Vec2(nx_ * cell_, ny_ * cell_);
    for (int axis = 0; axis < 2; ++axis) {
      const double lo = origin_[axis] - a[axis], hi = top[axis] - a[axis];
      if (s[axis] == 0.0) {
        if (lo > 0.0 || hi < 0.0) return;
        continue;
      }
      double ta = lo / s[axis], tb = hi / s[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    if (t0 > t1) return;
    const Vec2 p = a + t0 * s;
    int ix = index((p.x() - origin_.x()) / cell_, nx_);
    int iy = index((p.y() - origin_.y()) / cell_, ny_);
    const int stepX = s.x() > 0.0 ? 1 : -1, stepY = s.y() > 0.0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    auto crossing = [&](int axis, int index, int step) {
      if (s[axis] == 0.0) return inf;
      const double line = origin_[axis] + (step > 0 ? index + 1 : index) * cell_;
      return (line - a[axis]) / s[axis];
    };
    double nextX = crossing(0, ix, stepX), nextY = crossing(1, iy, stepY);
    for (;;) {
      visitCell(ix, iy, visit);
      const double out = std::min({nextX, nextY, t1});
      if (done(out) || out >= t1) return;
      if (nextX <= nextY) {
        ix += stepX;
        if (ix < 0 || ix >= nx_) return;
        nextX = crossing(0, ix, stepX);
      } else {
        iy += stepY;
        if (iy < 0 || iy >= ny_) return;
        nextY = crossing(1, iy, stepY);
      }
    }
  }

  /// The items whose own box meets the closed box [lo, hi], ascending, each once: boxOf(id) gives
  /// an item's lower and upper corner (the grid keeps only cells; its callers have the boxes).
  template <class BoxOf>
  void meeting(const Vec2& lo, const Vec2& hi, BoxOf&& boxOf, std::vector<int>& out) const {
    out.clear();
    if (empty() || !(lo.x() <= hi.x() && lo.y() <= hi.y())) return;
    const Vec2 a = (lo - origin_) / cell_, b = (hi - origin_) / cell_;
    const int x0 = index(a.x(), nx_), x1 = index(b.x(), nx_);
    const int y0 = index(a.y(), ny_), y1 = index(b.y(), ny_);
    auto collect = [&](int id) { out.push_back(id); };
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) visitCell(x, y, collect);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    // The cells hold the boxes grown by `tol`: keep those whose own box meets.
    out.erase(std::remove_if(out.begin(), out.end(),
                             [&](int id) {
                               const auto [itemLo, itemHi] = boxOf(id);
                               return itemLo.x() > hi.x() || lo.x() > itemHi.x() || itemLo.y() > hi.y() ||
                                      lo.y() > itemHi.y();
                             }),
              out.end());
  }

  /// Calls visit(id) for the items of the cells around p, in square rings of cells of growing
  /// Chebyshev radius k = 0, 1, ... round p's cell (clamped to the grid; an edge in several cells is
  /// visited in each); after ring k asks done(d): every edge closer to p than d has been visited.
  /// True ends the search; it also ends once every cell was visited. p must be finite.
  template <class Visit, class Done>
  void around(const Vec2& p, Visit&& visit, Done&& done) const {
    if (empty()) return;
    const Vec2 q = (p - origin_) / cell_;
    const int cx = index(q.x(), nx_);
    const int cy = index(q.y(), ny_);
    const double inf = std::numeric_limits<double>::infinity();
    for (int k = 0;; ++k) {
      const int x0 = cx - k, x1 = cx + k, y0 = cy - k, y1 = cy + k;
      for (int x = x0; x <= x1; ++x) {
        visitCell(x, y0, visit);
        if (k > 0) visitCell(x, y1, visit);
      }
      for (int y = y0 + 1; y <= y1 - 1; ++y) {
        visitCell(x0, y, visit);
        visitCell(x1, y, visit);
      }
      // The cells not visited lie beyond a side of the square of rings 0..k that still has cells
      // beyond it: at least the distance from p to the nearest such side.
      double beyond = inf;
      if (x0 > 0) beyond = std::min(beyond, q.x() - x0);
      if (x1 < nx_ - 1) beyond = std::min(beyond, x1 + 1 - q.x());
      if (y0 > 0) beyond = std::min(beyond, q.y() - y0);
      if (y1 < ny_ - 1) beyond = std::min(beyond, y1 + 1 - q.y());
      if (beyond == inf || done(beyond * cell_)) return;
    }
  }

 private:
  // visit(id) for every item of cell (x, y); nothing for a cell outside the grid.
  template <class Visit>
  void visitCell(int x, int y, Visit& visit) const {
    if (x < 0 || x >= nx_ || y < 0 || y >= ny_) return;
    const std::size_t cell = static_cast<std::size_t>(y) * nx_ + x;
    for (int k = start_[cell]; k < start_[cell + 1]; ++k) visit(ids_[static_cast<std::size_t>(k)]);
  }

  // The cell index of grid coordinate x (in cells from the origin), clamped to [0, n - 1] before
  // the conversion, so that points far outside the grid convert safely.
  static int index(double x, int n) { return static_cast<int>(std::clamp(std::floor(x), 0.0, n - 1.0)); }

  template <class F>
  void forEachCell(const std::vector<std::pair<Vec2, Vec2>>& items, double tol, F&& f) const {
    for (std::size_t id = 0; id < items.size(); ++id) {
      const auto& [a, b] = items[id];
      const Vec2 lo = (a.cwiseMin(b) - Vec2(tol, tol) - origin_) / cell_;
      const Vec2 hi = (a.cwiseMax(b) + Vec2(tol, tol) - origin_) / cell_;
      const int x0 = index(lo.x(), nx_), x1 = index(hi.x(), nx_);
      const int y0 = index(lo.y(), ny_), y1 = index(hi.y(), ny_);
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) f(static_cast<std::size_t>(y) * nx_ + x, static_cast<int>(id));
      }
    }
  }

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;  // cell k's items: ids_[start_[k] .. start_[k + 1])
  std::vector<int> ids_;
  static constexpr int kNoValue = std::numeric_limits<int>::min();
  std::vector<int> edgeFreeValue_;  // per cell: labelEdgeFreeCells()'s value, kNoValue if unset
};

}  // namespace rbso::planning_detail
