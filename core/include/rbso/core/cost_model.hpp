#pragma once
/// @file
/// Allocation costs: what it costs robot i to reach goal j. A cost model may plan the paths
/// behind its costs; the engine then drives exactly those paths (nothing is planned twice).

#include "rbso/core/assigner.hpp"
#include "rbso/core/planner.hpp"

#include <optional>
#include <vector>

namespace rbso {

/// The costs of one iteration, with the plan behind every entry where the model planned one.
struct CostTable {
  CostMatrix costs;                              ///< finite; unreachable pairs carry `penalty`
  std::vector<std::optional<PlanResult>> plans;  ///< rows * cols, empty when the model plans nothing
  int queries = 0;                               ///< planner queries made
  int failures = 0;                              ///< queries without an exact solution
  double planningTime = 0.0;                     ///< s, summed over queries
  const PlanResult* plan(int r, int c) const {
    if (plans.empty()) return nullptr;
    const auto& p = plans[static_cast<std::size_t>(r) * costs.cols + c];
    return p ? &*p : nullptr;
  }
};

/// Computes an iteration's cost table for robots at `starts` and the goals.
class CostModel {
 public:
  virtual ~CostModel() = default;
  virtual CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                          double robotRadius) = 0;
};

struct CostModelContext {
  Planner* planner = nullptr;                   ///< the mission's planner (outlives the model)
  const CollisionChecker* collision = nullptr;  ///< outlives the model
  ParamEntries params;
};

using CostModelRegistry = Registry<CostModel, CostModelContext>;
CostModelRegistry& costModelRegistry();

/// The finite cost given to unreachable pairs: large against any path in `world` (1000 x the
/// bounds' diagonal), never inf or NaN, so solvers stay exact.
double unreachablePenalty(const World& world);

}  // namespace rbso
