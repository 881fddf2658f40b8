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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define RBSO_AVX2_CLONES 1  // relax() and leastLabelled() also in AVX2, picked at run time
#endif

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
        label_(cols),
        settled_(cols),
        step_(cols, 0),
        remaining_(cols),
        listLabel_(cols),
        listV_(cols),
        tieRank_(cols),
        rankHolder_(cols),
        blockLeast_(static_cast<std::size_t>(cols / kBlock * 4)) {
    setWideVectors(true);
    scanned_.reserve(static_cast<std::size_t>(cols));
    scannedV_.reserve(static_cast<std::size_t>(cols));
    visitedRow_.reserve(static_cast<std::size_t>(cols) + 1);
    visitedDistance_.reserve(static_cast<std::size_t>(cols) + 1);
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  /// Whether the AVX2 clones run (where the processor has AVX2). Tests turn them off to compare
  /// them with the baseline code; both make the same choices.
  bool wideVectors() const { return avx2_; }
  void setWideVectors(bool on) {
#if defined(RBSO_AVX2_CLONES)
    avx2_ = on && __builtin_cpu_supports("avx2");
#else
    (void)on;
#endif
  }

  /// Adds the free row `current` to the matching (row-major costs `c` with `cols` columns).
  /// O(cols * rows visited). @throws Error when no augmenting path exists (cannot happen on finite
  /// costs with rows <= cols).
  void augment(const double* c, int current) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    scanned_.clear();
    scannedV_.clear();
    visitedRow_.assign(1, current);
    visitedDistance_.assign(1, 0.0);
    for (int j = 0; j < cols_; ++j) tieRank_[j] = rankHolder_[j] = remaining_[j] = j;
    double minVal = 0.0;
    int sink = -1;
    try {
      if (cols_ >= kContiguousFrom) {
        std::fill(label_.begin(), label_.end(), kInf);
        sink = search<true>(c, current, cols_, minVal);
      } else {
        // Every column listed, unlabelled (a list search writes label_ only as it settles).
        std::fill(listLabel_.begin(), listLabel_.end(), kInf);
        std::copy(v.begin(), v.end(), listV_.begin());
        sink = search<false>(c, current, cols_, minVal);
      }
    } catch (...) {
      for (std::size_t k = 0; k < scanned_.size(); ++k) v[scanned_[k]] = scannedV_[k];  // as before
      throw;
    }

    // The augmenting path ending at `sink`, before the duals change (its rows are found from them).
    path_.clear();
    for (int j = sink;;) {
      const int r = labelSource(c, j);
      path_.emplace_back(j, r);
      if (r == current) break;
      j = col4row[r];
    }

    // Dual update: keeps c - u - v >= 0 and tight on the matching and on the path. The rows the
    // search visited are `current` and the rows matched to the scanned columns before the sink.
    u[current] += minVal;
    for (std::size_t k = 0; k < scanned_.size(); ++k) {
      const int j = scanned_[k];
      const double gain = minVal - settled_[j];
      if (j != sink) u[row4col[j]] += gain;
      v[j] = scannedV_[k] - gain;
    }

    // Flip it.
    for (const auto& [j, r] : path_) {
      row4col[j] = r;
      col4row[r] = j;
    }
  }

  // The row the settled column j's label came from: the first row the search reached whose entry
  // gives that label, recomputed with the arithmetic of the scans and the duals they used (the
  // scans keep no row per column: one store per column fewer in every step, for a walk over the
  // rows reached, a few times per search).
  int labelSource(const double* c, int j) const {
    const std::size_t stride = static_cast<std::size_t>(cols_);
    const int step = step_[j];
    const double vj = scannedV_[static_cast<std::size_t>(step)];
    for (int k = 0; k <= step; ++k) {
      const int r = visitedRow_[static_cast<std::size_t>(k)];
      if (visitedDistance_[static_cast<std::size_t>(k)] + c[r * stride + j] - u[r] - vj == settled_[j])
        return r;
    }
    throw Error("hungarian: internal error (a label without a source)");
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
  // From this many columns on, a search step scans every column two at a time (relax()) instead
  // of the list of remaining ones (relaxRemaining()). Measured on uniform matrices, cold, when the
  // list scan was a scalar loop: the contiguous scan is 1.7x slower at 50 and 100 columns, 1.2x
  // faster at 120, 1.4-1.6x at 150-300, 1.2-1.4x at 1,000. Both make the same choices.
  static constexpr int kContiguousFrom = 128;
  // Columns (or list positions) per block of blockLeast_: four AVX2 vectors.
  static constexpr int kBlock = 16;

  int rows_;
  int cols_;
  bool avx2_ = false;  // the processor runs AVX2: relax() and leastLabelled() four columns at a time

 public:
  std::vector<double> u, v;
  std::vector<int> col4row, row4col;

 private:
  // The Dijkstra search, from row i with numRemaining columns unsettled, to the nearest free
  // column (returned; its distance in minVal), settling columns in scanned_. One loop per scan, so
  // each stays tight. A contiguous search whose settled columns outnumber a third of all goes on
  // with the list of the others (the list scan costs more per column visited: it loads the row's
  // entries by index).
  template <bool kContiguous>
  int search(const double* c, int i, int numRemaining, double& minVal) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::size_t stride = static_cast<std::size_t>(cols_);
    for (;;) {
      const double* row = c + i * stride;
      double lowest;
      int j;
      if constexpr (kContiguous) {
        lowest = relax(row, u[i], minVal);
        j = leastLabelled(lowest);
      } else {
        const int at = relaxRemaining(row, u[i], minVal, numRemaining, lowest);
        j = at < 0 ? -1 : remaining_[at];
        if (at >= 0) {
          // Back to the column's own entries for what follows, and out of the list (swap with the
          // last: the choices do not depend on the list's order, only on the ranks).
          label_[j] = listLabel_[at];
          const int last = numRemaining - 1;
          remaining_[at] = remaining_[last];
          listLabel_[at] = listLabel_[last];
          listV_[at] = listV_[last];
        }
      }
      if (j < 0) throw Error("hungarian: internal error (no finite augmenting path)");
      minVal = lowest;
      // Settle j: its label is final. For relax(), an infinite label and v_j = -inf keep it out of
      // the scans (every reduced cost of the column is then +inf) until augment() restores v_j.
      settled_[j] = label_[j];
      label_[j] = kInf;
      step_[j] = static_cast<int>(scanned_.size());
      scanned_.push_back(j);
      scannedV_.push_back(v[j]);
      v[j] = -kInf;
      const int moved = rankHolder_[--numRemaining];  // the swap-with-last removal of the ranks
      tieRank_[moved] = tieRank_[j];
      rankHolder_[tieRank_[j]] = moved;
      if (row4col[j] < 0) return j;
      i = row4col[j];
      visitedRow_.push_back(i);
      visitedDistance_.push_back(minVal);
      if constexpr (kContiguous) {
        if (3 * numRemaining < 2 * cols_) {
          int k = 0;
          for (int col = 0; col < cols_; ++col) {
            if (v[col] != -kInf) remaining_[k++] = col;  // settled columns carry v = -inf
          }
          startList(numRemaining);
          return search<false>(c, i, numRemaining, minVal);
        }
      }
    }
  }

  // One Dijkstra step from row i (`row`, potential ui) reached at distance minVal: every column's
  // label becomes min(label, minVal + c_ij - u_i - v_j); returns the least label. All columns are scanned,
  // settled ones too (their labels stay +inf, see augment): a contiguous pass the processor runs two columns
  // at a time, with the same arithmetic as visiting a list of the remaining columns one by one (which scipy
  // does, and this did). The AVX2 clones do the same operations on each column, in the same order, so they
  // make the same choices bit for bit; only the width differs.
  double relax(const double* row, double ui, double minVal) {
#if defined(RBSO_AVX2_CLONES)
    if (avx2_) return relaxAvx2(row, ui, minVal);
#endif
    double* label = label_.data();
    const double* vv = v.data();
    double lowest = std::numeric_limits<double>::infinity();
    int j = 0;
#if defined(__SSE2__)
    const __m128d vMin = _mm_set1_pd(minVal), vU = _mm_set1_pd(ui);
    auto step = [&](int k) {
      const __m128d reduced =
          _mm_sub_pd(_mm_sub_pd(_mm_add_pd(vMin, _mm_loadu_pd(row + k)), vU), _mm_loadu_pd(vv + k));
      // minpd returns its second operand unless the first is less: the label falls only when lower.
      const __m128d now = _mm_min_pd(reduced, _mm_loadu_pd(label + k));
      _mm_storeu_pd(label + k, now);
      return now;
    };
    __m128d least = _mm_set1_pd(lowest);
    for (; j + 2 <= cols_; j += 2) least = _mm_min_pd(least, step(j));
    double lanes[2];
    _mm_storeu_pd(lanes, least);
    lowest = std::min(lanes[0], lanes[1]);
#endif
    return relaxFrom(j, row, ui, minVal, lowest);
  }

  // relax()'s scalar steps, from column j to the end; returns the least of `lowest` and their labels.
  double relaxFrom(int j, const double* row, double ui, double minVal, double lowest) {
    for (; j < cols_; ++j) {
      const double reduced = minVal + row[j] - ui - v[j];
      if (reduced < label_[j]) label_[j] = reduced;
      lowest = std::min(lowest, label_[j]);
    }
    return lowest;
  }

#if defined(RBSO_AVX2_CLONES)
  __attribute__((target("avx2"))) double relaxAvx2(const double* row, double ui, double minVal) {
    double* label = label_.data();
    const double* vv = v.data();
    const __m256d vMin = _mm256_set1_pd(minVal), vU = _mm256_set1_pd(ui);
    __m256d least = _mm256_set1_pd(std::numeric_limits<double>::infinity());
    double* blocks = blockLeast_.data();
    int j = 0;
    for (; j + kBlock <= cols_; j += kBlock) {
      const __m256d block = _mm256_min_pd(
          _mm256_min_pd(relaxFour(_mm256_loadu_pd(row + j), vv + j, label + j, vMin, vU),
                        relaxFour(_mm256_loadu_pd(row + j + 4), vv + j + 4, label + j + 4, vMin, vU)),
          _mm256_min_pd(relaxFour(_mm256_loadu_pd(row + j + 8), vv + j + 8, label + j + 8, vMin, vU),
                        relaxFour(_mm256_loadu_pd(row + j + 12), vv + j + 12, label + j + 12, vMin, vU)));
      _mm256_storeu_pd(blocks + j / 4, block);
      least = _mm256_min_pd(least, block);
    }
    for (; j + 4 <= cols_; j += 4) {
      least = _mm256_min_pd(least, relaxFour(_mm256_loadu_pd(row + j), vv + j, label + j, vMin, vU));
    }
    double lanes[4];
    _mm256_storeu_pd(lanes, least);
    double lowest = std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3]));
    return relaxFrom(j, row, ui, minVal, lowest);
  }

  // The row's entries of list positions it to it + 3: four loads rather than a gather instruction
  // (faster on the AMD Zen measured).
  __attribute__((target("avx2"))) static __m256d listedEntries(const double* row, const int* listed, int it) {
    return _mm256_set_pd(row[listed[it + 3]], row[listed[it + 2]], row[listed[it + 1]], row[listed[it]]);
  }

  // Four columns' step of both scans: label = min(label, minVal + entry - u_i - v_j), in the scalar
  // steps' order of operations (vminpd keeps the label unless the new value is less); returns the
  // new labels.
  __attribute__((target("avx2"))) static __m256d relaxFour(__m256d entries, const double* vv, double* label,
                                                           __m256d vMin, __m256d vU) {
    const __m256d reduced =
        _mm256_sub_pd(_mm256_sub_pd(_mm256_add_pd(vMin, entries), vU), _mm256_loadu_pd(vv));
    const __m256d now = _mm256_min_pd(reduced, _mm256_loadu_pd(label));
    _mm256_storeu_pd(label, now);
    return now;
  }

  // Right after relaxAvx2() only: it left the blocks' least labels in blockLeast_.
  __attribute__((target("avx2"))) int leastLabelledAvx2(double lowest) const {
    const double* label = label_.data();
    int chosen = -1;
    const int end = leastInBlocks(lowest, cols_, [&](int j) {
      if (label[j] == lowest) consider(j, chosen);
    });
    for (int j = end; j < cols_; ++j) {
      if (label[j] == lowest) consider(j, chosen);
    }
    return chosen;
  }

  // The scans' blocks of kBlock columns (or list positions), each with the least label of each of
  // its four lanes (lane l: positions l, l + 4, l + 8, l + 12 of the block), written by the AVX2
  // relaxations. A search step then compares a quarter as many values to find the least label's
  // positions: visit(p) for every position p < the returned end in a lane whose least is `lowest`
  // (a superset of the positions labelled `lowest`); the caller checks the rest itself.
  template <typename Visit>
  __attribute__((target("avx2"))) int leastInBlocks(double lowest, int count, const Visit& visit) const {
    const double* blocks = blockLeast_.data();
    const __m256d target = _mm256_set1_pd(lowest);
    const int end = count / kBlock * kBlock;
    int b = 0;
    for (; b + 2 * kBlock <= end; b += 2 * kBlock) {  // two blocks a step: one branch per 32 positions
      const int mask =
          _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(blocks + b / 4), target, _CMP_EQ_OQ)) |
          _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(blocks + b / 4 + 4), target, _CMP_EQ_OQ)) << 4;
      for (int bits = mask; bits != 0; bits &= bits - 1) {
        const int lane = __builtin_ctz(bits);
        const int first = b + (lane & 4) * 4 + (lane & 3);
        for (int k = 0; k < kBlock; k += 4) visit(first + k);
      }
    }
    for (; b < end; b += kBlock) {
      const int mask = _mm256_movemask_pd(_mm256_cmp_pd(_mm256_loadu_pd(blocks + b / 4), target, _CMP_EQ_OQ));
      for (int bits = mask; bits != 0; bits &= bits - 1) {
        const int first = b + __builtin_ctz(bits);
        for (int k = 0; k < kBlock; k += 4) visit(first + k);
      }
    }
    return end;
  }
#endif

  // The list of the `count` unsettled columns in remaining_, with each one's label and v
  // beside it, so that a list scan reads them in order and loads only the row's entries by index.
  void startList(int count) {
    for (int it = 0; it < count; ++it) {
      const int j = remaining_[it];
      listLabel_[it] = label_[j];
      listV_[it] = v[j];
    }
  }

  // relax() for small problems and for searches that settled a third of the columns, where
  // scanning settled columns costs more than it saves: visits the `count` listed columns and
  // returns the list position of the column to settle (as leastLabelled() chooses), its label in
  // `lowest`; -1 when no label is finite. The same arithmetic per column as relax(), so the same
  // labels; the AVX2 clone does the same operations four columns at a time.
  int relaxRemaining(const double* row, double ui, double minVal, int count, double& lowest) {
#if defined(RBSO_AVX2_CLONES)
    if (avx2_) return relaxRemainingAvx2(row, ui, minVal, count, lowest);
#endif
    lowest = relaxListFrom(0, count, row, ui, minVal, std::numeric_limits<double>::infinity());
    return leastListed(lowest, count);
  }

  // relaxRemaining()'s scalar steps, list positions `first` to `count`; returns the least of
  // `lowest` and their labels.
  double relaxListFrom(int first, int count, const double* row, double ui, double minVal, double lowest) {
    for (int it = first; it < count; ++it) {
      const double reduced = minVal + row[remaining_[it]] - ui - listV_[it];
      if (reduced < listLabel_[it]) listLabel_[it] = reduced;
      lowest = std::min(lowest, listLabel_[it]);
    }
    return lowest;
  }

  // The list position of the column to settle among the listed ones labelled `lowest` (see
  // preferOnTie); -1 when it is +inf.
  int leastListed(double lowest, int count) const {
    if (!(lowest < std::numeric_limits<double>::infinity())) return -1;
    int at = -1;
    int it = 0;
#if defined(RBSO_AVX2_CLONES)
    if (avx2_) it = leastListedAvx2(lowest, count, at);
#endif
    for (; it < count; ++it) {
      if (listLabel_[it] == lowest) considerListed(it, at);
    }
    return at;
  }

  // leastListed()'s step: list position `it`, labelled `lowest`, replaces `at` if preferred.
  void considerListed(int it, int& at) const {
    if (at < 0 || preferOnTie(remaining_[it], remaining_[at])) at = it;
  }

#if defined(RBSO_AVX2_CLONES)
  __attribute__((target("avx2"))) int relaxRemainingAvx2(const double* row, double ui, double minVal,
                                                         int count, double& lowest) {
    const int* listed = remaining_.data();
    double* label = listLabel_.data();
    const double* vv = listV_.data();
    const __m256d vMin = _mm256_set1_pd(minVal), vU = _mm256_set1_pd(ui);
    __m256d least = _mm256_set1_pd(std::numeric_limits<double>::infinity());
    double* blocks = blockLeast_.data();
    int it = 0;
    for (; it + kBlock <= count; it += kBlock) {
      const __m256d block = _mm256_min_pd(
          _mm256_min_pd(relaxFour(listedEntries(row, listed, it), vv + it, label + it, vMin, vU),
                        relaxFour(listedEntries(row, listed, it + 4), vv + it + 4, label + it + 4, vMin, vU)),
          _mm256_min_pd(
              relaxFour(listedEntries(row, listed, it + 8), vv + it + 8, label + it + 8, vMin, vU),
              relaxFour(listedEntries(row, listed, it + 12), vv + it + 12, label + it + 12, vMin, vU)));
      _mm256_storeu_pd(blocks + it / 4, block);
      least = _mm256_min_pd(least, block);
    }
    for (; it + 4 <= count; it += 4)
      least = _mm256_min_pd(least, relaxFour(listedEntries(row, listed, it), vv + it, label + it, vMin, vU));
    double lanes[4];
    _mm256_storeu_pd(lanes, least);
    lowest = relaxListFrom(it, count, row, ui, minVal,
                           std::min(std::min(lanes[0], lanes[1]), std::min(lanes[2], lanes[3])));
    return leastListed(lowest, count);
  }

  // leastListed()'s first positions, through the blocks relaxRemainingAvx2() just wrote; returns
  // where the scalar steps go on.
  __attribute__((target("avx2"))) int leastListedAvx2(double lowest, int count, int& at) const {
    const double* label = listLabel_.data();
    return leastInBlocks(lowest, count, [&](int it) {
      if (label[it] == lowest) considerListed(it, at);
    });
  }
#endif

  // Among columns of the same label, whether to settle j rather than `chosen`: a free column (it
  // ends the search sooner); among free columns the latest-ranked, among matched ones the
  // earliest-ranked. The ranks are the order a swap-with-last removal from the list of remaining
  // columns leaves, the order this search scanned them in when it kept such a list unsorted (as
  // scipy's does), so the choices among exact ties are the ones the solver always made.
  bool preferOnTie(int j, int chosen) const {
    const bool free = row4col[j] < 0;
    const bool chosenFree = row4col[chosen] < 0;
    if (free != chosenFree) return free;
    return free ? tieRank_[j] > tieRank_[chosen] : tieRank_[j] < tieRank_[chosen];
  }

  // The column to settle among those labelled `lowest` (see preferOnTie); -1 when it is +inf
  // (nothing reachable).
  int leastLabelled(double lowest) const {
    if (!(lowest < std::numeric_limits<double>::infinity())) return -1;
#if defined(RBSO_AVX2_CLONES)
    if (avx2_) return leastLabelledAvx2(lowest);
#endif
    const double* label = label_.data();
    int chosen = -1;
    int j = 0;
#if defined(__SSE2__)
    const __m128d target = _mm_set1_pd(lowest);
    for (; j + 4 <= cols_; j += 4) {
      const int mask = _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(label + j), target)) |
                       _mm_movemask_pd(_mm_cmpeq_pd(_mm_loadu_pd(label + j + 2), target)) << 2;
      for (int bits = mask; bits != 0; bits &= bits - 1) consider(j + __builtin_ctz(bits), chosen);
    }
#endif
    for (; j < cols_; ++j) {
      if (label[j] == lowest) consider(j, chosen);
    }
    return chosen;
  }

  // leastLabelled()'s step: column j, labelled `lowest`, replaces `chosen` if preferred.
  void consider(int j, int& chosen) const {
    if (chosen < 0 || preferOnTie(j, chosen)) chosen = j;
  }

  std::vector<double> label_;    // per column: the shortest distance found so far (+inf settled)
  std::vector<double> settled_;  // per settled column: its final distance
  std::vector<int> step_;        // per settled column: its position in scanned_
  // The rows the search reached, in order (the first: the free row), and the distance at which each
  // was reached. Derivable from scanned_, row4col and settled_, but labelSource() walking those
  // (a chain of dependent loads) made the 1,000-robot assignment 5% slower.
  std::vector<int> visitedRow_;
  std::vector<double> visitedDistance_;
  std::vector<std::pair<int, int>> path_;  // augment(): the path's (column, row) pairs from the sink
  std::vector<int> remaining_;             // relaxRemaining(): the unsettled columns (any order)
  std::vector<double> listLabel_, listV_;  // beside each listed column: its label and v
  std::vector<int> tieRank_, rankHolder_;  // a column's rank; the column holding a rank
  std::vector<int> scanned_;               // settled columns in order; the last is the sink
  std::vector<double> scannedV_;           // their v before the search
  std::vector<double> blockLeast_;         // per block of kBlock scanned positions: its lanes' least labels
};

}  // namespace detail
}  // namespace rbso
