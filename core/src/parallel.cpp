#include "rbso/core/parallel.hpp"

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
// caller. The caller withdraws the tickets nobody took once its own work() returns and waits only
// for the helpers that did take one, so a loop never waits for a busy pool (nested loops, or a
// forked child that has no workers) and finishes on fewer threads instead. Hand-written: neither
// the standard library nor a Debian package we already use has a pool that can withdraw work.
class HelperPool {
 public:
  ~HelperPool() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
  }

  void run(std::size_t helpers, void (*work)(void*), void* context) {
    Loop loop;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      startWorkers(helpers);
      for (std::size_t k = 0; k < helpers; ++k) queue_.push_back({work, context, &loop});
    }
    wake_.notify_all();
    work(context);
    std::unique_lock<std::mutex> lock(mutex_);
    queue_.erase(
        std::remove_if(queue_.begin(), queue_.end(), [&](const Ticket& t) { return t.loop == &loop; }),
        queue_.end());
    done_.wait(lock, [&] { return loop.running == 0; });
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

  // Under mutex_. Fewer threads than asked for when the system has no more to give.
  void startWorkers(std::size_t wanted) {
    while (workers_.size() < wanted) {
      try {
        workers_.emplace_back([this] { serve(); });
      } catch (const std::system_error&) {
        return;
      }
    }
  }

  void serve() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping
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

  std::mutex mutex_;
  std::condition_variable wake_;  // workers: a ticket or the end
  std::condition_variable done_;  // callers: a helper left its loop
  std::deque<Ticket> queue_;
  std::vector<std::thread> workers_;
  bool stopping_ = false;
};

HelperPool& helperPool() {
  static HelperPool pool;
  return pool;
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

void runWithHelpers(std::size_t helpers, void (*work)(void*), void* context) {
  if (helpers == 0) {
    work(context);
  } else {
    helperPool().run(helpers, work, context);
  }
}

}  // namespace detail

}  // namespace rbso
