#pragma once
/// @file
/// The planner extension point: one verb, plan(), from a start to a goal for a disc robot among the
/// static obstacles. Implementations: planning/ (Bug variants; later OMPL and geodesic).

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/registry.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace rbso {

/// Outcome of a query.
enum class PlanStatus {
  ExactSolution,        ///< the path ends at the goal
  ApproximateSolution,  ///< the path ends short of the goal (closest point reached)
  Trapped,              ///< a reactive planner went round an obstacle without finding a way
  Timeout,              ///< the stop condition ended the search before a path was found
  InvalidStart,         ///< the start is in collision or outside the bounds
  InvalidGoal,          ///< the goal is in collision or outside the bounds
};

/// Lowercase name of a status ("exact_solution", ...).
const char* toString(PlanStatus status);

/// One query.
struct PlanRequest {
  Vec2 start{0.0, 0.0};
  Vec2 goal{0.0, 0.0};
  double robotRadius = 5.0;  ///< units, >= 0 (0: a point robot)
};

/// When a planner must stop: a wall-clock deadline (steady clock), or a cancel flag another thread
/// sets (a SIGINT handler, an embedding application's stop button). Default: no limit, no flag.
/// Every planner polls expired() during its search.
struct StopCondition {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Not owned (it must outlive the queries that watch it); null: not cancellable. Setting it to
  /// true stops every query watching it at its next poll.
  const std::atomic<bool>* cancel = nullptr;
  /// A condition that expires `seconds` from now.
  static StopCondition after(double seconds);
  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  bool expired() const { return cancelled() || std::chrono::steady_clock::now() >= deadline; }
};

/// The answer to a query. `path` runs from the start to where the robot ends (the goal for an
/// exact solution), with at least one point; `length` is its polyline length.
struct PlanResult {
  PlanStatus status = PlanStatus::Timeout;
  std::vector<Vec2> path;
  double length = 0.0;        ///< units
  double planningTime = 0.0;  ///< s
  bool solved() const { return status == PlanStatus::ExactSolution; }
};

/// What a planner can do, as data.
struct PlannerCaps {
  bool multiQuery = false;  ///< keeps a structure across queries (roadmaps, graphs)
  bool reactive = false;    ///< senses locally instead of using the whole map (Bug family)
  bool optimizing = false;  ///< improves the path with time (RRT*, PRM*, ...)
  bool deterministic = true;
  /// Answers a whole row (one start, many goals) for about the price of one pair: one graph search
  /// on a kept roadmap or graph, or one tree grown per start. Lazy allocation then asks for a
  /// robot's whole row on its first need instead of single pairs.
  bool rowSearch = false;
  /// Every returned path lies in a conservative model of the free space (e.g. FreeSpace, whose
  /// round parts circumscribe the true offset curve), with each bridge out of it confirmed by
  /// CollisionChecker::sweptDiscFree: the base class then skips its own exact re-check of the path
  /// (step 4 of the contract). Bug and geodesic set it: at 300 robots the re-check of their
  /// many-segment paths made a mission's planning 6.7x slower (docs/architecture.md).
  bool freeByConstruction = false;
  /// lengthBounds() is tighter than the straight-line distance (Bug2: the detours round the
  /// isolated convex obstacles its m-line crosses), at a fraction of a query's price. Lazy
  /// allocation then prices candidates by these bounds first and plans only what they leave open.
  bool lengthBounds = false;
};

/// What a planner factory is given.
struct PlannerContext {
  const CollisionChecker* collision = nullptr;  ///< outlives the planner
  ParamEntries params;                          ///< the scenario's planner.* entries (no name)
  std::uint64_t seed = 1;                       ///< for randomised planners
};

/// Many queries at once: from every start to every goal (a cost matrix, or one row of it).
struct RowsRequest {
  std::vector<Vec2> starts;
  std::vector<Vec2> goals;
  double robotRadius = 5.0;  ///< units, >= 0
};

/// A path planner for a disc robot. Planners may keep state between queries (multi-query
/// structures, RNG) and are not required to be thread-safe: use one instance per thread.
///
/// The contract is kept here, once, as OMPL's base class wraps solve(): plan(), planRows() and
/// planPairs() are not virtual. Each
///  1. refuses a radius that is not finite and >= 0 (GeometryError: misuse, not a query outcome);
///  2. answers a start (goal) that is not finite or not free for the disc (CollisionChecker::discFree)
///     with InvalidStart (InvalidGoal) and the path {start}, without asking the planner;
///  3. answers a goal equal to its start with an exact solution {start} of length 0 (plan() and
///     planPairs(); rows pass such pairs on, and the planners answer them the same), and hands
///     the other valid queries to the protected virtual solve() / solveRows() / solvePairs();
///  4. checks that every returned path starts at the start (Error otherwise: a planner bug) and
///     re-checks it with the exact collision check: a path is cut before its first segment that
///     sweptDiscFree refuses (an exact solution then becomes approximate); skipped for planners
///     whose caps() say freeByConstruction;
///  5. sets length (the polyline's) and planningTime (of the call; a batch's time shared equally
///     among its answers unless the planner reported its own).
/// Never throws for unreachable or invalid queries: those are statuses.
class Planner {
 public:
  virtual ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans one query (see the class comment).
  PlanResult plan(const PlanRequest& request, const StopCondition& stop);
  /// Plans from every start to every goal: result[i][j] answers starts[i] -> goals[j], as plan()
  /// would (the answers must not depend on how the planner batches them, thread count included).
  std::vector<std::vector<PlanResult>> planRows(const RowsRequest& request, const StopCondition& stop);
  /// Plans a batch of independent queries; answers in request order, each as plan() would.
  std::vector<PlanResult> planPairs(const std::vector<PlanRequest>& requests, const StopCondition& stop);
  /// Lower bounds on path length, one per request in order: never above the length of the path of
  /// an exact solution plan() gives that request with no time limit (other outcomes have no length
  /// to bound). The straight-line distance unless caps().lengthBounds; 0 for an endpoint that is
  /// not finite. Endpoints are not checked for collision (a bound prices, it does not plan).
  /// @throws GeometryError for a radius that is not finite and >= 0; Error when the planner
  ///         answers the wrong count or a value that is not finite and >= 0 (a planner bug).
  std::vector<double> lengthBounds(const std::vector<PlanRequest>& requests);

  virtual PlannerCaps caps() const = 0;
  /// The planner's parameters with their current values (for listings and results).
  virtual std::vector<ParamInfo> params() const = 0;
  /// The collision checker the planner plans against and its answers are checked with.
  const CollisionChecker& collisionChecker() const { return *checker_; }

 protected:
  /// @param checker the exact collision check (must outlive the planner).
  /// @param what the planner as named in messages, e.g. "bug planner".
  /// @throws Error when checker is null.
  Planner(const CollisionChecker* checker, std::string what);

  /// Plans a valid query (finite radius >= 0, start and goal free for the disc): status and path
  /// (from the start) are what count; the base sets length and time.
  virtual PlanResult solve(const PlanRequest& request, const StopCondition& stop) = 0;
  /// Valid rows (every start and goal free): one vector of goals.size() answers per start. The
  /// default asks solve() per pair; planners that answer a row with one search, or run rows in
  /// parallel, override it.
  virtual std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                         const StopCondition& stop);
  /// Valid pairs, answers in order. The default asks solve() per pair; planners whose queries are
  /// independent override it to run them in parallel.
  virtual std::vector<PlanResult> solvePairs(const std::vector<PlanRequest>& requests,
                                             const StopCondition& stop);

  /// Bounds for requests with finite endpoints and a valid radius, in order. The default gives the
  /// straight-line distance; planners that set caps().lengthBounds override it.
  virtual std::vector<double> solveLengthBounds(const std::vector<PlanRequest>& requests);
  /// @throws GeometryError "<what>: robot radius must be finite and >= 0, got r" (the one
  /// message for a bad radius; planners' own accessors that take a radius use it too).
  void checkRadius(double r) const;

 private:
  // Steps 4 and 5 of the contract for one answer.
  void certify(PlanResult& result, const Vec2& start, double r) const;
  // Step 2's test of one endpoint: finite and discFree, remembered (see EndpointMemo).
  bool endpointFree(const Vec2& p, double r);

  class EndpointMemo;
  const CollisionChecker* checker_;
  std::string what_;
  std::unique_ptr<EndpointMemo> endpoints_;
};

/// The registry of planners. Planners register themselves from their library (see
/// rbso::registerBuiltinPlanners in planning/).
using PlannerRegistry = Registry<Planner, PlannerContext>;
PlannerRegistry& plannerRegistry();

/// Polyline length of a path.
double pathLength(const std::vector<Vec2>& path);

}  // namespace rbso
