#include "rbso/allocation/greedy.hpp"

#include "matrix_checks.hpp"

#include "rbso/core/params.hpp"

#include <algorithm>
#include <numeric>

namespace rbso {

std::vector<int> solveGreedy(const CostMatrix& costs) {
  detail::checkCostMatrix(costs, "greedy");
  std::vector<int> assignment(costs.rows, -1);
  // Entries by (value, row, column): the flat index orders row, then column.
  std::vector<std::size_t> order(costs.values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return costs.values[a] < costs.values[b]; });
  std::vector<char> colTaken(costs.cols, 0);
  int left = std::min(costs.rows, costs.cols);
  const std::size_t cols = static_cast<std::size_t>(costs.cols);
  for (std::size_t k = 0; k < order.size() && left > 0; ++k) {
    const int r = static_cast<int>(order[k] / cols);
    const int c = static_cast<int>(order[k] % cols);
    if (assignment[r] >= 0 || colTaken[c]) continue;
    assignment[r] = c;
    colTaken[c] = 1;
    --left;
  }
  return assignment;
}

GreedyAssigner::GreedyAssigner(const AssignerContext& context) {
  ParamSet("allocation").bind(context.params);
}

}  // namespace rbso
