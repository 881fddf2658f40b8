// The augmenting-path search's AVX2 clones (allocation/src/augmenting_path.hpp) against its
// baseline SSE2 code: the same duals, bit for bit, and the same matching on matrices with and
// without exact ties, so that a run gives the same assignment on every x86-64 processor.

#include "augmenting_path.hpp"

#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace rbso {
namespace {

// Row-major n x n entries from one of four families: uniform, small integers (ties everywhere),
// straight-line-like distances with a few penalties (the allocator's matrices), and pairs of equal
// columns.
std::vector<double> drawMatrix(int n, int family, Rng& rng) {
  std::vector<double> c(static_cast<std::size_t>(n) * n);
  if (family % 4 == 3) {  // pairs of equal columns: ties between neighbours, often in one lane
    for (int r = 0; r < n; ++r) {
      for (int j = 0; j < n; ++j) {
        c[static_cast<std::size_t>(r) * n + j] = static_cast<double>((r * 7 + (j / 2) * 3) % 5);
      }
    }
    return c;
  }
  for (double& x : c) {
    switch (family % 3) {
      case 0:
        x = rng.uniform(0.0, 1000.0);
        break;
      case 1:
        x = static_cast<double>(rng.index(4));
        break;
      default: {
        const double d = std::hypot(rng.uniform(0.0, 1000.0), rng.uniform(0.0, 1000.0));
        x = rng.uniform() < 0.05 ? 1e6 + d : d;
      }
    }
  }
  return c;
}

TEST(AugmentingPathSolver, Avx2AndBaselineCodeMakeTheSameChoices) {
  {
    detail::AugmentingPathSolver probe(1, 1);
    if (!probe.wideVectors()) GTEST_SKIP() << "this processor has no AVX2: only the baseline code runs";
  }
  Rng rng(11077);
  for (int trial = 0; trial < 64; ++trial) {
    // From the contiguous scan's threshold (128 columns) on, with odd sizes for the scalar tails;
    // the last 16 below it, where every search scans the list of remaining columns.
    const int n = trial < 48 ? 128 + static_cast<int>(rng.index(160)) : 5 + static_cast<int>(rng.index(123));
    const std::vector<double> c = drawMatrix(n, trial, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", n = " + std::to_string(n));
    detail::AugmentingPathSolver wide(n, n), baseline(n, n);
    baseline.setWideVectors(false);
    ASSERT_TRUE(wide.wideVectors());
    ASSERT_FALSE(baseline.wideVectors());
    for (int r = 0; r < n; ++r) {
      wide.augment(c.data(), r);
      baseline.augment(c.data(), r);
    }
    // Warm searches as DynamicHungarian runs them: unmatch rows and add them back, so that free and
    // matched columns of equal labels meet with ranks out of index order.
    for (int round = 0; round < 40; ++round) {
      const int r = static_cast<int>(rng.index(static_cast<std::uint64_t>(n)));
      for (detail::AugmentingPathSolver* s : {&wide, &baseline}) {
        const int col = s->col4row[r];
        s->col4row[r] = -1;
        s->row4col[col] = -1;
        s->augment(c.data(), r);
      }
    }
    EXPECT_EQ(wide.col4row, baseline.col4row);
    EXPECT_EQ(wide.u, baseline.u);  // exact comparison of doubles
    EXPECT_EQ(wide.v, baseline.v);
    // And it is a matching: every row one column, no column twice.
    std::vector<int> owner(static_cast<std::size_t>(n), -1);
    for (int r = 0; r < n; ++r) {
      const int col = wide.col4row[r];
      ASSERT_GE(col, 0);
      ASSERT_LT(col, n);
      ASSERT_EQ(owner[col], -1) << "column " << col << " twice";
      owner[col] = r;
    }
  }
}

}  // namespace
}  // namespace rbso
