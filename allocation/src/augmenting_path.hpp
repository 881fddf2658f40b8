#pragma once
// The shortest-augmenting-path step shared by the cold Hungarian solve (hungarian.cpp) and the
// warm re-solves of DynamicHungarian (private header).
//
// State of a rows <= cols assignment problem on a row-major matrix c: dual potentials u (rows) and v
// (columns) and a partial matching. Invariants (Crouse 2016, section III): every reduced cost
// c_ij - u_i - v_j is >= 0 (up to rounding), it is 0 on matched pairs, and v_j <= 0 with v_j = 0 on
// every column that has never been matched. augment() adds one free row along the cheapest path of
// reduced costs (a Dijkstra search) and keeps the invariants, so after every row is added the
// matching is optimal. Any state that meets the invariants may be augmented: that is what makes warm
// starts exact (Mills-Tettey, Stentz & Dias 2007).

#include "rbso/core/error.hpp"

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace rbso {
namespace detail {

class AugmentingPathSolver {
 public:
  AugmentingPathSolver(int rows, int cols)
      : rows_(rows),
        cols_(cols),
        u(rows, 0.0),
        v(cols, 0.0),
        col4row(rows, -1),
        row4col(cols, -1),
        shortest_(cols),
        path_(cols, -1),
        remaining_(cols),
        rowSeen_(rows),
        colSeen_(cols) {}

  int rows() const { return rows_; }
  int cols() const { return cols_; }

  /// Adds the free row `current` to the matching (row-major costs `c` with `cols` columns).
  /// O(cols * rows visited). @throws Error when no augmenting path exists (cannot happen on finite
  /// costs with rows <= cols).
  void augment(const double* c, int current) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::size_t stride = static_cast<std::size_t>(cols_);
    std::fill(rowSeen_.begin(), rowSeen_.end(), 0);
    std::fill(colSeen_.begin(), colSeen_.end(), 0);
    std::fill(shortest_.begin(), shortest_.end(), kInf);
    for (int j = 0; j < cols_; ++j) remaining_[j] = j;
    int numRemaining = cols_;
    double minVal = 0.0;
    int i = current;
    int sink = -1;
    while (sink < 0) {
      rowSeen_[i] = 1;
      const double* row = c + i * stride;
      const double ui = u[i];
      int index = -1;
      double lowest = kInf;
      for (int it = 0; it < numRemaining; ++it) {
        const int j = remaining_[it];
        const double reduced = minVal + row[j] - ui - v[j];
        if (reduced < shortest_[j]) {
          path_[j] = i;
          shortest_[j] = reduced;
        }
        // Prefer a free column among equals: it ends the search sooner.
        if (shortest_[j] < lowest || (shortest_[j] == lowest && row4col[j] < 0)) {
          lowest = shortest_[j];
          index = it;
        }
      }
      if (index < 0) throw Error("hungarian: internal error (no finite augmenting path)");
      minVal = lowest;
      const int j = remaining_[index];
      colSeen_[j] = 1;
      remaining_[index] = remaining_[--numRemaining];
      if (row4col[j] < 0) {
        sink = j;
      } else {
        i = row4col[j];
      }
    }

    // Dual update: keeps c - u - v >= 0 and tight on the matching and on the path.
    u[current] += minVal;
    for (int r = 0; r < rows_; ++r) {
      if (rowSeen_[r] && r != current) u[r] += minVal - shortest_[col4row[r]];
    }
    for (int j = 0; j < cols_; ++j) {
      if (colSeen_[j]) v[j] -= minVal - shortest_[j];
    }

    // Flip the augmenting path ending at `sink`.
    for (int j = sink;;) {
      const int r = path_[j];
      row4col[j] = r;
      std::swap(col4row[r], j);
      if (r == current) break;
    }
  }

  /// Jonker & Volgenant's column reduction, for a square problem (rows == cols, so column
  /// potentials carry no sign constraint) whose row potentials u are already feasible: v_j = the
  /// least reduced cost in column j, and that row takes column j when it is still free. Cuts the
  /// augmenting-path searches of a cold solve; the result is as optimal.
  void reduceColumns(const double* c) {
    const std::size_t stride = static_cast<std::size_t>(cols_);
    std::vector<int> best(cols_, 0);
    for (int j = 0; j < cols_; ++j) v[j] = c[j] - u[0];
    for (int r = 1; r < rows_; ++r) {  // row by row, for the cache
      const double* row = c + r * stride;
      const double ur = u[r];
      for (int j = 0; j < cols_; ++j) {
        const double reduced = row[j] - ur;
        if (reduced < v[j]) {
          v[j] = reduced;
          best[j] = r;
        }
      }
    }
    for (int j = 0; j < cols_; ++j) {
      if (col4row[best[j]] < 0) {
        col4row[best[j]] = j;
        row4col[j] = best[j];
      }
    }
  }

 private:
  int rows_;
  int cols_;

 public:
  std::vector<double> u, v;
  std::vector<int> col4row, row4col;

 private:
  std::vector<double> shortest_;
  std::vector<int> path_, remaining_;
  std::vector<char> rowSeen_, colSeen_;
};

}  // namespace detail
}  // namespace rbso
