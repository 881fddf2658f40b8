#include "rbso/allocation/greedy.hpp"
#include "rbso/allocation/hungarian.hpp"

#include "assignment_checks.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rbso {
namespace {

using testutil::isValidAssignment;

TEST(AssignerGreedy, TakesTheCheapestFreePairFirst) {
  CostMatrix m(3, 3);
  m.values = {5.0, 1.0, 7.0,  //
              2.0, 1.0, 8.0,  //
              3.0, 4.0, 9.0};
  // (0,1) = 1 first (tie with (1,1): lower row), then (1,0) = 2, then (2,2) = 9.
  EXPECT_EQ(solveGreedy(m), (std::vector<int>{1, 0, 2}));
}

TEST(AssignerGreedy, IsNotOptimal) {
  CostMatrix m(2, 2);
  m.values = {1.0, 2.0, 2.0, 1e9};
  EXPECT_DOUBLE_EQ(assignmentCost(m, solveGreedy(m)), 1.0 + 1e9);
  EXPECT_DOUBLE_EQ(assignmentCost(m, solveHungarian(m)), 4.0);
}

TEST(AssignerGreedy, GivesValidAssignmentsForEveryShape) {
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = static_cast<int>(rng.index(9));
    const int cols = static_cast<int>(rng.index(9));
    CostMatrix m(rows, cols);
    for (double& x : m.values) x = static_cast<double>(rng.index(4));
    EXPECT_TRUE(isValidAssignment(m, GreedyAssigner().assign(m))) << rows << " x " << cols;
  }
}

TEST(AssignerGreedy, RejectsNonFiniteEntries) {
  CostMatrix m(2, 3, 1.0);
  m(1, 2) = std::nan("");
  EXPECT_THROW(solveGreedy(m), Error);
  m(1, 2) = INFINITY;
  EXPECT_THROW(solveGreedy(m), Error);
}

}  // namespace
}  // namespace rbso
