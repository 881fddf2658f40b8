#pragma once
/// @file
/// Allocation costs: what it costs robot i to reach goal j. A cost model may plan the paths
/// behind its costs; the engine then drives exactly those paths (nothing is planned twice). Such a
/// plan must be the unchanged answer of a Planner (whose contract checked it free of obstacles)
/// from the robot's position: the engine tests no move of it against obstacles, and refuses a plan
/// that does not start at the robot (the obstacle count would report any other breach).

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

/// One entry of a cost matrix: robot `row`, goal `col`.
struct MatrixCell {
  int row = 0;
  int col = 0;
};

/// The distinct rows of `cells`, ascending.
std::vector<int> rowsOf(const std::vector<MatrixCell>& cells);

/// An entry priced by CostModel::evaluate(), with the plan behind it where the model planned one.
struct PricedEntry {
  int row = 0;
  int col = 0;
  double cost = 0.0;  ///< finite, as CostTable::costs would hold it
  std::optional<PlanResult> plan;
};

/// The answer to CostModel::evaluate().
struct CostBatch {
  std::vector<PricedEntry> entries;  ///< every asked cell, and possibly more (see evaluate())
  int queries = 0;                   ///< planner queries made (entries answered by the planner)
  int failures = 0;                  ///< queries without an exact solution
  double planningTime = 0.0;         ///< s, wall clock
};

/// Computes an iteration's costs for robots at `starts` and the goals: the whole matrix (costs(),
/// what `allocation.evaluation: full` uses), or lower bounds for every pair and exact costs only for
/// the pairs asked (lowerBound() and evaluate(), what the lazy allocator uses).
class CostModel {
 public:
  virtual ~CostModel() = default;
  virtual CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                          double robotRadius) = 0;

  /// An admissible lower bound of the cost of one pair: never above what costs() or evaluate()
  /// would give it. The default, the straight-line distance, holds for every model whose cost is a
  /// path length (no path is shorter than the segment) or the unreachable penalty (far above it).
  /// The lazy allocator may call it from its second thread while no other call runs.
  virtual double lowerBound(const Vec2& start, const Vec2& goal, double /*robotRadius*/) const {
    return (goal - start).norm();
  }
  /// True when lowerBound() is the cost itself, so nothing is ever evaluated (euclidean).
  virtual bool boundIsExact() const { return false; }
  /// True when refinedBounds() is tighter than lowerBound() (a planner with caps().lengthBounds).
  virtual bool refinesBounds() const { return false; }
  /// Admissible bounds of the asked cells, in order: never above what evaluate() would give them,
  /// usually tighter than lowerBound() and far cheaper than evaluate(). The lazy allocator prices a
  /// candidate by it before planning it. The default gives lowerBound(). Each bound must depend on
  /// its cell alone, not on the batch: the lazy allocator computes some ahead, in other batches and
  /// on another thread than evaluate()'s (never two calls at once).
  /// @throws as evaluate().
  virtual std::vector<double> refinedBounds(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                            const std::vector<MatrixCell>& cells, double robotRadius);
  /// Prices the asked cells of the starts x goals matrix. May price more than asked where that is
  /// free (a planner that answers a whole row with one search returns the whole row). The default
  /// calls costs() once per distinct row asked, so any model works lazily, if not cheaply.
  /// @throws as costs().
  virtual CostBatch evaluate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                             const std::vector<MatrixCell>& cells, double robotRadius);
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
