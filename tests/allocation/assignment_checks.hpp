#pragma once
// Test helpers for assignment results: validity and the brute-force optimum.

#include "rbso/core/assigner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace rbso {
namespace testutil {

/// Success when `assignment` gives every row a column in range or -1, no column twice, and
/// exactly min(rows, cols) rows a column.
inline ::testing::AssertionResult isValidAssignment(const CostMatrix& costs,
                                                    const std::vector<int>& assignment) {
  if (static_cast<int>(assignment.size()) != costs.rows) {
    return ::testing::AssertionFailure() << "size " << assignment.size() << " for " << costs.rows << " rows";
  }
  std::vector<char> used(costs.cols, 0);
  int assigned = 0;
  for (int r = 0; r < costs.rows; ++r) {
    const int c = assignment[r];
    if (c == -1) continue;
    if (c < 0 || c >= costs.cols) return ::testing::AssertionFailure() << "row " << r << " -> column " << c;
    if (used[c]) return ::testing::AssertionFailure() << "column " << c << " assigned twice";
    used[c] = 1;
    ++assigned;
  }
  if (assigned != std::min(costs.rows, costs.cols)) {
    return ::testing::AssertionFailure()
           << assigned << " rows assigned, expected " << std::min(costs.rows, costs.cols);
  }
  return ::testing::AssertionSuccess();
}

/// The optimal total by enumeration: every injective map from the smaller side into the larger
/// (permutations for a square matrix). Exponential; for n <= 8 only.
inline double bruteForceOptimum(const CostMatrix& costs) {
  const bool transposed = costs.rows > costs.cols;
  const int k = std::min(costs.rows, costs.cols);
  const int l = std::max(costs.rows, costs.cols);
  auto entry = [&](int a, int b) { return transposed ? costs(b, a) : costs(a, b); };
  std::vector<char> used(l, 0);
  double best = std::numeric_limits<double>::infinity();
  auto recurse = [&](auto&& self, int a, double partial) -> void {
    if (a == k) {
      best = std::min(best, partial);
      return;
    }
    for (int b = 0; b < l; ++b) {
      if (used[b]) continue;
      used[b] = 1;
      self(self, a + 1, partial + entry(a, b));
      used[b] = 0;
    }
  };
  recurse(recurse, 0, 0.0);
  return k == 0 ? 0.0 : best;
}

}  // namespace testutil
}  // namespace rbso
