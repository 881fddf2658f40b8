#pragma once
/// @file
/// Exact lazy allocation (`allocation.evaluation: lazy`, the default with the hungarian solver).
///
/// Every planned cost is at least the cost model's lower bound (the straight-line distance unless the
/// model knows better). Solve the assignment on "exact cost where planned, lower bound elsewhere";
/// if the optimum uses only planned entries it is optimal for the full planned matrix too (any other
/// assignment costs at least its bound-or-exact total, which is at least this one's). Otherwise plan
/// the assigned pairs that are still bounds, all in one batch (CostModel::evaluate, which plans them
/// in parallel or, for planners that answer a row with one search, plans those robots' whole rows),
/// raise them to their planned costs and re-solve warm (DynamicHungarian: costs only rise, so the
/// previous duals stay feasible), until the assignment uses planned entries only. The optimal total
/// equals the full evaluation's; the assignment itself too unless two assignments tie exactly.
///
/// A model whose bounds can be refined (CostModel::refinesBounds: Bug2's length bound, exact where
/// its m-line meets only isolated convex obstacles, at a fraction of a query's price) adds a tier:
/// an assigned entry that is a plain bound is refined first (with its row's next candidates by
/// reduced cost, 16, 32, then 64 at a time), and only a refined assigned entry is planned (with its
/// row's refined candidates, as above). A round refines or plans, never both, so nothing is planned
/// for an assignment that refining would still change. The refined bounds are bounds too, so the
/// optimality argument is the same.
///
/// Refining ahead: the solver runs on one thread, so while it runs a second thread (when the
/// thread budget has one) refines what is likely to be asked: during the cold solve each row's
/// cells nearest by the plain bound, during each re-solve the next batch of the rows just refined
/// or planned (by reduced cost under the duals before the re-solve; rows with smaller batches
/// first, as the likelier to be asked again), until the solver is done. A
/// refine round then takes those bounds and refines only the rest. The rounds ask for the same cells
/// either way and a refined bound depends on its cell alone (CostModel::refinedBounds), so the
/// allocation, its counts included, is the same whatever was computed ahead; only the time differs.
/// On the 1,000-robot scenario the re-solves' share alone (15% of the refined bounds came from
/// ahead) took the run from 27.2-27.5 s to 26.0-26.5 s, and the cold solve's share with the round's
/// candidate selection spread over the threads from 26.0-26.3 s to 25.2-25.5 s. On smaller matrices
/// waking the second thread for each re-solve cost more than it saved (the paper scenario and 100
/// robots ran 2-3% slower, 300 robots the same), hence RefineAhead::Auto.
///
/// Paths are kept for at most 4 pairs per robot (plus a batch in flight): past that budget the paths
/// of pairs not assigned in the current round are dropped, and an assigned pair whose path was
/// dropped is planned once more at the end (deterministic planners return the same path and cost;
/// those queries are counted). Never N^2 paths.
///
/// An evaluated cost below its bound by rounding (a straight path's length can differ from the
/// distance in the last bits) is raised to the bound: the matrix the assigner sees differs from the
/// planned cost by at most that rounding. A cost below its bound by more (relative 1e-9) means the
/// model's bound is not admissible, and is an Error.

#include "rbso/core/allocator.hpp"
#include "rbso/core/cost_model.hpp"

#include <vector>

namespace rbso {

/// How much is refined ahead (see the file comment).
enum class RefineAhead {
  Auto,          ///< WhileSolving for matrices of 250,000 cells or more, else Off (the default)
  Off,           ///< nothing
  WhileSolving,  ///< on a second thread while the solver re-solves, until it is done
  Everything,    ///< each row's whole next batch, waiting for it (deterministic work, for tests)
};

/// See the file comment. The model must outlive the allocator. Not thread-safe.
class LazyAllocator final : public Allocator {
 public:
  explicit LazyAllocator(CostModel& model, RefineAhead ahead = RefineAhead::Auto)
      : model_(model), ahead_(ahead) {}
  /// @throws Error when the cost model does, or leaves an asked cell unpriced (a broken model).
  Allocation allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                      double robotRadius) override;

 private:
  CostModel& model_;
  RefineAhead ahead_;
};

}  // namespace rbso
