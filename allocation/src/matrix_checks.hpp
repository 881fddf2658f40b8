#pragma once
// Input checks shared by the assigners (private header).

#include "rbso/core/assigner.hpp"
#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

namespace rbso {
namespace detail {

/// The largest magnitude of an entry (0 for an empty matrix), found in the same pass.
/// @throws Error unless `costs` has non-negative dimensions, rows * cols values, all finite.
inline double checkCostMatrix(const CostMatrix& costs, const char* who) {
  if (costs.rows < 0 || costs.cols < 0 ||
      costs.values.size() != static_cast<std::size_t>(costs.rows) * static_cast<std::size_t>(costs.cols)) {
    throw Error(std::string(who) + ": cost matrix of " + std::to_string(costs.rows) + " x " +
                std::to_string(costs.cols) + " holds " + std::to_string(costs.values.size()) + " values");
  }
  double largest = 0.0;
  for (std::size_t k = 0; k < costs.values.size(); ++k) {
    largest = std::max(largest, std::abs(costs.values[k]));
    if (!std::isfinite(costs.values[k])) {
      const std::size_t cols = static_cast<std::size_t>(costs.cols);
      throw Error(std::string(who) + ": cost (" + std::to_string(k / cols) + ", " + std::to_string(k % cols) +
                  ") is not finite (" + std::to_string(costs.values[k]) + ")");
    }
  }
  return largest;
}

}  // namespace detail
}  // namespace rbso
