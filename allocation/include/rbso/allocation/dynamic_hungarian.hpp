#pragma once
/// @file
/// An optimal assignment that is kept optimal while entries of its matrix rise: the Dynamic
/// Hungarian algorithm (G. A. Mills-Tettey, A. Stentz and M. B. Dias, "The Dynamic Hungarian
/// Algorithm for the Assignment Problem with Changing Costs", CMU-RI-TR-07-27, 2007), on the
/// shortest-augmenting-path solver of rbso::solveHungarian.
///
/// Why it is exact: the solver keeps dual potentials u, v with c_ij - u_i - v_j >= 0 everywhere and
/// = 0 on the matching. Raising an entry keeps every reduced cost >= 0, so the duals stay feasible;
/// only a matched pair whose entry rose loses its tightness. Such rows are unmatched and added back
/// by one augmenting-path search each, which restores an optimal matching for the new matrix. A
/// rectangular matrix is padded to a square one with zero columns or rows (a dummy partner = "not
/// assigned"), so that no column potential has a sign constraint to violate when a row is unmatched.
///
/// Used by the lazy allocator (rbso/allocation/lazy_allocator.hpp): solve on lower bounds, raise the
/// entries that get planned, re-solve.
///
/// Complexity: the cold solve as solveHungarian on the n x n padded matrix (n = max(rows, cols)),
/// O(n^3) at worst; each re-solve O(k n^2) at worst for k unmatched rows, usually far less because
/// the duals are already nearly optimal.

#include "rbso/core/assigner.hpp"

#include <memory>
#include <vector>

namespace rbso {

/// One raised entry.
struct CostRaise {
  int row = 0;
  int col = 0;
  double cost = 0.0;  ///< the new value, finite and >= the old one
};

/// An optimal assignment kept up to date while costs rise (see the file comment).
/// Not thread-safe; one instance per allocation.
class DynamicHungarian {
 public:
  /// Solves `costs` from scratch.
  /// @param costs finite entries of magnitude <= 1e300 (no rescaling happens across re-solves).
  /// @throws Error for a non-finite or out-of-range entry or a malformed matrix.
  explicit DynamicHungarian(CostMatrix costs);
  ~DynamicHungarian();
  DynamicHungarian(const DynamicHungarian&) = delete;
  DynamicHungarian& operator=(const DynamicHungarian&) = delete;

  /// Column per row, -1 for an unassigned row (rows > cols), as solveHungarian() returns.
  std::vector<int> assignment() const;
  /// The current matrix (rows x cols, without the padding).
  const CostMatrix& costs() const { return costs_; }
  /// Moves the current matrix out and leaves an empty 0 x 0 problem (for a caller that is done).
  CostMatrix takeCosts();

  /// Raises entries and re-solves from the previous duals; the assignment is then optimal for the
  /// raised matrix. An update to the same value is a no-op.
  /// @throws Error when an update lowers an entry, is out of range or not finite; the state is
  /// unchanged then.
  void raise(const std::vector<CostRaise>& updates);

  /// The reduced cost c - u - v of an entry under the current duals: >= 0 (up to rounding), 0 on the
  /// assignment; small values mark the entries a rise elsewhere would bring into the assignment.
  double reducedCost(int row, int col) const;
  /// reducedCost(row, c) for every column c < cols(), into `out` (resized).
  void reducedCosts(int row, std::vector<double>& out) const;

  /// The duals u (one per row) and v (one per column, without the padding), into the vectors
  /// (resized): reducedCost(r, c) = costs()(r, c) - u[r] - v[c]. A copy, for a reader on another
  /// thread while raise() runs.
  void duals(std::vector<double>& u, std::vector<double>& v) const;

  /// Augmenting-path searches run so far (the cold solve's included): a measure of the work.
  long long augmentations() const { return augmentations_; }

 private:
  struct State;
  CostMatrix costs_;
  std::unique_ptr<State> state_;
  long long augmentations_ = 0;
};

}  // namespace rbso
