#pragma once
/// @file
/// The Bug family of reactive planners (docs/algorithm.md §7, `bug`): Bug0, Bug1 and Bug2 (Lumelsky &
/// Stepanov, "Path-planning strategies for a point mobile automaton moving amidst unknown obstacles of
/// arbitrary shape", Algorithmica 2, 1987) and TangentBug (Kamon, Rivlin & Rimon, "TangentBug: a
/// range-sensor-based navigation algorithm", IJRR 17(9), 1998), in the form given by Choset et al.,
/// "Principles of Robot Motion" (MIT Press 2005), chapter 2.
///
/// The robot is a disc of radius r; the algorithms run on its centre in the configuration space, the
/// FreeSpace of radius r (built once per radius and cached). Motion is analytic, edge by edge: a
/// motion-to-goal segment ends exactly where it first enters a C-obstacle, and boundary following
/// walks whole boundary edges, stopping exactly at the events of the variant (m-line crossings,
/// closest points, leave points, the closing of a loop). There are no fixed small steps, so one
/// query costs O(B log E) for B boundary edges walked and E edges in the map.
///
/// What is SENSED (CollisionChecker queries, the authority on collisions) and what is GEOMETRIC:
/// - sensed: validity of start and goal (discFree: InvalidStart / InvalidGoal); "the way to the goal
///   is open": whenever the goal is within `sensor_range`, before each motion-to-goal segment (and at
///   every sensing point of TangentBug's boundary following), sweptDiscFree(x, goal, r) decides
///   whether the robot drives straight to the goal. This is also what lets a goal lying in the thin
///   band that FreeSpace blocks around rounded corners (see free_space.hpp) be reached exactly.
///   Ray casts and obstacleDistance are not used: the free extent of a disc along a direction is a
///   swept-disc question, which a centre ray or a point clearance answers only approximately.
/// - geometric (FreeSpace, exact on the conservative polygons): where a motion-to-goal segment makes
///   contact (firstEntry), the boundary being followed, the m-line crossings, the local direction
///   tests at leave points, and TangentBug's range sensor: the endpoints O_i of the visible boundary
///   within `sensor_range` and d_reach are computed from the boundary edges within range with exact
///   visibility tests, i.e. an analytic model of a continuous range sensor.
///
/// Rules of the variants (H = hit point, g = goal, x = robot):
/// - bug0: leave the boundary at the first boundary vertex from which the direction to g does not
///   enter the obstacle. Incomplete (it may cycle): a hit point met twice means Trapped.
/// - bug1: go once all the way round, remembering the boundary point Q closest to g; then go to Q
///   the shorter way round and leave; Trapped when the direction to g at Q enters the obstacle.
/// - bug2 (default): follow the m-line (the segment from the start to g); leave at an m-line point
///   closer to g than H from which the direction to g does not enter the obstacle; Trapped when the
///   robot comes back to H.
/// - tangent: motion-to-goal towards g while the way is free within range, else towards the sensed
///   endpoint O minimising d(x, O) + d(O, g) (re-sensing after each vertex reached, or after half
///   the range when O lies on the sensor's circle); at a local minimum (d(O, g) >= d(x, g)) it drives
///   to the blocking boundary and follows it in the direction of its last motion, tracking
///   d_followed (closest distance to g of the boundary sensed while following); it leaves towards
///   the point realising d_reach (the closest visible point of the followed boundary within range,
///   or the point sensor_range ahead towards g when that way is free) once d_reach < d_followed.
///   The robot hugs the boundary while following (a simplification of moving towards the O_i in the
///   chosen direction); sensing points are the vertices and every quarter range along long edges.
/// Following direction: `left` turns left at the hit point (obstacle on the right, the stored ring
/// order of FreeSpace), `right` the opposite, `auto` (default) the side whose first edge points more
/// towards g (ties: left); TangentBug under `auto` keeps the direction of its last motion.
/// Trapped: a full loop round a boundary without a leave point (or the variant's own trap rule).
///
/// Results: ExactSolution with a path from the start to exactly the goal; otherwise the path is the
/// route driven, cut at the point closest to the goal it reached: Trapped (see above), Timeout (the
/// stop condition expired; checked every few edges), ApproximateSolution (a cap on hits or path
/// points was reached, or the boundary could not be joined from a start in the lost band). Every
/// segment of a path is free for the disc (sweptDiscFree), touching allowed.

#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/planning/free_space.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rbso {
namespace planning_detail {
class Bug2Bound;
}

/// Parameters of the Bug planners (section "planner" of a scenario).
struct BugParams {
  /// Algorithm: bug0 | bug1 | bug2 | tangent. Not settable through the fixed-variant names.
  std::string variant = "bug2";
  /// Range of the sensor, units, > 0: within it the robot sees whether the way to the goal is open;
  /// TangentBug senses boundary endpoints within it. Longer: earlier shortcuts, costlier sensing.
  double sensorRange = 50.0;
  /// Units, >= 0: the robot counts as at the goal within this distance (the path still ends exactly
  /// at the goal). Only absorbs rounding; keep it small.
  double goalTolerance = 1e-6;
  /// Boundary-following direction: auto | left | right (see the file comment).
  std::string direction = "auto";
  /// Segments per full circle of the rounded C-space corners, [8, 1024], rounded up to a multiple of
  /// 4. More: tighter paths round corners, more edges to walk.
  int circleSegments = 32;
  /// Most obstacle encounters (boundary-following phases) per query, >= 1; beyond it the query ends
  /// as approximate_solution. A guard against cycling, never reached by bug1 / bug2 in practice.
  int maxHits = 1000;
  /// Most points in a path, >= 2; beyond it the query ends as approximate_solution.
  int maxPathPoints = 100000;
  /// Worker threads for planPairs() batches and planRows() matrices, [0, 1024], 0: one per hardware
  /// thread. Queries are independent, so results do not depend on it.
  int threads = 0;
};

/// A Bug-family planner (see the file comment). One instance per thread: plan() caches the
/// FreeSpace of each robot radius it is asked for. Deterministic.
class BugPlanner : public Planner {
 public:
  /// The variant names: bug0, bug1, bug2, tangent.
  static const std::vector<std::string>& variants();

  /// A planner whose variant comes from `planner.variant` (default bug2).
  /// @param context collision checker (must be set and outlive the planner) and planner.* entries.
  /// @throws ConfigError for an unknown key (listing the known ones) or a bad value;
  ///         Error when context.collision is null.
  explicit BugPlanner(const PlannerContext& context);
  /// A planner of the fixed variant `variant` (then `variant` is not an accepted key).
  /// @throws as above, and Error for an unknown variant name.
  BugPlanner(const PlannerContext& context, const std::string& variant);
  ~BugPlanner() override;

  /// reactive, deterministic, single-query.
  PlannerCaps caps() const override;
  std::vector<ParamInfo> params() const override;

  /// The bound parameters.
  const BugParams& settings() const { return params_; }
  /// The cached free space for radius r (built on first use). @throws GeometryError for bad r.
  const FreeSpace& freeSpace(double robotRadius);

 protected:
  /// One query (see the file comment for the outcomes). Complexity: building the FreeSpace of a
  /// new radius, then O(B log E) for B boundary edges walked.
  PlanResult solve(const PlanRequest& request, const StopCondition& stop) override;
  /// The queries on `threads` worker threads (after building their free spaces).
  std::vector<PlanResult> solvePairs(const std::vector<PlanRequest>& requests,
                                     const StopCondition& stop) override;
  /// A whole matrix (the full evaluation), one row per worker thread.
  std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                 const StopCondition& stop) override;
  /// Bug2: the straight line plus the detours round the isolated convex obstacles its m-line
  /// crosses, as far as Bug2's walk is sure to take them (planning/src/bug_bound.hpp); exact when
  /// the m-line meets only such obstacles. One grid walk and no boundary walk: about a tenth of a
  /// query on maps/swarm-1000.yaml. Other variants: the straight line. On `threads` threads.
  std::vector<double> solveLengthBounds(const std::vector<PlanRequest>& requests) override;

 private:
  void bind(const PlannerContext& context, bool variantSettable);

  BugParams params_;
  ParamSet paramSet_{"planner"};
  std::map<double, std::unique_ptr<FreeSpace>> freeSpaces_;
  std::map<double, std::unique_ptr<planning_detail::Bug2Bound>> bounds_;  // Bug2's, per radius
};

}  // namespace rbso
