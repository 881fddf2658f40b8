#pragma once
/// @file
/// The visibility-graph geodesic planner that rbso shipped as `geodesic` before the navigation mesh
/// (Polyanya) replaced it, kept in the tests as an independent REFERENCE: a different algorithm on
/// the same conservative free space (FreeSpace polygons), so both must give equal shortest lengths.
/// Not registered, not installed. Its documentation as it was follows.
///
/// Exact shortest paths for a disc robot among the static obstacles (docs/algorithm.md §6-§7, `geodesic`):
/// the optimum every other planner and cost model is measured against.
///
/// Method: the visibility graph of the configuration space (Lozano-Pérez & Wesley, "An algorithm for
/// planning collision-free paths among polyhedral obstacles", CACM 22(10), 1979; de Berg, Cheong, van
/// Kreveld & Overmars, "Computational Geometry", 3rd ed., Springer 2008, chapter 15). The C-space is
/// the FreeSpace of radius r (free_space.hpp): the obstacles grown by r as polygons that circumscribe
/// the true rounded offset. A shortest path among polygonal obstacles is a polyline whose inner
/// vertices are obstacle vertices (de Berg et al., Lemma 15.1); it can only bend round a CONVEX one
/// (a reflex vertex never lies on it), and at such a vertex both of its segments are tangent to the
/// obstacle (the "reduced" visibility graph). So:
/// - graph vertices: the convex vertices of the FreeSpace rings (where the boundary turns right with
///   the free space on its left, i.e. the free angle exceeds 180 degrees);
/// - graph edges: pairs (u, w) in the same free component whose line is tangent at u and at w (both
///   ring neighbours of each end on one side of it), that FreeSpace::firstEntry finds free of any
///   C-obstacle, and that CollisionChecker::sweptDiscFree confirms;
/// - a query links its start and each goal to the vertices it sees tangentially (the same tests),
///   adds the direct start-goal segment when sweptDiscFree allows it, and runs Dijkstra (Boost.Graph
///   dijkstra_shortest_paths_no_init on a compressed sparse row graph, the start's links as seeds).
///
/// Authority: a segment is part of a path only if CollisionChecker::sweptDiscFree(a, b, r) holds
/// (touching allowed); FreeSpace only proposes (vertices, tangency, the firstEntry prefilter). Every
/// segment of every returned path therefore passes sweptDiscFree, whatever the FreeSpace rounding.
///
/// What "exact" means here: the path is a shortest path in the closed conservative free space (the
/// polygons), with the direct start-goal segment and band points (below) judged by sweptDiscFree
/// alone, so it is never longer than the polygonal optimum. Against the TRUE optimum of the disc
/// (round corners) it is never shorter (every path is valid for the disc) and, where the path can be
/// pushed outwards by d = R - r (R = FreeSpace::inflation() / cos(pi / n), the circumradius of the
/// corner polygons; d ~ r (1 / cos(pi / n) - 1) + the FreeSpace margin; cornerExcess()), longer by
/// at most about d * Theta, Theta the total turning angle of the path in radians (follow the true
/// path offset by d: its arcs of radius r + d enclose the corner polygons). For the default n = 128,
/// r = 5 on a 1000-unit map, d = 0.0025 (0.0015 from the polygons, 0.001 the margin), i.e. < 0.004
/// per quarter turn. Gaps narrower than 2 R may be closed here although the disc fits (no bound).
///
/// Band points: a start or goal can be free for the disc (discFree) but inside the thin band that
/// FreeSpace blocks round corners (and along straight sides, by its margin). Such a point is linked
/// to EVERY convex vertex (any component) for which sweptDiscFree holds, without the tangency and
/// firstEntry tests, which assume a free point. Cost O(V) swept-disc queries, once per such point.
///
/// Outcomes: ExactSolution with a path from the start to exactly the goal (a single point when they
/// coincide); InvalidStart / InvalidGoal (not finite, or discFree fails; path {start});
/// ApproximateSolution when the goal is not connected to the start (another free component, or every
/// link refused): the path leads by the shortest route to the reached graph node (start or vertex)
/// nearest to the goal, the closest point the graph can say it reaches; Timeout when the stop
/// condition has expired before the query, or during the build of a radius' graph (a partial graph is
/// never kept, so results stay deterministic). Trapped is never returned (this is not reactive).
///
/// Complexity, V convex vertices, E FreeSpace boundary edges, G graph edges: building the graph of a
/// radius costs the FreeSpace build, then for each vertex u one constant-time test per group of up to
/// 32 consecutive ring vertices (can a line tangent at u reach the group's disc?) and the tangency
/// tests of the pairs in the groups that pass: O(V^2 / 32 + V M) with M the vertices near u's tangent
/// lines (~2 V / n). The K pairs tangent at both ends (K << V^2: 3320 of 3.3 million pairs on the
/// paper map at n = 128) cost one firstEntry, O(log E + k), and when free one sweptDiscFree. A query
/// costs O(V) tangency tests and O(k) visibility tests per new point (the links of a point are
/// cached, so a goal is linked once for a whole matrix), one Dijkstra O((V + G) log V) from the
/// start, then O(links) per goal. Measured on maps/paper-map.yaml, r = 5, n = 128 (2 cores, Release):
/// build 14 ms (V = 2560, G = 2843; FreeSpace 2 ms of it); a 20 x 20 matrix of new points 7.5 ms.
/// Candidate segments through a cell that lies inside a rectangle or circle of the world are refused
/// early by a raster of such cells (obstacle_raster.hpp; it never changes a result). Large grid maps
/// stay expensive, as the graph is all-pairs: the MovingAI lak503d map (922 rectangles, r = 0.3) takes
/// 1.0 s (1.8 s without the raster); the 2000 x 2000 ROS map 100by100_10 (5715 rectangles, r = 0.1)
/// 6.7 s with circle_segments 8 (8.6 s without), 34 s with the default 128 (not within 60 s without;
/// confirming the visible edges with FCL dominates); prm answers there in 0.2 s.

#include "rbso/core/planner.hpp"
#include "rbso/planning/free_space.hpp"

#include <map>
#include <memory>
#include <vector>

namespace rbso {
namespace reference {

/// Size and cost of one radius' visibility graph.
struct VisibilityGraphStats {
  int vertices = 0;        ///< convex free-space vertices
  int edges = 0;           ///< undirected graph edges
  int candidatePairs = 0;  ///< vertex pairs that passed the tangency test (checked for visibility)
  double buildTime = 0.0;  ///< s, FreeSpace and graph together
};

/// The visibility-graph shortest-path planner (see the file comment). Keeps one graph per robot
/// radius for its whole life (the obstacles are static). Not thread-safe: one instance per thread
/// (queries mutate the caches). Deterministic.
class VisibilityGraphPlanner : public Planner {
 public:
  /// @param checker must outlive the planner; circleSegments as GeodesicParams::circleSegments.
  explicit VisibilityGraphPlanner(const CollisionChecker& checker, int circleSegments = 128);
  ~VisibilityGraphPlanner() override;

  /// multiQuery, deterministic, neither reactive nor optimizing.
  PlannerCaps caps() const override;
  std::vector<ParamInfo> params() const override;

  /// The free space of radius r, building the radius' graph on first use.
  /// @throws GeometryError for a radius that is not finite and > 0.
  const FreeSpace& freeSpace(double robotRadius);
  /// Statistics of the graph of radius r, building it on first use.
  /// @throws GeometryError for a radius that is not finite and > 0.
  VisibilityGraphStats graphStats(double robotRadius);
  /// d = R - r for radius r (see the file comment): the excess over the true optimum per radian of
  /// turning, units. Builds the radius' graph on first use.
  /// @throws GeometryError for a radius that is not finite and > 0.
  double cornerExcess(double robotRadius);

 protected:
  /// One query (see the file comment for the outcomes): a row of one goal.
  PlanResult solve(const PlanRequest& request, const StopCondition& stop) override;
  /// One Dijkstra per start answers its row: each goal's distance is the minimum over its links
  /// (vertex v: dist(v) + |v - goal|; or the direct segment). Each result's planningTime is the
  /// row's time divided by the number of goals.
  std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                 const StopCondition& stop) override;

 private:
  std::vector<PlanResult> row(const PlanRequest& request, const std::vector<Vec2>& goals,
                              const StopCondition& stop);
  struct Graph;
  // The graph of radius r, built on first use; nullptr when `stop` expired during the build.
  Graph* graph(double robotRadius, const StopCondition& stop);

  const CollisionChecker* checker_ = nullptr;
  int circleSegments_ = 128;
  std::map<double, std::unique_ptr<Graph>> graphs_;
};

}  // namespace reference
}  // namespace rbso
