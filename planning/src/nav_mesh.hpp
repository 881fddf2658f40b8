#pragma once
// The navigation mesh of a free space (private to planning/): a constrained Delaunay triangulation
// of the FreeSpace rings (CGAL, Constrained_Delaunay_triangulation_2 with exact predicates), keeping
// only the triangles inside the free space. Polyanya (polyanya.hpp) searches it.
//
// Size: V = the rings' vertices, about 2 V triangles; memory and build time O(V log V), i.e.
// proportional to the free-space boundary (no vertex pairs). Immutable after construction: every
// const query may run concurrently.

#include "rbso/core/geometry.hpp"
#include "rbso/planning/free_space.hpp"

#include <array>
#include <memory>
#include <vector>

namespace rbso {
namespace planning_detail {

class NavMesh {
 public:
  /// A free triangle, vertices counter-clockwise. next[i] is the triangle across edge i, the edge
  /// from v[i] to v[(i + 1) % 3], or -1 when that edge is part of the free-space boundary.
  struct Triangle {
    std::array<int, 3> v{};
    std::array<int, 3> next{};
  };

  /// How the free space is triangulated: CGAL's constrained Delaunay triangulation (the planner's),
  /// or a constrained triangulation without the Delaunay flips (tests: the search must not depend
  /// on the triangulation).
  enum class Triangulation { ConstrainedDelaunay, Constrained };

  /// Triangulates `space` (which need not outlive the mesh).
  explicit NavMesh(const FreeSpace& space, Triangulation kind = Triangulation::ConstrainedDelaunay);
  ~NavMesh();
  NavMesh(const NavMesh&) = delete;
  NavMesh& operator=(const NavMesh&) = delete;

  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  /// True when a shortest path may bend at vertex v: the boundary turns away from the free space
  /// there (free angle above 180 degrees, or nearly straight).
  bool corner(int v) const { return corner_[static_cast<std::size_t>(v)] != 0; }
  /// False only when a path arriving at corner v along `direction` and turning left (`left`) or
  /// right there cannot be taut: no boundary edge at v lies on the turn's inner side, so a shorter
  /// path cuts the turn. (A vertex where rings touch allows every turn.)
  bool tautTurn(int v, const Vec2& direction, bool left) const;
  /// The triangles whose closed region contains p (up to the length tolerance), ascending; empty
  /// when p is outside the free space. O(cells of p + k).
  void locate(const Vec2& p, std::vector<int>& out) const;
  /// The boundary edges (triangle, edge index) within `reach` of p that p lies strictly beyond (on
  /// the blocked side): where a point just outside the mesh, in the band the free space blocks but
  /// the disc does not, enters it. Ascending. O(cells the box of the reach meets + k).
  void entries(const Vec2& p, double reach, std::vector<std::pair<int, int>>& out) const;
  /// Points closer than this coincide, units (FreeSpace::tolerance()).
  double tolerance() const { return tolerance_; }

  // Chains: a path that turns round corner v and hugs the boundary from there follows v's ring in
  // direction dir (+1: the rings' stored order, obstacle on the path's right, a right turn; -1: a
  // left turn). The chain from v is v and the bend vertices that follow it, as long as none is
  // shared by two rings and the turning after v stays below kChainTurning: on such a convex run
  // the straight rays leaving it tangentially never cross, so one search root can stand for the
  // whole run (polyanya.cpp).
  /// The turning cap of a chain after its first vertex, radians: 135 degrees, a polygonised quarter
  /// circle with the corners of the straight sides next to it. The rays leaving a run then sweep
  /// less than a full turn (the first vertex adds less than half a turn), so they never cross.
  static constexpr double kChainTurning = 0.75 * 3.141592653589793;
  /// The last offset of the chain from v in direction dir (0: v alone, or v not on one ring).
  int chainRun(int v, int dir) const {
    return (dir > 0 ? runForward_ : runBackward_)[static_cast<std::size_t>(v)];
  }
  /// The vertex k steps from v along its ring in direction dir (k <= chainRun(v, dir) + 1).
  int chainVertex(int v, int dir, int k) const;
  /// The boundary length from v to chainVertex(v, dir, k).
  double chainLength(int v, int dir, int k) const;
  /// The offset of vertex w in the chain from v in direction dir, or -1 when w is not on it.
  int chainOffset(int v, int dir, int w) const;

 private:
  template <class Tri>
  void build(const FreeSpace& space);

  // Ring points from which the build runs its independent parts on two threads.
  static constexpr std::size_t kParallelPoints = 4096;
  struct Index;
  std::vector<Vec2> points_;
  std::vector<char> corner_;
  std::vector<std::array<Vec2, 2>> ringNeighbours_;  // the previous and next ring vertex
  std::vector<char> touching_;                       // the vertex occurs more than once in the rings
  std::vector<Triangle> triangles_;
  // The rings for the chains (see the constructor): each vertex's place in them.
  struct ChainSlot {
    int ring = -1;    // -1: on no ring or on several (no chain)
    int pos = 0;      // position in its ring
    int n = 0;        // the ring's size
    int ids = 0;      // index of the vertex in loopIds_ (first copy of its ring)
    int lengths = 0;  // index of the same place in loopLength_
  };
  std::vector<ChainSlot> slot_;
  std::vector<int> loopIds_;
  std::vector<double> loopLength_;
  std::vector<int> runForward_;
  std::vector<int> runBackward_;
  std::unique_ptr<Index> index_;
  double tolerance_ = 0.0;
};

}  // namespace planning_detail
}  // namespace rbso
