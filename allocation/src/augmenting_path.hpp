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
        tieRank_(cols),
        rankHolder_(cols) {
    scanned_.reserve(static_cast<std::size_t>(cols));
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }

  /// Adds the free row `current` to the matching (row-major costs `c` with `cols` columns).
  /// O(cols * rows visited). @throws Error when no augmenting path exists (cannot happen on finite
  /// costs with rows <= cols).
  void augment(const double* c, int current) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::size_t stride = static_cast<std::size_t>(cols_);
    scanned_.clear();
    std::fill(shortest_.begin(), shortest_.end(), kInf);
    for (int j = 0; j < cols_; ++j) remaining_[j] = tieRank_[j] = rankHolder_[j] = j;
    int numRemaining = cols_;
    double minVal = 0.0;
    int i = current;
    int sink = -1;
    while (sink < 0) {
      const double* row = c + i * stride;
      const double ui = u[i];
      int index = -1;
      double lowest = kInf;
      for (int it = 0; it < numRemaining; ++it) {
        const int j = remaining_[it];
        const double reduced = minVal + row[j] - ui - v[j];
        double shortest = shortest_[j];
        if (reduced < shortest) {
          path_[j] = i;
          shortest_[j] = shortest = reduced;
        }
        if (shortest <= lowest) {
          if (shortest < lowest) {
            lowest = shortest;
            index = it;
          } else if (preferOnTie(j, remaining_[index])) {
            index = it;
          }
        }
      }
      if (index < 0) throw Error("hungarian: internal error (no finite augmenting path)");
      minVal = lowest;
      const int j = remaining_[index];
      scanned_.push_back(j);
      retire(j, index, --numRemaining);
      if (row4col[j] < 0) {
        sink = j;
      } else {
        i = row4col[j];
      }
    }

    // Dual update: keeps c - u - v >= 0 and tight on the matching and on the path. The rows the
    // search visited are `current` and the rows matched to the scanned columns before the sink.
    u[current] += minVal;
    for (const int j : scanned_) {
      const double gain = minVal - shortest_[j];
      if (j != sink) u[row4col[j]] += gain;
      v[j] -= gain;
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
  // Among columns of equal shortest-path cost: a free column (it ends the search sooner), the
  // latest-ranked one among free columns and the earliest-ranked one among matched ones. The ranks
  // are the order a swap-with-last removal from the list of remaining columns leaves (the order
  // this search used to scan them in, as scipy's does). Ranking by that order while the list itself
  // stays sorted by column (each step then reads the row front to back: 11% faster at n = 1000)
  // makes the same choices, so the assignments among exact ties are the ones the solver always made.
  bool preferOnTie(int j, int chosen) const {
    const bool free = row4col[j] < 0;
    const bool chosenFree = row4col[chosen] < 0;
    if (free != chosenFree) return free;
    return free ? tieRank_[j] > tieRank_[chosen] : tieRank_[j] < tieRank_[chosen];
  }

  // Removes column j, at `index` of the sorted list, whose last live rank is `last`.
  void retire(int j, int index, int last) {
    const int moved = rankHolder_[last];
    tieRank_[moved] = tieRank_[j];
    rankHolder_[tieRank_[j]] = moved;
    std::copy(remaining_.begin() + index + 1, remaining_.begin() + last + 1, remaining_.begin() + index);
  }

  std::vector<double> shortest_;
  std::vector<int> path_, remaining_;
  std::vector<int> tieRank_, rankHolder_;  // a column's rank; the column holding a rank
  std::vector<int> scanned_;               // columns in the order the search took them; the last is the sink
};

}  // namespace detail
}  // namespace rbso
