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
#include <thread>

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

namespace detail {
/// Runs work(context) on the calling thread and on up to `helpers` threads of rbso's pool (fewer
/// when they are busy elsewhere); returns once every thread that ran it has returned. work must
/// not throw.
void runWithHelpers(std::size_t helpers, void (*work)(void*), void* context);
/// The helper threads the pool has started so far (for tests).
std::size_t helperThreads();
}  // namespace detail

/// Runs job(i) for every i < n on up to `threads` threads (the caller's included, never more than
/// the budget), each taking the next index; each worker's own budget is an equal share of the
/// caller's. The helper threads are kept between calls. Rethrows the first exception once all
/// have stopped.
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
  detail::runWithHelpers(
      threads - 1, [](void* w) { (*static_cast<decltype(work)*>(w))(); }, &work);
  setThreadBudget(budget);  // the caller's own budget again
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

/// Runs a() on the calling thread and b() beside it on a thread of the pool when `threads` >= 2 and
/// one is free, else after a(). So b() may wait for something a() does (never the other way), and
/// a() may call back into its caller's world (e.g. a mission's listeners) on the caller's thread.
/// Rethrows the first exception once both have stopped.
template <class A, class B>
void parallelInvokeBeside(std::size_t threads, const A& a, const B& b) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> ranA{false};
  // Whoever takes an index: the caller runs a() first; a helper, or the caller once more when no
  // helper came, runs b().
  parallelFor(2, threads, [&](std::size_t) {
    if (std::this_thread::get_id() == caller && !ranA.exchange(true)) {
      a();
    } else {
      b();
    }
  });
}

}  // namespace rbso
