#pragma once
/// @file
/// Optimal linear assignment (ST-SR-IA allocation, paper section 3.3, eq. 4-5) by the Hungarian
/// method in its shortest-augmenting-path form.
///
/// References: H. W. Kuhn, "The Hungarian method for the assignment problem", Naval Research
/// Logistics Quarterly 2 (1955); J. Munkres, "Algorithms for the assignment and transportation
/// problems", J. SIAM 5 (1957); R. Jonker and A. Volgenant, "A shortest augmenting path algorithm
/// for dense and sparse linear assignment problems", Computing 38 (1987); D. F. Crouse, "On
/// implementing 2D rectangular assignment algorithms", IEEE Trans. Aerospace and Electronic
/// Systems 52(4) (2016), whose rectangular formulation this follows.
///
/// Complexity: O(k^2 l) time and O(k l) extra memory for a k x l problem with k = min(rows, cols),
/// l = max(rows, cols); O(n^3) for a square n x n matrix.

#include "rbso/core/assigner.hpp"

#include <vector>

namespace rbso {

/// Minimum-cost assignment of `costs` (rows = robots, columns = goals).
///
/// For rows <= cols every row gets a distinct column; for rows > cols the matrix is solved
/// transposed, every column gets a distinct row and the other rows get -1. The result minimises
/// the sum of the chosen entries (up to floating-point rounding: the error is of the order of
/// 1e-16 times the magnitude of the entries involved). Any finite values are accepted, negative
/// or huge ones included (rows are reduced by their minimum and matrices beyond 1e90 in magnitude
/// are scaled by a power of two first, so no intermediate overflows). Ties are broken
/// deterministically: the same matrix always gives the same assignment.
///
/// @param costs finite entries.
/// @return the column per row, -1 for an unassigned row; empty for a matrix without rows.
/// @throws Error when an entry is NaN or infinite, or values.size() != rows * cols.
/// Thread safety: pure; safe to call concurrently.
std::vector<int> solveHungarian(const CostMatrix& costs);

/// The Hungarian method as the `hungarian` assigner (see solveHungarian()). Takes no
/// parameters. Stateless, so one instance may be shared between threads.
class HungarianAssigner final : public Assigner {
 public:
  HungarianAssigner() = default;
  /// @throws ConfigError for any entry in `context.params` (the assigner has no parameters).
  explicit HungarianAssigner(const AssignerContext& context);

  /// @copydoc solveHungarian
  std::vector<int> assign(const CostMatrix& costs) override { return solveHungarian(costs); }
};

}  // namespace rbso
