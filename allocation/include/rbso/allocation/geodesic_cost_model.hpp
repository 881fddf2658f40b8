#pragma once
/// @file
/// The `geodesic` allocation cost model (docs/algorithm.md §6): cost = exact shortest-path length among the
/// obstacles inflated by the robot radius, from the model's own GeodesicPlanner (visibility graph;
/// see rbso/planning/geodesic_planner.hpp). "Optimal lengths, any planner for execution": the model
/// plans nothing for the engine (CostTable::plans stays empty), so the engine plans the assigned
/// pairs with the mission's planner, whichever it is.

#include "rbso/core/cost_model.hpp"
#include "rbso/planning/geodesic_planner.hpp"

#include <memory>
#include <vector>

namespace rbso {

/// Cost = geodesic length from the robot to the goal (see the file comment).
///
/// Parameters (scenario section `allocation`, besides `solver` and `cost`): `circle_segments`
/// (integer in [8, 1024], default 128), the segments per circle of the C-space corner polygons of
/// the internal planner; more: costs closer to the true optimum, a larger graph.
///
/// The internal planner keeps its visibility graph for the whole mission (one per robot radius) and
/// answers each row with one search (GeodesicPlanner::planRows). A pair without an exact solution
/// (goal not connected to the robot, invalid start or goal) costs `unreachablePenalty(world) + d`,
/// d the straight distance from where its approximate path ends (the start when nothing was
/// planned) to the goal, as in the `path_length` model: finite, above every reachable pair, and
/// still ordered by how close the robot gets.
///
/// Thread safety: not thread-safe (the internal planner caches); one instance per mission.
class GeodesicCostModel final : public CostModel {
 public:
  /// @param context the collision checker (required, must outlive the model) and the model's
  ///        allocation.* entries; the mission's planner is not used.
  /// @throws Error when the collision checker is missing.
  /// @throws ConfigError for an unknown key (listing the known ones) or a bad value.
  explicit GeodesicCostModel(const CostModelContext& context);
  ~GeodesicCostModel() override;

  /// Computes starts.size() x goals.size() geodesic lengths, one graph search per robot.
  /// @param starts robot positions, finite.
  /// @param goals goal positions, finite.
  /// @param robotRadius units, finite and > 0.
  /// @return costs (rows = robots, columns = goals), no plans, queries = rows * cols, the failures
  ///         (pairs without an exact solution) and the wall-clock time in the planner (s).
  /// @throws Error for a non-finite point or radius, or a radius <= 0.
  CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                  double robotRadius) override;

  /// The penalty of an unreachable pair in this model's world (units).
  double penalty() const { return penalty_; }
  /// The internal planner (for its graph statistics).
  GeodesicPlanner& planner() { return *planner_; }

 private:
  std::unique_ptr<GeodesicPlanner> planner_;
  double penalty_ = 0.0;
};

}  // namespace rbso
