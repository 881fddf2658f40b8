#include "obstacle_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

namespace rbso {
namespace {

// Whether the closed segment a-b meets the closed box (Liang-Barsky slab clipping).
bool segmentMeetsBox(const Vec2& a, const Vec2& b, const Rect& box) {
  double t0 = 0.0, t1 = 1.0;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = box.min[axis], hi = box.max[axis];
    if (d[axis] == 0.0) {
      if (a[axis] < lo || a[axis] > hi) return false;
      continue;
    }
    double ta = (lo - a[axis]) / d[axis], tb = (hi - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

ObstacleRaster::ObstacleRaster(const World& world, int maxCellsPerAxis) {
  const Rect& b = world.bounds;
  const double side = std::max(b.width(), b.height());
  if (!(side > 0.0) || !std::isfinite(side) || maxCellsPerAxis < 1) return;
  origin_ = b.min;
  size_ = side / maxCellsPerAxis;
  nx_ = std::max(1, static_cast<int>(std::ceil(b.width() / size_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(b.height() / size_)));
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  for (const Shape& shape : world.obstacles) {
    std::visit(
        [this](const auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, Rect> || std::is_same_v<S, Circle>) markInside(s);
        },
        shape);
  }
}

Rect ObstacleRaster::cell(int ix, int iy) const {
  const Vec2 lo(origin_.x() + ix * size_, origin_.y() + iy * size_);
  const Vec2 hi(origin_.x() + (ix + 1) * size_, origin_.y() + (iy + 1) * size_);
  return {lo, hi};
}

// Cells whose box, as cell() computes it, lies inside the rectangle: the candidates from the index
// arithmetic, each confirmed with the same coordinates the queries use.
void ObstacleRaster::markInside(const Rect& r) {
  const int x0 = std::max(0, static_cast<int>(std::floor((r.min.x() - origin_.x()) / size_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((r.min.y() - origin_.y()) / size_)));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((r.max.x() - origin_.x()) / size_)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((r.max.y() - origin_.y()) / size_)));
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Rect c = cell(ix, iy);
      if (c.min.x() < r.min.x() || c.min.y() < r.min.y() || c.max.x() > r.max.x() || c.max.y() > r.max.y()) {
        continue;
      }
      std::uint8_t& v = cells_[static_cast<std::size_t>(iy) * nx_ + ix];
      marked_ += v == 0;
      v = 1;
    }
  }
}

// Cells whose four corners lie in the (convex) disc.
void ObstacleRaster::markInside(const Circle& c) {
  const Rect box{c.center - Vec2(c.radius, c.radius), c.center + Vec2(c.radius, c.radius)};
  const int x0 = std::max(0, static_cast<int>(std::floor((box.min.x() - origin_.x()) / size_)));
  const int y0 = std::max(0, static_cast<int>(std::floor((box.min.y() - origin_.y()) / size_)));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((box.max.x() - origin_.x()) / size_)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((box.max.y() - origin_.y()) / size_)));
  const double r2 = c.radius * c.radius;
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const Rect cb = cell(ix, iy);
      bool inside = true;
      for (const Vec2& corner :
           {cb.min, cb.max, Vec2(cb.min.x(), cb.max.y()), Vec2(cb.max.x(), cb.min.y())}) {
        inside = inside && (corner - c.center).squaredNorm() <= r2;
      }
      if (!inside) continue;
      std::uint8_t& v = cells_[static_cast<std::size_t>(iy) * nx_ + ix];
      marked_ += v == 0;
      v = 1;
    }
  }
}

bool ObstacleRaster::blocks(const Vec2& a, const Vec2& b) const {
  if (marked_ == 0 || !a.allFinite() || !b.allFinite()) return false;
  auto index = [this](double v, double lo, int n) {
    const double i = std::floor((v - lo) / size_);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
  };
  int ix = index(a.x(), origin_.x(), nx_), iy = index(a.y(), origin_.y(), ny_);
  const int jx = index(b.x(), origin_.x(), nx_), jy = index(b.y(), origin_.y(), ny_);
  const Vec2 d = b - a;
  const int sx = d.x() > 0.0 ? 1 : (d.x() < 0.0 ? -1 : 0);
  const int sy = d.y() > 0.0 ? 1 : (d.y() < 0.0 ? -1 : 0);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Parameter t along a-b of the next vertical / horizontal cell boundary, and the step between two.
  double tx = sx != 0 ? (origin_.x() + (ix + (sx > 0 ? 1 : 0)) * size_ - a.x()) / d.x() : kInf;
  double ty = sy != 0 ? (origin_.y() + (iy + (sy > 0 ? 1 : 0)) * size_ - a.y()) / d.y() : kInf;
  const double dx = sx != 0 ? size_ / std::abs(d.x()) : kInf;
  const double dy = sy != 0 ? size_ / std::abs(d.y()) : kInf;
  // A missed cell (rounding at a corner) only costs the exact test later; a visited cell is believed
  // only after segmentMeetsBox.
  for (int steps = nx_ + ny_ + 2; steps > 0; --steps) {
    if (at(ix, iy) && segmentMeetsBox(a, b, cell(ix, iy))) return true;
    if (ix == jx && iy == jy) return false;
    if (tx < ty) {
      ix += sx;
      tx += dx;
    } else {
      iy += sy;
      ty += dy;
    }
    if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) return false;
  }
  return false;
}

}  // namespace rbso
