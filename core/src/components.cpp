// The registries and the small shared functions of the component interfaces.

#include "rbso/core/assigner.hpp"
#include "rbso/core/cost_model.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/strategy.hpp"

#include <algorithm>
#include <cmath>

namespace rbso {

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

std::vector<double> CostModel::refinedBounds(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                             const std::vector<MatrixCell>& cells, double robotRadius) {
  std::vector<double> out;
  out.reserve(cells.size());
  for (const MatrixCell& c : cells) {
    out.push_back(lowerBound(starts.at(static_cast<std::size_t>(c.row)),
                             goals.at(static_cast<std::size_t>(c.col)), robotRadius));
  }
  return out;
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
