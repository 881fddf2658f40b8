// rbso's parallel loop and its thread budget (rbso/core/parallel.hpp).

#include "rbso/core/parallel.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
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

// The helper threads are kept: a helper that served one loop serves later ones (a thread started
// per loop would count one loop, its thread-local counter being new), and loops that find an idle
// helper start no thread.
TEST(ParallelFor, KeepsItsHelperThreadsBetweenLoops) {
  BudgetGuard guard;
  setThreadBudget(2);
  thread_local int loopsServed = 0;
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> most{0};
  auto loop = [&] {
    std::atomic<bool> counted{false};
    parallelFor(20, 2, [&](std::size_t) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));  // long enough for the helper to join
      if (std::this_thread::get_id() == caller || counted.exchange(true)) return;
      const int served = ++loopsServed;
      int seen = most.load();
      while (served > seen && !most.compare_exchange_weak(seen, served)) {
      }
    });
  };
  loop();
  const std::size_t started = detail::helperThreads();
  ASSERT_GE(started, 1u);
  // One helper serves each loop: with `started` of them (earlier tests may have started more),
  // one serves two of any started + 1 loops it joins; the helper joins nearly every loop.
  for (std::size_t k = 0; k < 2 * started + 2; ++k) loop();
  EXPECT_EQ(detail::helperThreads(), started);
  EXPECT_GT(most.load(), 1);
}

// Inner loops asking for more helpers than are idle (every pool thread busy in the outer loop)
// still run every index once: the tickets nobody takes are withdrawn, the caller does the work.
TEST(ParallelFor, LoopsFinishWhenThePoolIsBusy) {
  BudgetGuard guard;
  setThreadBudget(4);
  std::vector<std::atomic<int>> hits(4 * 300);
  parallelFor(4, 4, [&](std::size_t job) {
    setThreadBudget(4);  // more than this job's share: its helpers may be busy
    parallelFor(300, 4, [&](std::size_t i) { ++hits[job * 300 + i]; });
  });
  EXPECT_TRUE(std::all_of(hits.begin(), hits.end(), [](const std::atomic<int>& h) { return h.load() == 1; }));
}

// b() may wait for a(): a() runs on the caller's thread, b() beside it or after it, never in a way
// that leaves b() waiting for an a() that cannot start. Also with every helper busy (the inner
// calls of the outer loop) and when a() throws.
TEST(ParallelInvokeBeside, RunsAOnTheCallerAndBBesideOrAfterIt) {
  BudgetGuard guard;
  for (const std::size_t threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    setThreadBudget(threads);
    std::atomic<bool> aDone{false};
    std::thread::id aThread;
    bool bSawA = false;
    parallelInvokeBeside(
        threads,
        [&] {
          aThread = std::this_thread::get_id();
          aDone = true;
        },
        [&] {
          while (!aDone) std::this_thread::yield();
          bSawA = true;
        });
    EXPECT_EQ(aThread, std::this_thread::get_id());
    EXPECT_TRUE(bSawA);
  }
  setThreadBudget(2);
  std::vector<std::atomic<int>> done(2);
  parallelFor(2, 2, [&](std::size_t job) {
    setThreadBudget(2);  // more than this job's share: the pool's helper may be busy
    std::atomic<bool> aDone{false};
    parallelInvokeBeside(
        2, [&] { aDone = true; },
        [&] {
          while (!aDone) std::this_thread::yield();
          ++done[job];
        });
  });
  EXPECT_EQ(done[0].load() + done[1].load(), 2);
  std::atomic<bool> aDone{false};
  EXPECT_THROW(parallelInvokeBeside(
                   2,
                   [&] {
                     aDone = true;
                     throw std::runtime_error("a");
                   },
                   [&] {
                     while (!aDone) std::this_thread::yield();
                   }),
               std::runtime_error);
}

}  // namespace
}  // namespace rbso
