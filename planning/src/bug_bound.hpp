#pragma once
// An admissible lower bound on the length of Bug2's path from s to g (private to planning/;
// BugPlanner::solveLengthBounds). Written here because it is a property of our Bug2, not of any
// library's.
//
// Bug2 drives the m-line from s to g; at each C-obstacle it hits it follows the boundary to the
// first m-line point closer to g from which the way to g is free, and drives on. Where the
// obstacle is a convex hole ring (an isolated convex C-obstacle: every rectangle that overlaps no
// other), that point is the m-line's exit from it, so the walk is one of the ring's two arcs
// between entry H and exit L. The path is then |g - s| plus, for each such obstacle, arc - |H L|.
// The bound adds that detour for the convex obstacles the m-line crosses, in order from s, while
// nothing else can change what Bug2 does:
// - it stops at the first contact of the m-line with any other ring (the outer boundary, merged
//   obstacles): a walk round those may pass several m-line crossings at once;
// - it counts no obstacle entered within the sensor range of g: from there the robot may drive
//   straight to g when the exact swept-disc test finds the way open (through the thin band the
//   polygons block round corners);
// - it counts no obstacle whose box lies within the goal tolerance of g (the walk would end there);
// - s or g in the blocked band (free_space.hpp): the straight-line distance.
// The arc is the one the following rule picks (`auto`: the side whose first edge points more
// towards g; `left`, `right`) where that choice is clear, else the shorter one. Each counted
// detour is lowered by the rounding the path's polyline may absorb (points within the tolerance
// merged). So the bound is never above the length of Bug2's exact solution, and equal to it
// (up to that rounding) when the m-line meets only convex obstacles outside the sensor range.
//
// Cost: one walk of a grid of ring boxes along the segment, and for each convex obstacle whose box
// the segment enters, the side of the line at every few of its vertices and then at those between
// the two samples where it changes (lineCrossesConvexRing; no boundary walk, no collision query):
// 1.58 us against 22.9 us for a Bug2 query on the pairs the lazy allocator priced on
// maps/swarm-1000.yaml, with a pass over every vertex; 1.43 us against 1.62 us on BM_BugScaleBounds'
// pairs now (with the flat arrays below, and BugPlanner::solveLengthBounds finding a start's part
// once per run of requests and a goal's target through each thread's cache).

#include "box_grid.hpp"

#include "rbso/planning/free_space.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace rbso::planning_detail {

/// Where the line through `from` along d changes side between consecutive vertices of a convex
/// ring of n >= 3 vertices (either orientation): the edges (vertex k to k + 1, mod n) and the
/// fractions along them, in the order a pass over vertices 0 .. n - 1 (with n - 1 before 0) meets
/// them; true when there are exactly two.
///
/// The answer is that pass's, each side evaluated the same way (cross(d, v - from)), in about
/// 2 sqrt(2 n) evaluations instead of n: it evaluates every s-th vertex (s ~ sqrt(n / 2)) first,
/// then only the two runs between samples of different sides. On a convex ring the side between
/// two samples on one side is that side (the signed distance is unimodal round the ring), so this
/// holds unless a sample lies within `clear` / |d| of the line, where rounding could tell; then,
/// and where the samples do not show two changes, it passes over every vertex. `clear` must exceed
/// the rounding of cross(d, v - from) by far (the caller: 1e-8 |d| (|d| + ring size + |from|)).
bool lineCrossesConvexRing(const Vec2* ring, int n, const Vec2& from, const Vec2& d, double clear,
                           int edges[2], double us[2]);

class Bug2Bound {
 public:
  /// @param space the free space Bug2 runs in (must outlive this object).
  /// @param sensorRange units, > 0: BugParams::sensorRange.
  /// @param goalTolerance units, >= 0: BugParams::goalTolerance.
  /// @param direction +1 left, -1 right, 0 auto (BugParams::direction).
  Bug2Bound(const FreeSpace& space, double sensorRange, double goalTolerance, int direction);

  /// The bound for the disc's centre from s to g (see the file comment). Thread-safe.
  double operator()(const Vec2& s, const Vec2& g) const;

  /// A number no other Bug2Bound of this process has had (> 0), for caches of its answers.
  std::uint64_t id() const { return id_; }

  /// What the bound needs of a start whatever the goal, so that a row's bounds find it once:
  /// whether it lies in the blocked band, and then its nearest boundary point.
  struct Start {
    Vec2 point;
    bool blocked = false;
    BoundaryPoint onBoundary;
  };
  Start start(const Vec2& s) const;
  /// What the bound needs of a goal: the point Bug2 aims at (its nearest free point).
  Vec2 target(const Vec2& g) const;
  /// operator()(s.point, g), given start(s.point) and target(g).
  double operator()(const Start& s, const Vec2& g, const Vec2& target) const;

 private:
  // A convex ring's vertices are vertices_[first, first + count), its edges (vertex k to k + 1,
  // mod count) edges_[first, first + count): one array each, so that the pass over a ring's
  // vertices reads only those, in order (3.5% of a bound on the 1,000-robot map, against a
  // vector per ring), and an edge's length and direction are computed once, not per crossing.
  struct Convex {
    Vec2 lo, hi;  // bounding box
    int first = 0, count = 0;
    double perimeter = 0.0;
  };
  struct Edge {
    double along = 0.0;   // arc length from vertex 0 to the edge's start
    double length = 0.0;  // |e|
    Vec2 direction;       // e / |e| (zero for a point)
  };
  struct Chunk {  // a run of consecutive edges of a ring that is not convex
    int ring = 0;
    int first = 0;  // edges first .. first + count - 1
    int count = 0;
    Vec2 lo, hi;
  };

  // Where the segment s + t d, t in [0, 1], first comes within the tolerance of the chunk's edges;
  // 2 (beyond the segment) when it does not.
  double firstContact(const Chunk& chunk, const Vec2& s, const Vec2& d) const;

  std::uint64_t id_;
  const FreeSpace& space_;
  double sensorRange_;
  double goalTolerance_;
  int direction_;
  double tol_;
  std::vector<Convex> convex_;
  std::vector<Vec2> vertices_;  // of the convex rings
  std::vector<Edge> edges_;
  std::vector<Chunk> chunks_;
  std::optional<BoxGrid> grid_;  // items: convex_ (ids 0 ..), then chunks_ (ids convex_.size() ..)
};

}  // namespace rbso::planning_detail
