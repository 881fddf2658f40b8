#pragma once
/// @file
/// 2-D geometry on Eigen: the obstacle shapes of a map and exact queries on them (containment,
/// distance, segment distance, ray intersection). Exact means closed-form double arithmetic; these
/// are the reference the FCL collision world is checked against. Validity, point-in-polygon and
/// polygon distances use Boost.Geometry. All functions are pure and thread-safe.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <variant>
#include <vector>

namespace rbso {

/// A point or vector in the plane, in map units; y points up.
using Vec2 = Eigen::Vector2d;

/// The cross product's z component a.x b.y - a.y b.x: twice the signed area of the triangle
/// (0, a, b), positive when b lies counter-clockwise of a.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// An axis-aligned rectangle [min.x, max.x] x [min.y, max.y]. Valid when min < max on both axes.
struct Rect {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};
  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  bool operator==(const Rect& o) const { return min == o.min && max == o.max; }
};

/// A closed disc. Valid when the radius is finite and > 0.
struct Circle {
  Vec2 center{0.0, 0.0};
  double radius = 0.0;
  bool operator==(const Circle& o) const { return center == o.center && radius == o.radius; }
};

/// A simple polygon (one ring, no holes): >= 3 finite vertices, no self-intersection, non-zero
/// area. The constructor normalises the ring to counter-clockwise order; the ring is stored open
/// (the last vertex is not a copy of the first).
class Polygon {
 public:
  /// @throws GeometryError when the vertices do not form a valid simple polygon.
  explicit Polygon(std::vector<Vec2> vertices);
  const std::vector<Vec2>& vertices() const { return vertices_; }
  bool operator==(const Polygon& o) const { return vertices_ == o.vertices_; }

 private:
  std::vector<Vec2> vertices_;
};

/// One obstacle of a map.
using Shape = std::variant<Rect, Circle, Polygon>;

/// The largest coordinate magnitude (and circle radius) rbso accepts, units. The geometry's
/// tolerances are relative to the map's scale and the signal decays as exp(-d^2): far beyond this,
/// robots stop moving and distances lose their meaning, so larger values are refused where they
/// enter (maps, generated maps, grid origins and sizes).
inline constexpr double kMaxCoordinate = 1e9;

/// @throws GeometryError unless the rectangle is finite with min < max on both axes and its
/// coordinates within +-kMaxCoordinate.
void validate(const Rect& rect);
/// @throws GeometryError unless the circle is finite, within +-kMaxCoordinate, with radius > 0.
void validate(const Circle& circle);

/// True when p lies in the closed shape (boundary included).
bool contains(const Shape& shape, const Vec2& p);
/// Euclidean distance from p to the shape; 0 when p is inside.
double distance(const Shape& shape, const Vec2& p);
/// Euclidean distance from the segment [a, b] to the shape; 0 when they intersect.
double segmentDistance(const Shape& shape, const Vec2& a, const Vec2& b);
/// Distance from `origin` along the unit vector `direction` to the first point of the shape, if
/// it is reached within `range` (0 when origin is inside the shape).
std::optional<double> rayHit(const Shape& shape, const Vec2& origin, const Vec2& direction, double range);
/// Smallest axis-aligned rectangle containing the shape.
Rect boundingBox(const Shape& shape);
/// Area of the shape.
double area(const Shape& shape);
/// The shape as a polygon ring (a circle as a regular polygon of `circleSegments` vertices
/// circumscribing it, so it covers the circle).
std::vector<Vec2> outline(const Shape& shape, int circleSegments = 64);

/// Distance from p to the segment [a, b].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

/// Splits a simple counter-clockwise polygon into triangles (ear clipping, O(n^2)); every triangle
/// is counter-clockwise and their union is the polygon. Written here because neither Eigen nor
/// Boost.Geometry triangulates.
std::vector<std::array<Vec2, 3>> triangulate(const Polygon& polygon);

}  // namespace rbso
