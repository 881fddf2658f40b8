// The registries and the small shared functions of the component interfaces.

#include "rbso/core/assigner.hpp"
#include "rbso/core/cost_model.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/strategy.hpp"

#include <algorithm>
#include <cmath>

namespace rbso {

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::ExactSolution:
      return "exact_solution";
    case PlanStatus::ApproximateSolution:
      return "approximate_solution";
    case PlanStatus::Trapped:
      return "trapped";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
  }
  return "unknown";
}

StopCondition StopCondition::after(double seconds) {
  StopCondition stop;
  if (std::isfinite(seconds) && seconds < 1e9) {
    stop.deadline =
        std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(seconds));
  }
  return stop;
}

double pathLength(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

double assignmentCost(const CostMatrix& costs, const std::vector<int>& assignment) {
  double total = 0.0;
  for (int r = 0; r < costs.rows; ++r) {
    if (assignment[r] >= 0) total += costs(r, assignment[r]);
  }
  return total;
}

std::vector<int> rowsOf(const std::vector<MatrixCell>& cells) {
  std::vector<int> rows;
  rows.reserve(cells.size());
  for (const MatrixCell& cell : cells) rows.push_back(cell.row);
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  return rows;
}

CostBatch CostModel::evaluate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                              const std::vector<MatrixCell>& cells, double robotRadius) {
  CostBatch batch;
  for (int r : rowsOf(cells)) {
    CostTable row = costs({starts.at(static_cast<std::size_t>(r))}, goals, robotRadius);
    batch.queries += row.queries;
    batch.failures += row.failures;
    batch.planningTime += row.planningTime;
    for (int c = 0; c < row.costs.cols; ++c) {
      PricedEntry entry{r, c, row.costs(0, c), std::nullopt};
      if (!row.plans.empty()) entry.plan = std::move(row.plans[static_cast<std::size_t>(c)]);
      batch.entries.push_back(std::move(entry));
    }
  }
  return batch;
}

double unreachablePenalty(const World& world) {
  return 1000.0 * std::hypot(world.bounds.width(), world.bounds.height());
}

PlannerRegistry& plannerRegistry() {
  static PlannerRegistry registry;
  return registry;
}

AssignerRegistry& assignerRegistry() {
  static AssignerRegistry registry;
  return registry;
}

CostModelRegistry& costModelRegistry() {
  static CostModelRegistry registry;
  return registry;
}

StrategyRegistry& strategyRegistry() {
  static StrategyRegistry registry;
  return registry;
}

}  // namespace rbso
