#pragma once
// Checks shared by the cost models of allocation/ (internal).

#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"

#include <string>
#include <vector>

namespace rbso::allocation_detail {

/// Throws Error("<model>: <what> <k> is not finite") for the first non-finite point.
inline void checkFinitePoints(const std::vector<Vec2>& points, const char* model, const char* what) {
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (!points[k].allFinite()) {
      throw Error(std::string(model) + ": " + what + " " + std::to_string(k) + " is not finite");
    }
  }
}

}  // namespace rbso::allocation_detail
