#include "rbso/allocation/hungarian.hpp"
#include "rbso/allocation/greedy.hpp"

#include "assignment_checks.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace rbso {
namespace {

using testutil::bruteForceOptimum;
using testutil::isValidAssignment;

// The kinds of matrices the brute-force comparison draws.
enum class Kind { SmallIntegers, MostlyZero, Uniform, HugeMixed, Negative, Penalised, Astronomic, kCount };

const char* kindName(Kind kind) {
  switch (kind) {
    case Kind::SmallIntegers:
      return "small integers (ties)";
    case Kind::MostlyZero:
      return "mostly zero";
    case Kind::Uniform:
      return "uniform";
    case Kind::HugeMixed:
      return "1e9..1e12 mixed with small";
    case Kind::Negative:
      return "negative";
    case Kind::Penalised:
      return "path lengths with penalties";
    case Kind::Astronomic:
      return "astronomic (1e290..1e300)";
    case Kind::kCount:
      break;
  }
  return "?";
}

double drawValue(Kind kind, Rng& rng, bool rowTrapped) {
  switch (kind) {
    case Kind::SmallIntegers:
      return static_cast<double>(rng.index(4));
    case Kind::MostlyZero:
      return rng.uniform() < 0.85 ? 0.0 : 1.0;
    case Kind::Uniform:
      return rng.uniform(0.0, 1000.0);
    case Kind::HugeMixed: {
      const double u = rng.uniform();
      if (u < 0.1) return 1e12;
      if (u < 0.4) return rng.uniform(1e9, 1e12);
      return u < 0.6 ? static_cast<double>(rng.index(3)) : rng.uniform(0.0, 10.0);
    }
    case Kind::Negative:
      return rng.uniform() < 0.5 ? rng.uniform(-100.0, 100.0) : static_cast<double>(rng.index(11)) - 5.0;
    case Kind::Penalised: {
      // 1000 x the diagonal of a 1000 x 1000 map, as unreachablePenalty() gives.
      const double penalty = 1000.0 * std::hypot(1000.0, 1000.0);
      const double distance = rng.uniform(0.0, 1414.0);
      return rowTrapped || rng.uniform() < 0.3 ? penalty + distance : distance;
    }
    case Kind::Astronomic: {
      const double u = rng.uniform();
      const double magnitude = std::pow(10.0, rng.uniform(290.0, 300.0));
      if (u < 0.3) return u < 0.15 ? magnitude : -magnitude;
      return rng.uniform(-1.0, 1.0);
    }
    case Kind::kCount:
      break;
  }
  return 0.0;
}

CostMatrix randomMatrix(int rows, int cols, Kind kind, Rng& rng) {
  CostMatrix m(rows, cols);
  const int trappedRow = rows > 1 && rng.uniform() < 0.5 ? static_cast<int>(rng.index(rows)) : -1;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) m(r, c) = drawValue(kind, rng, r == trappedRow);
  }
  return m;
}

double tolerance(double optimum) { return 1e-9 * std::max(1.0, std::abs(optimum)); }

TEST(Hungarian, MatchesBruteForceOnSmallMatrices) {
  Rng rng(20240603);
  constexpr int kTrials = 2000;
  const int kinds = static_cast<int>(Kind::kCount);
  int shapes[3] = {0, 0, 0};  // square, wide, tall
  for (int trial = 0; trial < kTrials; ++trial) {
    const Kind kind = static_cast<Kind>(trial % kinds);
    int rows = 1 + static_cast<int>(rng.index(8));
    int cols = 1 + static_cast<int>(rng.index(8));
    switch ((trial / kinds) % 3) {
      case 0:
        cols = rows;
        break;
      case 1:
        if (rows > cols) std::swap(rows, cols);
        break;
      default:
        if (rows < cols) std::swap(rows, cols);
        break;
    }
    ++shapes[rows == cols ? 0 : rows < cols ? 1 : 2];
    const CostMatrix m = randomMatrix(rows, cols, kind, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols) + ", " + kindName(kind));
    const std::vector<int> assignment = solveHungarian(m);
    ASSERT_TRUE(isValidAssignment(m, assignment));
    const double optimum = bruteForceOptimum(m);
    ASSERT_NEAR(assignmentCost(m, assignment), optimum, tolerance(optimum));
  }
  // Every shape was drawn often (rectangular draws can come out square).
  EXPECT_GT(shapes[0], 600);
  EXPECT_GT(shapes[1], 400);
  EXPECT_GT(shapes[2], 400);
}

TEST(Hungarian, RejectsNonFiniteEntries) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double value : bad) {
    for (const auto& [rows, cols] : {std::pair{3, 3}, std::pair{2, 4}, std::pair{4, 2}, std::pair{1, 1}}) {
      CostMatrix m(rows, cols, 1.0);
      m(rows - 1, cols - 1) = value;
      EXPECT_THROW(solveHungarian(m), Error) << value << " in " << rows << " x " << cols;
      m(rows - 1, cols - 1) = 1.0;
      m(0, 0) = value;
      EXPECT_THROW(HungarianAssigner().assign(m), Error) << value << " in " << rows << " x " << cols;
    }
  }
}

TEST(Hungarian, RejectsAValueCountThatDoesNotMatchTheShape) {
  CostMatrix m(2, 3);
  m.values.pop_back();
  EXPECT_THROW(solveHungarian(m), Error);
}

TEST(Hungarian, HandlesEmptyAndDegenerateShapes) {
  EXPECT_TRUE(solveHungarian(CostMatrix(0, 0)).empty());
  EXPECT_TRUE(solveHungarian(CostMatrix(0, 5)).empty());
  EXPECT_EQ(solveHungarian(CostMatrix(3, 0)), (std::vector<int>{-1, -1, -1}));
  EXPECT_EQ(solveHungarian(CostMatrix(1, 1, -7.5)), (std::vector<int>{0}));

  CostMatrix row(1, 5);
  row.values = {4.0, 2.0, 9.0, -1.0, 3.0};
  EXPECT_EQ(solveHungarian(row), (std::vector<int>{3}));

  CostMatrix column(5, 1);
  column.values = {4.0, 2.0, 9.0, 1.0, 3.0};
  EXPECT_EQ(solveHungarian(column), (std::vector<int>{-1, -1, -1, 0, -1}));

  // All equal: any complete assignment is optimal; it must still be one.
  const CostMatrix flat(6, 4, 0.0);
  EXPECT_TRUE(isValidAssignment(flat, solveHungarian(flat)));
}

TEST(Hungarian, RecoversAHiddenPermutationInALargeMatrix) {
  constexpr int n = 300;
  Rng rng(7);
  std::vector<int> permutation(n);
  std::iota(permutation.begin(), permutation.end(), 0);
  for (int i = n - 1; i > 0; --i) std::swap(permutation[i], permutation[rng.index(i + 1)]);
  CostMatrix m(n, n);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) m(r, c) = c == permutation[r] ? 0.0 : rng.uniform(1.0, 2.0);
  }
  EXPECT_EQ(solveHungarian(m), permutation);
}

TEST(Hungarian, RoutesAroundPenaltiesWhenItCan) {
  // Robot 0 reaches only goal 2; robots 1 and 2 reach everything. The optimum sends robot 0 to
  // goal 2 even though goal 2 is nearest for the others too.
  const double p = 1.4e6;
  CostMatrix m(3, 3);
  m.values = {p + 5, p + 3, 50.0,  //
              9.0,   8.0,   1.0,   //
              7.0,   9.0,   2.0};
  EXPECT_EQ(solveHungarian(m), (std::vector<int>{2, 1, 0}));
  EXPECT_DOUBLE_EQ(assignmentCost(m, solveHungarian(m)), 65.0);
}

TEST(Hungarian, IsDeterministic) {
  Rng rng(11);
  CostMatrix m(40, 55);
  for (double& x : m.values) x = static_cast<double>(rng.index(5));  // many optimal assignments
  const std::vector<int> first = solveHungarian(m);
  HungarianAssigner assigner;
  for (int k = 0; k < 3; ++k) EXPECT_EQ(assigner.assign(m), first);
}

// The search as it was written before its scan kept the remaining columns sorted (Crouse 2016, as
// scipy's): a column is taken out by moving the last one into its place, and among equal costs the
// scan keeps the first, or a later free column. Written out here, on the wide row-reduced copy
// solveHungarian makes, to show that the solver still chooses the same optimum among exact ties
// (the missions' recorded trajectories depend on it).
std::vector<int> swapScanHungarian(const CostMatrix& costs) {
  const bool transposed = costs.rows > costs.cols;
  const int rows = transposed ? costs.cols : costs.rows;
  const int cols = transposed ? costs.rows : costs.cols;
  std::vector<double> c(static_cast<std::size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    for (int k = 0; k < cols; ++k) c[r * cols + k] = transposed ? costs(k, r) : costs(r, k);
    const double lo = *std::min_element(c.begin() + r * cols, c.begin() + (r + 1) * cols);
    for (int k = 0; k < cols; ++k) c[r * cols + k] -= lo;
  }
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows, 0.0), v(cols, 0.0), shortest(cols);
  std::vector<int> col4row(rows, -1), row4col(cols, -1), path(cols, -1), remaining(cols);
  std::vector<char> rowSeen(rows), colSeen(cols);
  for (int current = 0; current < rows; ++current) {
    std::fill(rowSeen.begin(), rowSeen.end(), 0);
    std::fill(colSeen.begin(), colSeen.end(), 0);
    std::fill(shortest.begin(), shortest.end(), inf);
    std::iota(remaining.begin(), remaining.end(), 0);
    int left = cols, i = current, sink = -1;
    double minVal = 0.0;
    while (sink < 0) {
      rowSeen[i] = 1;
      int index = -1;
      double lowest = inf;
      for (int it = 0; it < left; ++it) {
        const int j = remaining[it];
        const double reduced = minVal + c[i * cols + j] - u[i] - v[j];
        if (reduced < shortest[j]) {
          path[j] = i;
          shortest[j] = reduced;
        }
        if (shortest[j] < lowest || (shortest[j] == lowest && row4col[j] < 0)) {
          lowest = shortest[j];
          index = it;
        }
      }
      minVal = lowest;
      const int j = remaining[index];
      colSeen[j] = 1;
      remaining[index] = remaining[--left];
      if (row4col[j] < 0) {
        sink = j;
      } else {
        i = row4col[j];
      }
    }
    u[current] += minVal;
    for (int r = 0; r < rows; ++r) {
      if (rowSeen[r] && r != current) u[r] += minVal - shortest[col4row[r]];
    }
    for (int j = 0; j < cols; ++j) {
      if (colSeen[j]) v[j] -= minVal - shortest[j];
    }
    for (int j = sink;;) {
      const int r = path[j];
      row4col[j] = r;
      std::swap(col4row[r], j);
      if (r == current) break;
    }
  }
  if (!transposed) return col4row;
  std::vector<int> assignment(costs.rows, -1);
  for (int k = 0; k < rows; ++k) assignment[col4row[k]] = k;
  return assignment;
}

TEST(Hungarian, ChoosesAmongTiesAsTheSwapScanDid) {
  Rng rng(20261223);
  int differsFromColumnOrder = 0;  // ties the two scan orders would break differently
  for (int trial = 0; trial < 620; ++trial) {
    const Kind kind = trial % 2 == 0 ? Kind::SmallIntegers : Kind::MostlyZero;
    // The last 20 are large enough for the contiguous scan (128 columns and more, either side).
    const int span = trial < 600 ? 40 : 200;
    const int base = trial < 600 ? 2 : 100;
    const int rows = base + static_cast<int>(rng.index(span));
    const int cols = base + static_cast<int>(rng.index(span));
    const CostMatrix m = randomMatrix(rows, cols, kind, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols) + ", " + kindName(kind));
    const std::vector<int> expected = swapScanHungarian(m);
    ASSERT_EQ(solveHungarian(m), expected);
    // The same matrix with its columns reversed has the same optima; that the reference then
    // picks a different one (mirrored back) shows these ties are real choices.
    CostMatrix mirrored(rows, cols);
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) mirrored(r, k) = m(r, cols - 1 - k);
    }
    std::vector<int> back = swapScanHungarian(mirrored);
    for (int& k : back) k = k < 0 ? k : cols - 1 - k;
    differsFromColumnOrder += back != expected;
  }
  EXPECT_GT(differsFromColumnOrder, 310);
  // Products (r + 1)(c + 1) (Machol & Wien's hard instance): every row's search settles most
  // columns, so the contiguous scan hands over to the list of the remaining ones mid-search.
  for (const auto& [rows, cols] : {std::pair{150, 150}, std::pair{140, 200}, std::pair{210, 130}}) {
    CostMatrix m(rows, cols);
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) m(r, k) = static_cast<double>((r + 1) * (k + 1));
    }
    EXPECT_EQ(solveHungarian(m), swapScanHungarian(m)) << rows << " x " << cols;
  }
}

TEST(Hungarian, IsNeverWorseThanGreedy) {
  Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 10 + static_cast<int>(rng.index(50));
    const int cols = 10 + static_cast<int>(rng.index(50));
    CostMatrix m(rows, cols);
    for (double& x : m.values) x = rng.uniform(0.0, 100.0);
    const std::vector<int> optimal = solveHungarian(m);
    ASSERT_TRUE(isValidAssignment(m, optimal));
    const double greedyTotal = assignmentCost(m, solveGreedy(m));
    EXPECT_LE(assignmentCost(m, optimal), greedyTotal + 1e-9 * greedyTotal) << "trial " << trial;
  }
}

}  // namespace
}  // namespace rbso
