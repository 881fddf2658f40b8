#include "rbso/core/parallel.hpp"

#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <system_error>
#include <thread>
#include <vector>

namespace rbso {
namespace {

thread_local std::size_t budgetOfThisThread = 0;  // 0: the hardware threads

// The helper threads of every parallel loop, started on first need and kept: a lazy allocation
// plans in thousands of small batches, and starting threads for each cost ~50 us a batch
// (measured). A loop hands out tickets; an idle worker takes one and runs the loop's work with the
// caller. Workers are started until the idle ones cover a loop's tickets, so nested loops get
// their share as when each loop started its own threads. The caller withdraws the tickets nobody
// took once its own work() returns and waits only for the helpers that did take one, so a loop
// never waits for a busy pool and finishes on fewer threads instead. Hand-written: neither the
// standard library nor a Debian package we already use has a pool that can withdraw work.
//
// The pool is never destroyed (its threads are detached and end with the process), so a loop run
// by a static destructor, or exit() called from a job, finds it intact; a forked child, which has
// none of the parent's threads, gets a pool of its own on its first loop.
class HelperPool {
 public:
  void run(std::size_t helpers, void (*work)(void*), void* context) {
    Loop loop;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::size_t idle = idle_ > queue_.size() ? idle_ - queue_.size() : 0;
      if (idle < helpers) startWorkers(helpers - idle);
      try {
        for (std::size_t k = 0; k < helpers; ++k) queue_.push_back({work, context, &loop});
      } catch (...) {
        withdraw(loop);
        throw;
      }
    }
    wake_.notify_all();
    work(context);
    std::unique_lock<std::mutex> lock(mutex_);
    withdraw(loop);
    done_.wait(lock, [&] { return loop.running == 0; });
  }

  std::size_t threads() {
    std::lock_guard<std::mutex> lock(mutex_);
    return threads_;
  }

 private:
  struct Loop {
    std::size_t running = 0;  // helpers inside this loop's work; guarded by mutex_
  };
  struct Ticket {
    void (*work)(void*);
    void* context;
    Loop* loop;
  };

  // Under mutex_.
  void withdraw(const Loop& loop) {
    queue_.erase(
        std::remove_if(queue_.begin(), queue_.end(), [&](const Ticket& t) { return t.loop == &loop; }),
        queue_.end());
  }

  // Under mutex_. Fewer threads than asked for when the system has no more to give.
  void startWorkers(std::size_t count) {
    for (std::size_t k = 0; k < count && threads_ < kMaxThreads; ++k) {
      try {
        std::thread([this] { serve(); }).detach();
      } catch (const std::system_error&) {
        return;
      }
      ++threads_;
    }
  }

  void serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      ++idle_;
      wake_.wait(lock, [&] { return !queue_.empty(); });
      --idle_;
      const Ticket ticket = queue_.front();
      queue_.pop_front();
      ++ticket.loop->running;
      lock.unlock();
      ticket.work(ticket.context);
      budgetOfThisThread = 0;
      lock.lock();
      if (--ticket.loop->running == 0) done_.notify_all();
    }
  }

  static constexpr std::size_t kMaxThreads = 1024;
  std::mutex mutex_;
  std::condition_variable wake_;  // workers: a ticket
  std::condition_variable done_;  // callers: a helper left its loop
  std::deque<Ticket> queue_;
  std::size_t threads_ = 0;  // started
  std::size_t idle_ = 0;     // waiting for a ticket
};

// The process's pool, made on first use; a forked child forgets its parent's (whose threads it
// does not have, and whose lock may even be held) and makes its own.
std::atomic<HelperPool*> processPool{nullptr};

void forgetPoolInChild() { processPool.store(nullptr); }

HelperPool& helperPool() {
  HelperPool* pool = processPool.load(std::memory_order_acquire);
  if (pool != nullptr) return *pool;
  static const bool registered = pthread_atfork(nullptr, nullptr, forgetPoolInChild) == 0;
  (void)registered;
  auto* fresh = new HelperPool;  // never deleted, see HelperPool
  if (processPool.compare_exchange_strong(pool, fresh, std::memory_order_acq_rel)) return *fresh;
  delete fresh;  // another thread made it first (no threads started yet)
  return *pool;
}

}  // namespace

std::size_t threadBudget() {
  if (budgetOfThisThread > 0) return budgetOfThisThread;
  return std::max(1u, std::thread::hardware_concurrency());
}

void setThreadBudget(std::size_t threads) { budgetOfThisThread = threads; }

std::size_t workerCount(int threads) {
  const std::size_t budget = threadBudget();
  return threads > 0 ? std::min(static_cast<std::size_t>(threads), budget) : budget;
}

namespace detail {

std::size_t helperThreads() { return helperPool().threads(); }

void runWithHelpers(std::size_t helpers, void (*work)(void*), void* context) {
  if (helpers == 0) {
    work(context);
  } else {
    helperPool().run(helpers, work, context);
  }
}

}  // namespace detail

}  // namespace rbso
