#pragma once
/// @file
/// A greedy nearest-first assignment: a baseline to compare the optimal Hungarian assigner with.

#include "rbso/core/assigner.hpp"

#include <vector>

namespace rbso {

/// Nearest-first assignment: repeatedly takes the cheapest remaining (row, column) pair whose row
/// and column are both still free, until min(rows, cols) pairs are taken (ties: lower row, then
/// lower column). Not optimal: its total can exceed the optimum by an unbounded factor (e.g.
/// [[1, 2], [2, 1e9]] gives 1 + 1e9 instead of 4); use it only as a baseline.
///
/// Complexity: O(rows cols log(rows cols)) time, O(rows cols) memory.
/// @param costs finite entries.
/// @return the column per row, -1 for an unassigned row.
/// @throws Error when an entry is NaN or infinite, or values.size() != rows * cols.
/// Thread safety: pure; safe to call concurrently.
std::vector<int> solveGreedy(const CostMatrix& costs);

/// The `greedy` assigner (see solveGreedy()). Takes no parameters; stateless.
class GreedyAssigner final : public Assigner {
 public:
  GreedyAssigner() = default;
  /// @throws ConfigError for any entry in `context.params` (the assigner has no parameters).
  explicit GreedyAssigner(const AssignerContext& context);

  /// @copydoc solveGreedy
  std::vector<int> assign(const CostMatrix& costs) override { return solveGreedy(costs); }
};

}  // namespace rbso
