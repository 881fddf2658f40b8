// The lazy allocator's choice of a row's cheapest candidates (allocation/src/least_first.hpp)
// against a full sort, on rows with and without tied values, for counts through the heap's and
// nth_element's ranges up to the whole row, with some columns left out.

#include "least_first.hpp"

#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace rbso {
namespace {

TEST(LeastFirst, PutsTheLeastPairsFirstInOrder) {
  Rng rng(5150);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = trial < 40 ? 1 + static_cast<int>(rng.index(80)) : 1000;
    std::vector<std::pair<double, int>> row;
    for (int c = 0; c < n; ++c) {
      // Every third row has a few distinct values only: ties broken by the column.
      const double value = trial % 3 == 0 ? static_cast<double>(rng.index(5)) : rng.uniform(0.0, 1000.0);
      row.emplace_back(value, c);
    }
    for (int c = n - 1; c > 0; --c) std::swap(row[static_cast<std::size_t>(c)], row[rng.index(c + 1)]);
    std::vector<std::pair<double, int>> sorted = row;
    std::sort(sorted.begin(), sorted.end());
    for (const int k : {0, 1, 2, 5, 16, 31, 32, 33, 64, 255, n - 1, n, n + 3}) {
      if (k < 0) continue;
      SCOPED_TRACE("n = " + std::to_string(n) + ", k = " + std::to_string(k));
      std::vector<std::pair<double, int>> pairs = row;
      const std::size_t got = allocation_detail::leastFirst(pairs, static_cast<std::size_t>(k));
      ASSERT_EQ(got, std::min<std::size_t>(static_cast<std::size_t>(k), row.size()));
      ASSERT_EQ(pairs.size(), row.size());
      EXPECT_TRUE(
          std::equal(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(got), sorted.begin()));
    }
  }
}

// The columns of a row's least values among those kept, as the allocator asks for them: the
// same as sorting the kept (value, column) pairs.
TEST(LeastFirst, AppendsTheLeastKeptColumnsInOrder) {
  Rng rng(8086);
  std::vector<std::pair<double, int>> scratch;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = trial < 40 ? 1 + static_cast<int>(rng.index(80)) : 1000;
    std::vector<double> values(static_cast<std::size_t>(n));
    std::vector<char> kept(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      values[static_cast<std::size_t>(c)] =
          trial % 3 == 0 ? static_cast<double>(rng.index(5)) : rng.uniform(0.0, 1000.0);
      kept[static_cast<std::size_t>(c)] = rng.uniform() < 0.7 ? 1 : 0;
    }
    std::vector<std::pair<double, int>> sorted;
    for (int c = 0; c < n; ++c) {
      if (kept[static_cast<std::size_t>(c)]) sorted.emplace_back(values[static_cast<std::size_t>(c)], c);
    }
    std::sort(sorted.begin(), sorted.end());
    for (const int k : {1, 2, 5, 16, 31, 32, 33, 64, 255, n - 1, n, n + 3}) {
      if (k < 1) continue;
      SCOPED_TRACE("n = " + std::to_string(n) + ", k = " + std::to_string(k));
      std::vector<int> out = {-7};  // appended after what is there
      allocation_detail::appendLeastColumns(
          values.data(), n, static_cast<std::size_t>(k),
          [&](int c) { return kept[static_cast<std::size_t>(c)] != 0; }, scratch, out);
      const std::size_t want = std::min<std::size_t>(static_cast<std::size_t>(k), sorted.size());
      ASSERT_EQ(out.size(), want + 1);
      EXPECT_EQ(out[0], -7);
      for (std::size_t i = 0; i < want; ++i) EXPECT_EQ(out[i + 1], sorted[i].second) << i;
    }
  }
}

}  // namespace
}  // namespace rbso
