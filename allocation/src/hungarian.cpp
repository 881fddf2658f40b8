// The shortest-augmenting-path Hungarian method on a rows <= cols problem (Crouse 2016, after
// Jonker & Volgenant 1987): rows are added one at a time; for each, a Dijkstra search over reduced
// costs finds the cheapest augmenting path to a free column, the dual potentials are updated so
// reduced costs stay non-negative, and the path is flipped.

#include "rbso/allocation/hungarian.hpp"

#include "augmenting_path.hpp"
#include "matrix_checks.hpp"

#include "rbso/core/params.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rbso {
namespace {

// Beyond this magnitude the matrix is scaled by a power of two (exact) so that reductions and
// potential updates cannot overflow.
constexpr double kScaleAbove = 0x1.0p300;

// Row reduction of one row: subtracting a constant from a row changes every complete assignment's
// total by that constant, so the optimum is the same; the potentials then stay near the entries'
// spread.
void reduceRow(double* row, int cols) {
  const double lo = *std::min_element(row, row + cols);
  for (int j = 0; j < cols; ++j) row[j] -= lo;
}

// Solves the wide problem (rows <= cols) on the row-major, row-reduced matrix `c`. Returns the
// column of every row.
std::vector<int> solveWide(std::vector<double>& c, int rows, int cols) {
  // No column reduction here (DynamicHungarian has it, 1.2-1.5x faster cold): it would choose
  // differently among exactly tied optima (duplicate goals), and missions with the full evaluation
  // keep the assignments, hence the trajectories, they always had.
  detail::AugmentingPathSolver solver(rows, cols);
  for (int current = 0; current < rows; ++current) solver.augment(c.data(), current);
  return solver.col4row;
}

}  // namespace

std::vector<int> solveHungarian(const CostMatrix& costs) {
  const double maxAbs = detail::checkCostMatrix(costs, "hungarian");
  const int rows = costs.rows;
  const int cols = costs.cols;
  std::vector<int> assignment(rows, -1);
  if (rows == 0 || cols == 0) return assignment;
  const double scale = maxAbs > kScaleAbove ? std::ldexp(1.0, -std::ilogb(maxAbs)) : 1.0;

  // The scaled, row-reduced wide copy, each row reduced while it is still in the cache (one pass
  // over the matrix fewer than copying first: 33.5 -> 31.3 ms at n = 1000). Solving on the matrix
  // itself with the row minima subtracted in the search's loop gave the same arithmetic but was no
  // faster (33.5 ms): the copy costs about what the extra subtraction per visited entry does.
  const bool transposed = rows > cols;
  const int wideRows = transposed ? cols : rows;
  const int wideCols = transposed ? rows : cols;
  std::vector<double> wide(costs.values.size());
  if (transposed) {
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) wide[static_cast<std::size_t>(c) * rows + r] = costs(r, c) * scale;
    }
    for (int i = 0; i < wideRows; ++i) {
      reduceRow(wide.data() + static_cast<std::size_t>(i) * wideCols, wideCols);
    }
  } else {
    for (int r = 0; r < rows; ++r) {
      double* row = wide.data() + static_cast<std::size_t>(r) * cols;
      const double* in = costs.values.data() + static_cast<std::size_t>(r) * cols;
      for (int c = 0; c < cols; ++c) row[c] = in[c] * scale;
      reduceRow(row, cols);
    }
  }

  const std::vector<int> col4row = solveWide(wide, wideRows, wideCols);
  if (!transposed) return col4row;
  for (int c = 0; c < cols; ++c) assignment[col4row[c]] = c;
  return assignment;
}

HungarianAssigner::HungarianAssigner(const AssignerContext& context) {
  ParamSet("allocation").bind(context.params);
}

}  // namespace rbso
