#pragma once
/// @file
/// rbso's one parallel loop and its thread budget. Planners' batch calls, the cost models' rows and
/// `rbso bench -j` all run through parallelFor(), so nested loops share one budget: a bench of
/// J jobs gives each job an equal share, and the planner threads inside a job never exceed it
/// (`rbso bench -j 2` of rrtstar with threads 0 on 2 cores runs 2 threads, not 4).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace rbso {

/// The threads a parallel loop started from the calling thread may use in all, the caller
/// included: what setThreadBudget() set on this thread, or the share its parallel loop gave it,
/// or else the hardware threads. Always >= 1.
std::size_t threadBudget();

/// Sets the calling thread's budget (0: back to the hardware threads); e.g. an embedding
/// application that keeps a core for itself.
void setThreadBudget(std::size_t threads);

/// Workers for a component's `threads` setting: the budget when 0, else min(threads, budget).
/// Results never depend on it (every parallel caller in rbso is tested for that).
std::size_t workerCount(int threads);

/// Runs job(i) for every i < n on up to `threads` threads (the caller's included, never more than
/// the budget), each taking the next index; each worker's own budget is an equal share of the
/// caller's. Rethrows the first exception once all have stopped.
template <class Job>
void parallelFor(std::size_t n, std::size_t threads, const Job& job) {
  const std::size_t budget = threadBudget();
  threads = std::max<std::size_t>(1, std::min({threads, n, budget}));
  const std::size_t share = std::max<std::size_t>(1, budget / threads);
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto work = [&] {
    setThreadBudget(share);
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running (and this one) do all the work
    }
  }
  work();
  setThreadBudget(budget);  // the caller's own budget again
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

/// Runs a() and b(), at once when `threads` >= 2 (on the budget, as parallelFor). Rethrows the
/// first exception once both have stopped.
template <class A, class B>
void parallelInvoke(std::size_t threads, const A& a, const B& b) {
  parallelFor(2, threads, [&](std::size_t k) {
    if (k == 0) {
      a();
    } else {
      b();
    }
  });
}

}  // namespace rbso
