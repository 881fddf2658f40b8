#include "rbso/allocation/geodesic_cost_model.hpp"

#include "cost_checks.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/params.hpp"

#include <cmath>
#include <string>

namespace rbso {
namespace {

void checkPoints(const std::vector<Vec2>& points, const char* what) {
  allocation_detail::checkFinitePoints(points, "geodesic cost model", what);
}

}  // namespace

GeodesicCostModel::GeodesicCostModel(const CostModelContext& context) {
  if (context.collision == nullptr) throw Error("geodesic cost model: no collision checker given");
  GeodesicParams params;
  ParamSet set("allocation");
  set.add("circle_segments", params.circleSegments, Interval::closed(8, 1024),
          "segments per circle of the C-space corners of the geodesic costs; more: closer to the optimum");
  set.bind(context.params);
  PlannerContext plannerContext;
  plannerContext.collision = context.collision;
  plannerContext.params = {{"circle_segments", std::to_string(params.circleSegments), {}}};
  planner_ = std::make_unique<GeodesicPlanner>(plannerContext);
  penalty_ = unreachablePenalty(context.collision->world());
}

GeodesicCostModel::~GeodesicCostModel() = default;

CostTable GeodesicCostModel::costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                   double robotRadius) {
  checkPoints(starts, "start");
  checkPoints(goals, "goal");
  if (!std::isfinite(robotRadius) || robotRadius <= 0.0) {
    throw Error("geodesic cost model: robot radius " + std::to_string(robotRadius) + " is not > 0");
  }
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  CostTable table;
  table.costs = CostMatrix(rows, cols);
  const auto matrix = planner_->planRows({starts, goals, robotRadius}, StopCondition{});
  for (int r = 0; r < rows; ++r) {
    const std::vector<PlanResult>& row = matrix[static_cast<std::size_t>(r)];
    for (int c = 0; c < cols; ++c) {
      const PlanResult& result = row[static_cast<std::size_t>(c)];
      table.planningTime += result.planningTime;
      ++table.queries;
      if (result.solved()) {
        table.costs(r, c) = result.length;
      } else {
        ++table.failures;
        const Vec2 end = result.path.empty() ? starts[r] : result.path.back();
        table.costs(r, c) = penalty_ + (goals[c] - end).norm();
      }
    }
  }
  return table;
}

}  // namespace rbso
