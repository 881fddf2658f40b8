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

// Solves the wide problem (rows <= cols) on the row-major matrix `c`, which it row-reduces in
// place. Returns the column of every row.
std::vector<int> solveWide(std::vector<double>& c, int rows, int cols) {
  const std::size_t stride = static_cast<std::size_t>(cols);
  // Row reduction: subtracting a constant from a row changes every complete assignment's total by
  // that constant, so the optimum is the same; the potentials then stay near the entries' spread.
  for (int i = 0; i < rows; ++i) {
    double* row = c.data() + i * stride;
    const double lo = *std::min_element(row, row + cols);
    for (int j = 0; j < cols; ++j) row[j] -= lo;
  }
  // No column reduction here (DynamicHungarian has it, 1.2-1.5x faster cold): it would choose
  // differently among exactly tied optima (duplicate goals), and missions with the full evaluation
  // keep the assignments, hence the trajectories, they always had.
  detail::AugmentingPathSolver solver(rows, cols);
  for (int current = 0; current < rows; ++current) solver.augment(c.data(), current);
  return solver.col4row;
}

}  // namespace

std::vector<int> solveHungarian(const CostMatrix& costs) {
  detail::checkCostMatrix(costs, "hungarian");
  const int rows = costs.rows;
  const int cols = costs.cols;
  std::vector<int> assignment(rows, -1);
  if (rows == 0 || cols == 0) return assignment;

  double maxAbs = 0.0;
  for (double x : costs.values) maxAbs = std::max(maxAbs, std::abs(x));
  const double scale = maxAbs > kScaleAbove ? std::ldexp(1.0, -std::ilogb(maxAbs)) : 1.0;

  const bool transposed = rows > cols;
  const int wideRows = transposed ? cols : rows;
  const int wideCols = transposed ? rows : cols;
  std::vector<double> wide(costs.values.size());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const std::size_t at =
          transposed ? static_cast<std::size_t>(c) * rows + r : static_cast<std::size_t>(r) * cols + c;
      wide[at] = costs(r, c) * scale;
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
