// rbso's parallel loop and its thread budget (rbso/core/parallel.hpp).

#include "rbso/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace rbso {
namespace {

// Restores the test thread's budget whatever a test did.
struct BudgetGuard {
  ~BudgetGuard() { setThreadBudget(0); }
};

TEST(ParallelFor, RunsEveryIndexOnceAndRethrowsTheFirstFailure) {
  BudgetGuard guard;
  setThreadBudget(3);
  std::vector<std::atomic<int>> hits(1000);
  parallelFor(hits.size(), 3, [&](std::size_t i) { ++hits[i]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(parallelFor(50, 3,
                           [](std::size_t i) {
                             if (i == 17) throw std::runtime_error("job 17");
                           }),
               std::runtime_error);
  EXPECT_EQ(threadBudget(), 3u);  // the caller's budget is back after the loop
}

TEST(ThreadBudget, WorkerCountsStayWithinTheBudget) {
  BudgetGuard guard;
  setThreadBudget(4);
  EXPECT_EQ(workerCount(0), 4u);
  EXPECT_EQ(workerCount(2), 2u);
  EXPECT_EQ(workerCount(64), 4u);
  setThreadBudget(0);
  EXPECT_GE(threadBudget(), 1u);
}

// A bench-like nesting: J outer jobs, each running a planner-like inner loop with threads 0. The
// inner loops get an equal share, and no more threads than the budget ever work at once.
TEST(ThreadBudget, NestedLoopsShareOneBudget) {
  BudgetGuard guard;
  for (std::size_t outer : {1u, 2u, 4u}) {
    setThreadBudget(4);
    std::atomic<int> active{0}, most{0};
    std::vector<std::size_t> innerBudget(outer * 3);
    parallelFor(outer * 3, outer, [&](std::size_t job) {
      innerBudget[job] = threadBudget();
      parallelFor(40, workerCount(0), [&](std::size_t) {
        const int now = ++active;
        int seen = most.load();
        while (now > seen && !most.compare_exchange_weak(seen, now)) {
        }
        volatile double x = 0.0;  // a little work, so that workers overlap
        for (int k = 0; k < 20000; ++k) x = x + k;
        --active;
      });
    });
    for (std::size_t b : innerBudget) EXPECT_EQ(b, 4u / outer) << outer << " outer jobs";
    EXPECT_LE(most.load(), 4) << outer << " outer jobs";
    EXPECT_EQ(threadBudget(), 4u);
  }
}

}  // namespace
}  // namespace rbso
