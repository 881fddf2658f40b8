#include "rbso/core/geometry.hpp"

#include "rbso/core/error.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace bg = boost::geometry;

namespace rbso {
namespace {

using BgPoint = bg::model::d2::point_xy<double>;
using BgPolygon = bg::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgSegment = bg::model::segment<BgPoint>;

BgPoint toBg(const Vec2& v) { return {v.x(), v.y()}; }

BgPolygon toBg(const std::vector<Vec2>& ring) {
  BgPolygon poly;
  for (const Vec2& v : ring) poly.outer().push_back(toBg(v));
  poly.outer().push_back(toBg(ring.front()));
  return poly;
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

double signedArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * twice;
}

std::vector<Vec2> rectRing(const Rect& r) {
  return {r.min, {r.max.x(), r.min.y()}, r.max, {r.min.x(), r.max.y()}};
}

// Smallest t >= 0 with origin + t*dir on segment [a, b], if any.
std::optional<double> raySegment(const Vec2& origin, const Vec2& dir, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double denom = cross(dir, e);
  const Vec2 w = a - origin;
  if (denom == 0.0) {  // parallel: hit only when collinear, at the nearer endpoint ahead
    if (cross(w, dir) != 0.0) return std::nullopt;
    const double ta = w.dot(dir), tb = (b - origin).dot(dir);
    if (ta < 0.0 && tb < 0.0) return std::nullopt;
    if (ta < 0.0 || tb < 0.0) return 0.0;
    return std::min(ta, tb);
  }
  const double t = cross(w, e) / denom;
  const double u = cross(w, dir) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

std::optional<double> rayRing(const std::vector<Vec2>& ring, const Vec2& origin, const Vec2& dir) {
  std::optional<double> best;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto t = raySegment(origin, dir, ring[i], ring[(i + 1) % ring.size()]);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

}  // namespace

namespace {

bool representable(const Vec2& p) {
  return std::abs(p.x()) <= kMaxCoordinate && std::abs(p.y()) <= kMaxCoordinate;
}

const char* const kTooLarge = "coordinates beyond +-1e9 units are not supported";

}  // namespace

Polygon::Polygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  if (vertices_.size() >= 2 && vertices_.front() == vertices_.back()) vertices_.pop_back();
  if (vertices_.size() < 3) {
    throw GeometryError("a polygon needs at least 3 distinct vertices, got " +
                        std::to_string(vertices_.size()));
  }
  for (const Vec2& v : vertices_) {
    if (!finite(v)) throw GeometryError("polygon vertex is not a finite number");
    if (!representable(v)) throw GeometryError(std::string("polygon: ") + kTooLarge);
  }
  const double a = signedArea(vertices_);
  if (!(std::abs(a) > 0.0)) throw GeometryError("polygon is degenerate (zero area)");
  if (a < 0.0) std::reverse(vertices_.begin(), vertices_.end());
  std::string reason;
  const BgPolygon poly = toBg(vertices_);
  if (!bg::is_valid(poly, reason)) throw GeometryError("polygon is not simple: " + reason);
}

void validate(const Rect& r) {
  if (!finite(r.min) || !finite(r.max)) throw GeometryError("box corner is not a finite number");
  if (!representable(r.min) || !representable(r.max)) throw GeometryError(std::string("box: ") + kTooLarge);
  if (!(r.min.x() < r.max.x()) || !(r.min.y() < r.max.y())) {
    throw GeometryError("box is empty or inverted (need min < max on both axes)");
  }
}

void validate(const Circle& c) {
  if (!finite(c.center)) throw GeometryError("circle centre is not a finite number");
  if (!representable(c.center) || !(c.radius <= kMaxCoordinate)) {
    throw GeometryError(std::string("circle: ") + kTooLarge);
  }
  if (!std::isfinite(c.radius) || !(c.radius > 0.0)) {
    throw GeometryError("circle radius must be a finite number > 0");
  }
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool contains(const Shape& shape, const Vec2& p) {
  return std::visit(
      [&](const auto& s) -> bool {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return p.x() >= s.min.x() && p.x() <= s.max.x() && p.y() >= s.min.y() && p.y() <= s.max.y();
        } else if constexpr (std::is_same_v<T, Circle>) {
          return (p - s.center).norm() <= s.radius;
        } else {
          return bg::covered_by(toBg(p), toBg(s.vertices()));
        }
      },
      shape);
}

double distance(const Shape& shape, const Vec2& p) {
  return std::visit(
      [&](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          const double dx = std::max({s.min.x() - p.x(), 0.0, p.x() - s.max.x()});
          const double dy = std::max({s.min.y() - p.y(), 0.0, p.y() - s.max.y()});
          return std::hypot(dx, dy);
        } else if constexpr (std::is_same_v<T, Circle>) {
          return std::max(0.0, (p - s.center).norm() - s.radius);
        } else {
          return bg::distance(toBg(p), toBg(s.vertices()));
        }
      },
      shape);
}

double segmentDistance(const Shape& shape, const Vec2& a, const Vec2& b) {
  if (contains(shape, a) || contains(shape, b)) return 0.0;
  return std::visit(
      [&](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Circle>) {
          return std::max(0.0, pointSegmentDistance(s.center, a, b) - s.radius);
        } else {
          const std::vector<Vec2> ring = [&] {
            if constexpr (std::is_same_v<T, Rect>)
              return rectRing(s);
            else
              return s.vertices();
          }();
          // Both endpoints are outside, so the segment meets the shape iff it crosses an edge;
          // otherwise the distance is attained between an endpoint and an edge or a vertex and
          // the segment.
          double best = std::numeric_limits<double>::infinity();
          for (std::size_t i = 0; i < ring.size(); ++i) {
            const Vec2& p = ring[i];
            const Vec2& q = ring[(i + 1) % ring.size()];
            const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
            const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
            if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
              return 0.0;
            }
            best = std::min({best, pointSegmentDistance(a, p, q), pointSegmentDistance(b, p, q),
                             pointSegmentDistance(p, a, b)});
          }
          return best;
        }
      },
      shape);
}

std::optional<double> rayHit(const Shape& shape, const Vec2& origin, const Vec2& direction, double range) {
  if (contains(shape, origin)) return 0.0;
  const std::optional<double> t = std::visit(
      [&](const auto& s) -> std::optional<double> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return rayRing(rectRing(s), origin, direction);
        } else if constexpr (std::is_same_v<T, Circle>) {
          // |origin + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + c0 = 0.
          const Vec2 m = origin - s.center;
          const double b = m.dot(direction);
          const double c0 = m.squaredNorm() - s.radius * s.radius;
          const double disc = b * b - c0;
          if (disc < 0.0) return std::nullopt;
          const double t0 = -b - std::sqrt(disc);
          if (t0 < 0.0) return std::nullopt;  // origin is outside, so the circle is behind
          return t0;
        } else {
          return rayRing(s.vertices(), origin, direction);
        }
      },
      shape);
  if (t && *t <= range) return t;
  return std::nullopt;
}

Rect boundingBox(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Rect {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return s;
        } else if constexpr (std::is_same_v<T, Circle>) {
          const Vec2 r(s.radius, s.radius);
          return {s.center - r, s.center + r};
        } else {
          Rect box{s.vertices().front(), s.vertices().front()};
          for (const Vec2& v : s.vertices()) {
            box.min = box.min.cwiseMin(v);
            box.max = box.max.cwiseMax(v);
          }
          return box;
        }
      },
      shape);
}

double area(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>)
          return s.width() * s.height();
        else if constexpr (std::is_same_v<T, Circle>)
          return M_PI * s.radius * s.radius;
        else
          return signedArea(s.vertices());
      },
      shape);
}

std::vector<Vec2> outline(const Shape& shape, int circleSegments) {
  return std::visit(
      [&](const auto& s) -> std::vector<Vec2> {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return rectRing(s);
        } else if constexpr (std::is_same_v<T, Circle>) {
          const int n = std::max(circleSegments, 8);
          const double rOut = s.radius / std::cos(M_PI / n);  // circumscribed: covers the circle
          std::vector<Vec2> ring;
          for (int i = 0; i < n; ++i) {
            const double t = 2.0 * M_PI * i / n;
            ring.emplace_back(s.center + rOut * Vec2(std::cos(t), std::sin(t)));
          }
          return ring;
        } else {
          return s.vertices();
        }
      },
      shape);
}

std::vector<std::array<Vec2, 3>> triangulate(const Polygon& polygon) {
  std::vector<Vec2> ring = polygon.vertices();
  std::vector<std::array<Vec2, 3>> triangles;
  auto inside = [](const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    return cross(b - a, p - a) >= 0.0 && cross(c - b, p - b) >= 0.0 && cross(a - c, p - c) >= 0.0;
  };
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const Vec2& a = ring[(i + n - 1) % n];
      const Vec2& b = ring[i];
      const Vec2& c = ring[(i + 1) % n];
      if (cross(b - a, c - b) <= 0.0) continue;  // reflex or collinear: not an ear
      bool empty = true;
      for (std::size_t j = 0; j < n && empty; ++j) {
        if (j == i || j == (i + 1) % n || j == (i + n - 1) % n) continue;
        if (ring[j] == a || ring[j] == b || ring[j] == c) continue;
        empty = !inside(ring[j], a, b, c);
      }
      if (!empty) continue;
      triangles.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) {
      // Only collinear runs remain (a valid simple polygon always has an ear otherwise): drop the
      // middle of one collinear triple, which changes no area.
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::size_t m = ring.size();
        if (cross(ring[i] - ring[(i + m - 1) % m], ring[(i + 1) % m] - ring[i]) == 0.0) {
          ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
          clipped = true;
          break;
        }
      }
      if (!clipped) throw GeometryError("triangulation failed: polygon is not simple");
    }
  }
  if (cross(ring[1] - ring[0], ring[2] - ring[1]) > 0.0) triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace rbso
