#pragma once
/// @file
/// The built-in allocation cost models (docs/algorithm.md §6), selected by the scenario key
/// `allocation.cost`: `path_length` (the default) and `euclidean` (the paper's).
///
/// Both receive the scenario's allocation.* entries without `solver` and `cost` (the engine reads
/// those two to pick the components) in CostModelContext::params. Neither takes parameters, so any
/// remaining entry is refused with a ConfigError.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/cost_model.hpp"
#include "rbso/core/planner.hpp"

#include <vector>

namespace rbso {

/// Cost = length of the path the mission's planner finds from the robot to the goal.
///
/// Every (robot, goal) pair is planned once, row by row (robot 0's goals first, in goal order),
/// with no stop condition of its own (planners carry their own per-query limits). The PlanResult
/// of every pair is kept in CostTable::plans, so the engine drives exactly the path behind the
/// assigned cost and nothing is planned twice.
///
/// A pair whose query ends without an exact solution (approximate, trapped, timeout, invalid
/// start or goal) costs `unreachablePenalty(world) + d`, with d the straight distance from where
/// its path ends (the start when the path is empty) to the goal: finite, above every reachable
/// pair in any sane map, and still ordered by how close the robot would get, so the assigner
/// sends a robot that can reach nothing towards the goal it gets nearest to. Its PlanResult is
/// kept too (the engine decides whether to drive an approximate path).
///
/// Thread safety: not thread-safe (the planner is not); one instance per mission.
class PathLengthCostModel final : public CostModel {
 public:
  /// @param context the mission's planner and collision checker (both required, both must
  /// outlive the model); `params` must be empty (the model takes no parameters).
  /// @throws Error when the planner or the collision checker is missing.
  /// @throws ConfigError for any entry in `context.params`.
  explicit PathLengthCostModel(const CostModelContext& context);

  /// Plans starts.size() x goals.size() queries.
  /// @param starts robot positions, finite.
  /// @param goals goal positions, finite.
  /// @param robotRadius units, finite and > 0.
  /// @return costs (rows = robots, columns = goals), every plan, the number of queries and of
  /// failures, and the wall-clock time spent in the planner (s).
  /// @throws Error for a non-finite point or radius, a radius <= 0, or a planner that reports an
  /// exact solution with a non-finite or negative length.
  CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                  double robotRadius) override;

  /// Plans only the asked pairs (Planner::planPairs, in parallel where the planner can), or, for a
  /// planner that answers a row with one search (PlannerCaps::rowSearch: roadmaps, trees, graphs),
  /// the whole rows of the robots asked (Planner::planRows). Costs as costs() gives them.
  /// @throws as costs(), and Error for a cell outside the matrix.
  CostBatch evaluate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                     const std::vector<MatrixCell>& cells, double robotRadius) override;

  /// The planner's caps().lengthBounds.
  bool refinesBounds() const override;
  /// Planner::lengthBounds of the asked pairs (at most the penalty, which bounds every unsolved
  /// pair's cost). @throws as evaluate(), for the points the cells name.
  std::vector<double> refinedBounds(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                    const std::vector<MatrixCell>& cells, double robotRadius) override;

  /// The penalty of an unreachable pair in this model's world (units).
  double penalty() const { return penalty_; }

 private:
  // The cost of a planned pair (see the class comment); counts a failure.
  double price(const PlanResult& result, const Vec2& start, const Vec2& goal, int& failures) const;
  // The checks of evaluate()'s arguments (of every point, or of only those the cells name: a
  // planner that answers whole rows gets every goal). @throws as evaluate().
  void checkCells(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                  const std::vector<MatrixCell>& cells, double robotRadius,
                  bool onlyTheCellsPoints = false) const;
  // Planner::planRows, checked to answer every start and goal.
  std::vector<std::vector<PlanResult>> planRows(const std::vector<Vec2>& starts,
                                                const std::vector<Vec2>& goals, double robotRadius) const;

  Planner* planner_;
  double penalty_;
};

/// Cost = straight-line distance from the robot to the goal, ignoring obstacles (the paper's
/// implicit choice, kept for comparison). Plans nothing: CostTable::plans stays empty and the
/// engine plans the assigned pairs itself.
///
/// Thread safety: stateless; safe to share.
class EuclideanCostModel final : public CostModel {
 public:
  EuclideanCostModel() = default;
  /// @param context `params` must be empty; the planner and collision checker are not used.
  /// @throws ConfigError for any entry in `context.params`.
  explicit EuclideanCostModel(const CostModelContext& context);

  /// @param starts robot positions, finite.
  /// @param goals goal positions, finite.
  /// @param robotRadius unused (the distance is between centres).
  /// @return costs |goal - start| (units), no plans, zero queries.
  /// @throws Error for a non-finite point.
  CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                  double robotRadius) override;
  /// The distance is the cost: lazy allocation prices nothing.
  bool boundIsExact() const override { return true; }
};

}  // namespace rbso
