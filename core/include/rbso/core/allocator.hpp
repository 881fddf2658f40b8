#pragma once
/// @file
/// Allocation as the mission engine sees it: robots at `starts`, one goal per column; the allocator
/// prices what it needs through the cost model and returns the optimal (for its assigner) goal per
/// robot with the plan behind each assigned cost. Two strategies (scenario key
/// `allocation.evaluation`): `full` prices every pair, then assigns (FullAllocator, below); `lazy`
/// prices only the pairs an optimal assignment on lower bounds keeps using (rbso::LazyAllocator in
/// allocation/), with the same optimal total.

#include "rbso/core/assigner.hpp"
#include "rbso/core/cost_model.hpp"

#include <optional>
#include <vector>

namespace rbso {

/// The outcome of one allocation.
struct Allocation {
  std::vector<int> assignment;                   ///< goal per robot, -1: none
  std::vector<std::optional<PlanResult>> plans;  ///< per robot: the plan behind its assigned cost, if planned
  CostMatrix costs;                              ///< the matrix the assigner saw last
  /// rows * cols, row-major: 1 where costs holds the model's cost, 0 where it holds the model's
  /// lower bound (lazy allocation only). Every assigned entry is exact.
  std::vector<char> exact;
  int queries = 0;              ///< planner queries (entries priced by the planner)
  int bounds = 0;               ///< entries priced by CostModel::refinedBounds (lazy allocation)
  double boundTime = 0.0;       ///< s, wall clock in CostModel::refinedBounds
  int failures = 0;             ///< queries without an exact solution
  double planningTime = 0.0;    ///< s
  int rounds = 0;               ///< assignment solves (1 for full evaluation)
  double assignmentTime = 0.0;  ///< s, in the assigner (all rounds)
};

/// Assigns goals to robots (see the file comment). Not thread-safe; one per mission.
class Allocator {
 public:
  virtual ~Allocator() = default;
  Allocator() = default;
  Allocator(const Allocator&) = delete;
  Allocator& operator=(const Allocator&) = delete;
  /// @param starts robot positions; @param goals one per column; @param robotRadius units, > 0.
  /// @throws Error when the cost model or assigner does (bad points, broken contracts).
  virtual Allocation allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                              double robotRadius) = 0;
};

/// `allocation.evaluation: full`: CostModel::costs() for the whole matrix, then the assigner on it;
/// paths kept only for the assigned pairs. Works with any assigner. The references must outlive it.
class FullAllocator final : public Allocator {
 public:
  FullAllocator(CostModel& model, Assigner& assigner) : model_(model), assigner_(assigner) {}
  Allocation allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                      double robotRadius) override;

 private:
  CostModel& model_;
  Assigner& assigner_;
};

}  // namespace rbso
