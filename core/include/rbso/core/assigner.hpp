#pragma once
/// @file
/// The allocation extension point (paper section 3.3, eq. 4-5): a one-to-one assignment of goals
/// (columns) to robots (rows) minimising the total cost.

#include "rbso/core/params.hpp"
#include "rbso/core/registry.hpp"

#include <vector>

namespace rbso {

/// A dense row-major matrix of finite costs; rows = robots, columns = goals.
struct CostMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> values;  ///< rows * cols, finite
  CostMatrix() = default;
  CostMatrix(int r, int c, double fill = 0.0)
      : rows(r), cols(c), values(static_cast<std::size_t>(r) * c, fill) {}
  double& operator()(int r, int c) { return values[static_cast<std::size_t>(r) * cols + c]; }
  double operator()(int r, int c) const { return values[static_cast<std::size_t>(r) * cols + c]; }
};

/// Solves the assignment problem. For rows <= cols every row gets a distinct column; for
/// rows > cols every column gets a distinct row and the other rows get -1.
class Assigner {
 public:
  virtual ~Assigner() = default;
  /// @return column per row (-1: unassigned).
  /// @throws Error when the matrix holds a non-finite value.
  virtual std::vector<int> assign(const CostMatrix& costs) = 0;
};

struct AssignerContext {
  ParamEntries params;
};

using AssignerRegistry = Registry<Assigner, AssignerContext>;
AssignerRegistry& assignerRegistry();

/// Total cost of an assignment (unassigned rows add nothing).
double assignmentCost(const CostMatrix& costs, const std::vector<int>& assignment);

}  // namespace rbso
