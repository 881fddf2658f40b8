#include "rbso/core/parallel.hpp"

namespace rbso {
namespace {

thread_local std::size_t budgetOfThisThread = 0;  // 0: the hardware threads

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

}  // namespace rbso
