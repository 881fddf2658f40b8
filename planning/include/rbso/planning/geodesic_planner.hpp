#pragma once
/// @file
/// Exact shortest paths for a disc robot among the static obstacles (docs/algorithm.md §6-§7, `geodesic`):
/// the optimum every other planner and cost model is measured against.
///
/// Method: Polyanya (Cui, Harabor & Grastien, "Compromise-free pathfinding on a navigation mesh",
/// IJCAI 2017) on a navigation mesh of the configuration space. The C-space is the FreeSpace of
/// radius r (free_space.hpp): the obstacles grown by r as polygons that circumscribe the true
/// rounded offset. Its boundary rings are triangulated once per radius (CGAL's constrained Delaunay
/// triangulation, exact predicates); a query is an online search of that mesh whose nodes are
/// intervals of mesh edges with the corner that sees them as root. A shortest path among polygons
/// bends only at boundary vertices where the free angle exceeds 180 degrees, and Polyanya returns
/// the shortest such polyline inside the mesh. One search answers a whole row (every goal of
/// planRows/planRows), settling the goals in order of distance.
///
/// What "exact" means here (unchanged from the visibility graph this planner replaced, which the
/// tests keep as a reference, tests/support/visibility_graph_planner.hpp): the path is a shortest
/// path in the closed conservative free space (the polygons), with the direct start-goal segment
/// judged by CollisionChecker::sweptDiscFree alone, so it is never longer than the polygonal
/// optimum. Against the TRUE optimum of the disc (round corners) it is never shorter (every path is
/// valid for the disc) and, where the path can be pushed outwards by d = R - r (R =
/// FreeSpace::inflation() / cos(pi / n), the circumradius of the corner polygons; cornerExcess()),
/// longer by at most about d * Theta, Theta the total turning angle of the path in radians. For the
/// default n = 128, r = 5 on a 1000-unit map, d = 0.0025, i.e. < 0.004 per quarter turn. Gaps
/// narrower than 2 R may be closed here although the disc fits (no bound).
///
/// Band points: a start or goal can be free for the disc (discFree) but inside the thin band that
/// FreeSpace blocks round corners and along straight sides (at most FreeSpace::maxBandWidth() w
/// wide; a BSO goal clamped to the map's edge lies in it). Such a point joins the search straight
/// through the boundary edges within 2 w of it: a start as the root of cones through those edges, a
/// goal as reached across them; every segment through the band is confirmed by
/// CollisionChecker::sweptDiscFree. When that fails, the point is joined through its nearest free
/// boundary point instead (at most 2 w longer). Against the visibility graph this planner replaced
/// (which linked a band point to every vertex the disc sees, O(V) swept-disc queries each), band
/// paths agree within 2 w (tests/planning/geodesic_planner_test.cpp), along straight walls within
/// about 1e-5 units on the paper map. The direct start-goal segment is tested exactly with
/// sweptDiscFree whenever a band point is involved or the mesh path is not straight but at most 8 w
/// longer than it.
///
/// Outcomes: ExactSolution with a path from the start to exactly the goal (a single point when they
/// coincide); InvalidStart / InvalidGoal (not finite, or discFree fails; path {start});
/// ApproximateSolution when the goal is not connected to the start (another free component, or a
/// band point that cannot be joined): the path leads by the shortest route to the reached corner
/// nearest to the goal (the start when none is nearer); Timeout when the stop condition expired
/// before or during the search (the mesh build itself runs to its end, so results stay
/// deterministic). Trapped is never returned (this is not reactive).
///
/// Complexity, V FreeSpace boundary vertices: the mesh has ~V triangles (plus 2 per hole), built in
/// O(V log V) time and O(V) memory after the FreeSpace (itself O(V log V)); no vertex pairs are
/// stored. A query expands the mesh between start and goals; its cost grows about with the square
/// of circle_segments n, because every vertex of a polygonised corner is a corner of its own whose
/// thin "wedge" of space behind it is searched separately (paper map, mean expansions per query:
/// 62 at n = 16, 2,616 at n = 128). Measured figures: README, "Geodesic planner".

#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/planning/free_space.hpp"

#include <map>
#include <memory>
#include <vector>

namespace rbso {

/// Parameters of the geodesic planner (section "planner" of a scenario).
struct GeodesicParams {
  /// Segments per full circle of the rounded C-space corners, [8, 1024], rounded up to a multiple of
  /// 4. More: paths closer to the true optimum (excess per radian of turning ~ r (pi / n)^2 / 2),
  /// a larger mesh (V grows linearly).
  int circleSegments = 128;
  /// Worker threads for rows (planRows, planPairs); 0: one per hardware thread. Results do not
  /// depend on it.
  int threads = 0;
};

/// Size and cost of one radius' navigation mesh.
struct NavMeshStats {
  int vertices = 0;        ///< FreeSpace boundary vertices in the mesh
  int corners = 0;         ///< of them, where a shortest path may bend (free angle > 180 degrees)
  int triangles = 0;       ///< free triangles
  double buildTime = 0.0;  ///< s, FreeSpace and mesh together
};

/// The navigation-mesh shortest-path planner (see the file comment). Keeps one mesh per robot
/// radius for its whole life (the obstacles are static). Not thread-safe: one instance per thread
/// (its batch calls run their own threads). Deterministic.
class GeodesicPlanner : public Planner {
 public:
  /// @param context collision checker (must be set and outlive the planner) and planner.* entries
  ///        (`circle_segments`, `threads`).
  /// @throws ConfigError for an unknown key (listing the known ones) or a bad value;
  ///         Error when context.collision is null.
  explicit GeodesicPlanner(const PlannerContext& context);
  ~GeodesicPlanner() override;

  /// multiQuery, deterministic, rowSearch; neither reactive nor optimizing.
  PlannerCaps caps() const override;
  std::vector<ParamInfo> params() const override;

  /// The bound parameters.
  const GeodesicParams& settings() const { return params_; }
  /// The free space of radius r, building the radius' mesh on first use.
  /// @throws GeometryError for a radius that is not finite and >= 0.
  const FreeSpace& freeSpace(double robotRadius);
  /// Statistics of the mesh of radius r, building it on first use.
  /// @throws GeometryError for a radius that is not finite and >= 0.
  NavMeshStats meshStats(double robotRadius);
  /// d = R - r for radius r (see the file comment): the excess over the true optimum per radian of
  /// turning, units. Builds the radius' mesh on first use.
  /// @throws GeometryError for a radius that is not finite and >= 0.
  double cornerExcess(double robotRadius);

 protected:
  /// One query (see the file comment for the outcomes): a row of one goal.
  PlanResult solve(const PlanRequest& request, const StopCondition& stop) override;
  /// One search per start answers its whole row; rows on `threads` workers sharing the mesh. Each
  /// answer's planningTime is its row's time divided by the number of goals.
  std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                 const StopCondition& stop) override;
  /// solve() per request, on `threads` workers.
  std::vector<PlanResult> solvePairs(const std::vector<PlanRequest>& requests,
                                     const StopCondition& stop) override;

 private:
  struct Structure;
  // The structure of radius r, built on first use.
  Structure& structure(double robotRadius);
  // Answers one row (thread-safe for one structure: each call takes its own search workspace).
  std::vector<PlanResult> row(Structure& s, const Vec2& start, const std::vector<Vec2>& goals,
                              const StopCondition& stop);

  GeodesicParams params_;
  ParamSet paramSet_{"planner"};
  std::map<double, std::unique_ptr<Structure>> structures_;
};

}  // namespace rbso
