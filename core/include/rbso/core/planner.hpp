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
  double robotRadius = 5.0;  ///< units, > 0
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
};

/// What a planner factory is given.
struct PlannerContext {
  const CollisionChecker* collision = nullptr;  ///< outlives the planner
  ParamEntries params;                          ///< the scenario's planner.* entries (no name)
  std::uint64_t seed = 1;                       ///< for randomised planners
};

/// A path planner for a disc robot. Planners may keep state between queries (multi-query
/// structures, RNG) and are not required to be thread-safe: use one instance per thread.
class Planner {
 public:
  virtual ~Planner() = default;
  Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// Plans one query. Never throws for unreachable or invalid queries: those are statuses.
  virtual PlanResult plan(const PlanRequest& request, const StopCondition& stop) = 0;

  /// Plans from one start to every goal (one row of a cost matrix). The default asks plan() once
  /// per goal; planners that can do better override it (a roadmap or visibility graph answers a
  /// whole row with one graph search; single-query planners may plan the goals in parallel).
  /// Results must not depend on how the row is computed (thread count included).
  /// @param request start and robot radius; its goal is ignored.
  virtual std::vector<PlanResult> planMany(const PlanRequest& request, const std::vector<Vec2>& goals,
                                           const StopCondition& stop) {
    std::vector<PlanResult> results;
    results.reserve(goals.size());
    for (const Vec2& goal : goals) results.push_back(plan({request.start, goal, request.robotRadius}, stop));
    return results;
  }
  /// Plans from every start to every goal (a whole cost matrix): row i is planMany() from starts[i].
  /// The default asks planMany() once per start; planners whose rows are independent override it to
  /// compute rows in parallel. Results must equal the row-by-row answers (thread count included).
  virtual std::vector<std::vector<PlanResult>> planRows(const std::vector<Vec2>& starts,
                                                        const std::vector<Vec2>& goals, double robotRadius,
                                                        const StopCondition& stop) {
    std::vector<std::vector<PlanResult>> rows;
    rows.reserve(starts.size());
    for (const Vec2& start : starts) rows.push_back(planMany({start, start, robotRadius}, goals, stop));
    return rows;
  }
  /// Plans a batch of independent queries, answers in request order. The default asks plan() once
  /// per request; planners whose queries are independent override it to plan them in parallel.
  /// Results must equal plan()'s for each request, whatever the thread count.
  virtual std::vector<PlanResult> planPairs(const std::vector<PlanRequest>& requests,
                                            const StopCondition& stop) {
    std::vector<PlanResult> results;
    results.reserve(requests.size());
    for (const PlanRequest& request : requests) results.push_back(plan(request, stop));
    return results;
  }
  virtual PlannerCaps caps() const = 0;
  /// The planner's parameters with their current values (for listings and results).
  virtual std::vector<ParamInfo> params() const = 0;
};

/// The registry of planners. Planners register themselves from their library (see
/// rbso::registerBuiltinPlanners in planning/).
using PlannerRegistry = Registry<Planner, PlannerContext>;
PlannerRegistry& plannerRegistry();

/// Polyline length of a path.
double pathLength(const std::vector<Vec2>& path);

}  // namespace rbso
