#pragma once
/// @file
/// The free-space boundary of a world for a disc robot of radius r, one structure that several
/// planners share (Bug's sensing, the geodesic mesh): the configuration space of the disc's centre,
/// as polygons.
///
/// C-obstacles are the obstacles grown by r, i.e. their Minkowski sums with the disc, united
/// (obstacles may overlap, so their grown outlines merge); the free space is the bounds shrunk by r
/// minus that union. Round parts are replaced by polygons that CIRCUMSCRIBE the true offset curve:
/// an obstacle is grown by the regular n-gon whose edges are tangent to the disc (vertices at
/// r / cos(pi / n)), so every point of the free space, boundary included, is at distance >= r from
/// every obstacle and a robot centred anywhere on it never penetrates one. Straight sides (those of
/// rectangles, since n is a multiple of 4) are offset by exactly r plus a margin of 1e-6 of the
/// map's coordinate scale (1e-3 on a 1000-unit map), which absorbs the rounding of Boost's overlay
/// (it snaps the intersection points it creates to a grid, about 5e-8 of the scale). The price is a
/// thin band, at most r (1 / cos(pi / n) - 1) + margin wide round corners (maxBandWidth()), that is
/// free for the robot but blocked here; planners bridge it with their exact collision checker.
///
/// Construction: convex shapes are summed with the n-gon as the hull of the vertex sums; simple
/// non-convex polygons are triangulated first (the sum of a union is the union of the sums); the
/// pieces are united pairwise (divide and conquer) with Boost.Geometry and subtracted from the
/// shrunk bounds. Queries use a uniform grid of the boundary edges (segment and nearest-point
/// queries: the cells along a segment are visited in order, so a search ends at the first hit's
/// cell; every cell that holds no edge knows its component; box queries read the cells the box
/// meets), with exact double arithmetic on the edges and a length tolerance of 1e-10 of the scale
/// (tolerance()).
///
/// Thread safety: immutable after construction; every const query may run concurrently.

#include "rbso/core/geometry.hpp"
#include "rbso/core/world.hpp"

#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace rbso {

/// A point on the free-space boundary: on edge `edge` of ring `ring`, the edge running from vertex
/// `edge` to vertex `edge + 1` (cyclically), at parameter `u` in [0, 1] along it.
struct BoundaryPoint {
  int ring = -1;   ///< index into FreeSpace::rings(); -1 for "no boundary"
  int edge = -1;   ///< edge index within the ring
  double u = 0.0;  ///< 0 at the edge's first vertex, 1 at its second
  Vec2 point{0.0, 0.0};
};

/// Where a segment first enters a C-obstacle.
struct BoundaryHit {
  double t = 0.0;       ///< parameter along the query segment a + t (b - a), in [0, 1]
  BoundaryPoint where;  ///< the boundary point of entry
};

/// One C-obstacle region: the union of some grown obstacles (outer ring counter-clockwise) with
/// the free pockets it encloses as holes (clockwise). For rendering and graph planners.
struct CObstacle {
  std::vector<Vec2> outer;
  std::vector<std::vector<Vec2>> holes;
};

/// The free space of one world for one robot radius (see the file comment).
///
/// Boundary rings: the rings of the free space, each stored open (the last vertex is not a copy of
/// the first). A ring is either the outer boundary of a connected free component (counter-clockwise:
/// the walls of the shrunk bounds together with the C-obstacles merged into them) or a hole of one
/// (clockwise: the outline of a C-obstacle inside that component). Either way the free space lies
/// to the LEFT of every edge and the C-obstacle (or the outside of the bounds) to its right, so
/// walking a ring in its stored order keeps the obstacle on the robot's right.
class FreeSpace {
 public:
  /// Builds the free space: O((N n) log(N n)) for N obstacle pieces (one per convex shape, one per
  /// triangle of a non-convex polygon) of about n vertices each, dominated by the union.
  /// @param world the map (copied where needed; it need not outlive this object).
  /// @param robotRadius r in units, finite and >= 0 (0: the obstacles themselves).
  /// @param circleSegments n, segments per full circle of rounded corners; rounded up to a multiple
  ///        of 4 and clamped to [8, 1024]. More segments: a thinner lost band, more edges.
  /// @throws GeometryError for a non-finite or negative radius, or an invalid world.
  FreeSpace(const World& world, double robotRadius, int circleSegments = 32);
  ~FreeSpace();
  FreeSpace(const FreeSpace&) = delete;
  FreeSpace& operator=(const FreeSpace&) = delete;

  /// The robot radius r this free space was built for, units.
  double robotRadius() const;
  /// Segments per full circle actually used (a multiple of 4).
  int circleSegments() const;
  /// The offset actually applied to straight sides and to the bounds: r plus the rounding margin.
  double inflation() const;
  /// Widest possible band that is free for the robot but blocked here, units.
  double maxBandWidth() const;
  /// Length tolerance of the queries (points closer than this coincide), units: 1e-10 of the
  /// map's coordinate scale.
  double tolerance() const;
  /// The bounds shrunk by inflation(); empty (min > max) when the robot does not fit.
  const Rect& bounds() const;

  /// The boundary rings (see the class comment).
  const std::vector<std::vector<Vec2>>& rings() const;
  /// True when ring `ring` is a hole of its component (clockwise: the outline of a C-obstacle).
  bool isHole(int ring) const;
  /// The connected free component (0-based) that ring `ring` bounds.
  int component(int ring) const;
  /// Number of connected free components (0 when the robot fits nowhere).
  int componentCount() const;
  /// Perimeter of ring `ring`, units.
  double perimeter(int ring) const;
  /// Start and end vertex of edge `edge` of ring `ring` (indices taken cyclically).
  std::pair<Vec2, Vec2> edge(int ring, int edge) const;
  /// The C-obstacle regions (grown and united obstacles, not clipped to the bounds).
  const std::vector<CObstacle>& cObstacles() const;

  /// True when p is strictly inside a C-obstacle or outside the shrunk bounds; the boundary counts
  /// as free (up to tolerance()). O(1) in a grid cell that holds no edge; elsewhere decided by the
  /// side of the nearest boundary feature, found in the cells round p.
  bool blocked(const Vec2& p) const;
  /// The connected free component containing p, or -1 when p is blocked.
  int componentOf(const Vec2& p) const;

  /// The first point where the segment [a, b], driven from a towards b, ENTERS a C-obstacle:
  /// crossing an edge from its free side, or leaving a vertex in a direction outside its free cone.
  /// Sliding along an edge or grazing a vertex is not an entry; an entry at b itself is ignored (b
  /// is reached). `a` must be free (possibly on the boundary): an entry at a (t = 0) is reported
  /// when the direction points into the obstacle there. Of two entries at exactly the same t, the
  /// one on the edge listed first (ring by ring, edge by edge) is reported. O(c + k) for the c grid
  /// cells from a to the entry and the k edges stored in them.
  std::optional<BoundaryHit> firstEntry(const Vec2& a, const Vec2& b) const;
  /// True when the robot centre can drive from a to b without entering a C-obstacle (a free).
  bool segmentFree(const Vec2& a, const Vec2& b) const { return !firstEntry(a, b).has_value(); }
  /// True when moving from the boundary point `at` in `direction` (non-zero) immediately enters the
  /// C-obstacle: at a vertex, `direction` lies outside the vertex's free cone; inside an edge, it
  /// points to the edge's right. Directions along an edge count as free.
  bool entersObstacle(const BoundaryPoint& at, const Vec2& direction) const;

  /// The boundary point nearest to p (ring -1 when there is no boundary at all); searched in the
  /// grid cells round p.
  BoundaryPoint nearestBoundaryPoint(const Vec2& p) const;
  /// p itself when it is free; otherwise its projection onto the nearest boundary point, which is
  /// free (goal repair). Returns p unchanged when there is no free space at all.
  Vec2 nearestFreePoint(const Vec2& p) const;
  /// The edges (ring, edge) whose bounding box meets the axis-aligned box [c - radius, c + radius]
  /// (a superset of those meeting the disc), in ascending order. O(cells the box meets + k).
  std::vector<std::pair<int, int>> edgesNear(const Vec2& c, double radius) const;
  /// The same boundary point with u snapped to 0 or 1 (and `edge` moved accordingly) when the point
  /// is within tolerance() of a vertex; vertex points are reported as (edge = vertex, u = 0).
  BoundaryPoint snap(const BoundaryPoint& at) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbso
