#include "rbso/core/allocator.hpp"

#include <chrono>

namespace rbso {

Allocation FullAllocator::allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                   double robotRadius) {
  CostTable table = model_.costs(starts, goals, robotRadius);
  Allocation out;
  const auto begin = std::chrono::steady_clock::now();
  out.assignment = assigner_.assign(table.costs);
  out.assignmentTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  out.rounds = 1;
  out.queries = table.queries;
  out.failures = table.failures;
  out.planningTime = table.planningTime;
  out.plans.resize(out.assignment.size());
  for (std::size_t i = 0; i < out.assignment.size(); ++i) {
    const int goal = out.assignment[i];
    if (goal < 0 || table.plans.empty()) continue;
    out.plans[i] = std::move(table.plans[i * static_cast<std::size_t>(table.costs.cols) + goal]);
  }
  out.exact.assign(table.costs.values.size(), 1);
  out.costs = std::move(table.costs);
  return out;
}

}  // namespace rbso
