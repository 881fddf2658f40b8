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

void checkRadius(double robotRadius) {
  if (!std::isfinite(robotRadius) || robotRadius <= 0.0) {
    throw Error("path_length cost model: robot radius " + std::to_string(robotRadius) + " is not > 0");
  }
}

}  // namespace

double PathLengthCostModel::price(const PlanResult& result, const Vec2& start, const Vec2& goal,
                                  int& failures) const {
  if (result.solved()) {
    if (!std::isfinite(result.length) || result.length < 0.0) {
      throw Error("path_length cost model: the planner reported an exact solution of length " +
                  std::to_string(result.length));
    }
    return result.length;
  }
  ++failures;
  const Vec2 end = result.path.empty() ? start : result.path.back();
  const double remaining = (goal - end).norm();
  return penalty_ + (std::isfinite(remaining) ? remaining : 0.0);
}

std::vector<std::vector<PlanResult>> PathLengthCostModel::planRows(const std::vector<Vec2>& starts,
                                                                   const std::vector<Vec2>& goals,
                                                                   double robotRadius) const {
  std::vector<std::vector<PlanResult>> answers =
      planner_->planRows({starts, goals, robotRadius}, StopCondition{});
  if (answers.size() != starts.size()) {
    throw Error("path_length cost model: the planner answered " + std::to_string(answers.size()) + " of " +
                std::to_string(starts.size()) + " starts");
  }
  for (const std::vector<PlanResult>& row : answers) {
    if (row.size() != goals.size()) {
      throw Error("path_length cost model: the planner answered " + std::to_string(row.size()) + " of " +
                  std::to_string(goals.size()) + " goals");
    }
  }
  return answers;
}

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
  checkRadius(robotRadius);
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  CostTable table;
  table.costs = CostMatrix(rows, cols);
  table.plans.resize(static_cast<std::size_t>(rows) * cols);
  // One call for the matrix: roadmap and graph planners answer each row with one search, tree and
  // pairs planners compute rows in parallel (Planner::planRows).
  const auto begin = std::chrono::steady_clock::now();
  std::vector<std::vector<PlanResult>> answers = planRows(starts, goals, robotRadius);
  table.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  for (int r = 0; r < rows; ++r) {
    std::vector<PlanResult>& row = answers[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols; ++c) {
      PlanResult& result = row[static_cast<std::size_t>(c)];
      ++table.queries;
      table.costs(r, c) = price(result, starts[r], goals[c], table.failures);
      table.plans[static_cast<std::size_t>(r) * cols + c] = std::move(result);
    }
  }
  return table;
}

void PathLengthCostModel::checkCells(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                     const std::vector<MatrixCell>& cells, double robotRadius,
                                     bool onlyTheCellsPoints) const {
  if (!onlyTheCellsPoints) {
    checkPoints(starts, "start");
    checkPoints(goals, "goal");
  }
  checkRadius(robotRadius);
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  for (const MatrixCell& cell : cells) {
    if (cell.row < 0 || cell.row >= rows || cell.col < 0 || cell.col >= cols) {
      throw Error("path_length cost model: cell (" + std::to_string(cell.row) + ", " +
                  std::to_string(cell.col) + ") is outside the " + std::to_string(rows) + " x " +
                  std::to_string(cols) + " matrix");
    }
    if (onlyTheCellsPoints) {
      if (!starts[cell.row].allFinite())
        throw Error("cost model: start " + std::to_string(cell.row) + " is not finite");
      if (!goals[cell.col].allFinite())
        throw Error("cost model: goal " + std::to_string(cell.col) + " is not finite");
    }
  }
}

bool PathLengthCostModel::refinesBounds() const { return planner_->caps().lengthBounds; }

std::vector<double> PathLengthCostModel::refinedBounds(const std::vector<Vec2>& starts,
                                                       const std::vector<Vec2>& goals,
                                                       const std::vector<MatrixCell>& cells,
                                                       double robotRadius) {
  // Only the cells' points: the lazy allocator refines 32 cells a call ahead of its rounds, and
  // checking all 2,000 points of a 1,000-robot matrix each time cost 4% of those calls.
  checkCells(starts, goals, cells, robotRadius, true);
  std::vector<PlanRequest> requests;
  requests.reserve(cells.size());
  for (const MatrixCell& cell : cells) requests.push_back({starts[cell.row], goals[cell.col], robotRadius});
  std::vector<double> bounds = planner_->lengthBounds(requests);
  for (double& b : bounds) b = std::min(b, penalty_);
  return bounds;
}

CostBatch PathLengthCostModel::evaluate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                        const std::vector<MatrixCell>& cells, double robotRadius) {
  checkCells(starts, goals, cells, robotRadius);
  const int cols = static_cast<int>(goals.size());
  CostBatch batch;
  const auto begin = std::chrono::steady_clock::now();
  if (planner_->caps().rowSearch) {
    // A row costs one search: plan the whole rows of the robots asked (each once, ascending).
    const std::vector<int> rowIds = rowsOf(cells);
    std::vector<Vec2> rowStarts;
    for (int r : rowIds) rowStarts.push_back(starts[r]);
    std::vector<std::vector<PlanResult>> answers = planRows(rowStarts, goals, robotRadius);
    for (std::size_t k = 0; k < rowIds.size(); ++k) {
      const int r = rowIds[k];
      for (int c = 0; c < cols; ++c) {
        PlanResult& result = answers[k][static_cast<std::size_t>(c)];
        ++batch.queries;
        const double cost = price(result, starts[r], goals[c], batch.failures);
        batch.entries.push_back({r, c, cost, std::move(result)});
      }
    }
  } else {
    std::vector<PlanRequest> requests;
    requests.reserve(cells.size());
    for (const MatrixCell& cell : cells) requests.push_back({starts[cell.row], goals[cell.col], robotRadius});
    std::vector<PlanResult> answers = planner_->planPairs(requests, StopCondition{});
    if (answers.size() != cells.size()) {
      throw Error("path_length cost model: the planner answered " + std::to_string(answers.size()) + " of " +
                  std::to_string(cells.size()) + " pairs");
    }
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const MatrixCell& cell = cells[k];
      ++batch.queries;
      const double cost = price(answers[k], starts[cell.row], goals[cell.col], batch.failures);
      batch.entries.push_back({cell.row, cell.col, cost, std::move(answers[k])});
    }
  }
  batch.planningTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return batch;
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
