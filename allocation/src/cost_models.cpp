#include "rbso/allocation/cost_models.hpp"

#include "cost_checks.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/params.hpp"

#include <chrono>
#include <cmath>
#include <string>

namespace rbso {
namespace {

void checkPoints(const std::vector<Vec2>& points, const char* what) {
  allocation_detail::checkFinitePoints(points, "cost model", what);
}

}  // namespace

PathLengthCostModel::PathLengthCostModel(const CostModelContext& context)
    : planner_(context.planner), penalty_(0.0) {
  if (planner_ == nullptr) throw Error("path_length cost model: no planner given");
  if (context.collision == nullptr) throw Error("path_length cost model: no collision checker given");
  ParamSet("allocation").bind(context.params);
  penalty_ = unreachablePenalty(context.collision->world());
}

CostTable PathLengthCostModel::costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                     double robotRadius) {
  checkPoints(starts, "start");
  checkPoints(goals, "goal");
  if (!std::isfinite(robotRadius) || robotRadius <= 0.0) {
    throw Error("path_length cost model: robot radius " + std::to_string(robotRadius) + " is not > 0");
  }
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  CostTable table;
  table.costs = CostMatrix(rows, cols);
  table.plans.resize(static_cast<std::size_t>(rows) * cols);
  // One call for the matrix: roadmap and graph planners answer each row with one search, tree and
  // pairs planners compute rows in parallel (Planner::planRows).
  const auto begin = std::chrono::steady_clock::now();
  std::vector<std::vector<PlanResult>> answers =
      planner_->planRows(starts, goals, robotRadius, StopCondition{});
  table.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  if (static_cast<int>(answers.size()) != rows) {
    throw Error("path_length cost model: the planner answered " + std::to_string(answers.size()) + " of " +
                std::to_string(rows) + " starts");
  }
  for (int r = 0; r < rows; ++r) {
    std::vector<PlanResult>& row = answers[static_cast<std::size_t>(r)];
    if (static_cast<int>(row.size()) != cols) {
      throw Error("path_length cost model: the planner answered " + std::to_string(row.size()) + " of " +
                  std::to_string(cols) + " goals");
    }
    for (int c = 0; c < cols; ++c) {
      PlanResult& result = row[static_cast<std::size_t>(c)];
      ++table.queries;
      double cost = 0.0;
      if (result.solved()) {
        if (!std::isfinite(result.length) || result.length < 0.0) {
          throw Error("path_length cost model: the planner reported an exact solution of length " +
                      std::to_string(result.length));
        }
        cost = result.length;
      } else {
        ++table.failures;
        const Vec2 end = result.path.empty() ? starts[r] : result.path.back();
        const double remaining = (goals[c] - end).norm();
        cost = penalty_ + (std::isfinite(remaining) ? remaining : 0.0);
      }
      table.costs(r, c) = cost;
      table.plans[static_cast<std::size_t>(r) * cols + c] = std::move(result);
    }
  }
  return table;
}

EuclideanCostModel::EuclideanCostModel(const CostModelContext& context) {
  ParamSet("allocation").bind(context.params);
}

CostTable EuclideanCostModel::costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                    double /*robotRadius*/) {
  checkPoints(starts, "start");
  checkPoints(goals, "goal");
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  CostTable table;
  table.costs = CostMatrix(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) table.costs(r, c) = (goals[c] - starts[r]).norm();
  }
  return table;
}

}  // namespace rbso
