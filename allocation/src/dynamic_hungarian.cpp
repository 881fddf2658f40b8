#include "rbso/allocation/dynamic_hungarian.hpp"

#include "augmenting_path.hpp"
#include "matrix_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>

namespace rbso {
namespace {

constexpr double kLargest = 1e300;

void checkMagnitude(double x, int r, int c) {
  if (!std::isfinite(x) || std::abs(x) > kLargest) {
    throw Error("dynamic hungarian: cost (" + std::to_string(r) + ", " + std::to_string(c) +
                ") = " + std::to_string(x) + " is not finite or beyond 1e300");
  }
}

}  // namespace

struct DynamicHungarian::State {
  int n = 0;
  std::vector<double> padded;  // n x n with zero rows or columns; empty when the matrix is square
  double* c = nullptr;         // the n x n matrix the solver works on: `padded`, or the costs themselves
  detail::AugmentingPathSolver solver;
  std::vector<std::uint32_t> stamp;  // per entry: the number of the last raise() call that updated it
  std::uint32_t epoch = 0;
  explicit State(int size) : n(size), solver(size, size) {}
  double& at(int r, int col) { return c[static_cast<std::size_t>(r) * n + col]; }
};

DynamicHungarian::DynamicHungarian(CostMatrix costs) : costs_(std::move(costs)) {
  detail::checkCostMatrix(costs_, "dynamic hungarian");
  for (int r = 0; r < costs_.rows; ++r) {
    for (int c = 0; c < costs_.cols; ++c) checkMagnitude(costs_(r, c), r, c);
  }
  const int n = std::max(costs_.rows, costs_.cols);
  state_ = std::make_unique<State>(n);
  State& s = *state_;
  if (costs_.rows == costs_.cols) {
    s.c = costs_.values.data();  // no padding: work on the matrix itself (8 MB less at n = 1,000)
  } else {
    s.padded.assign(static_cast<std::size_t>(n) * n, 0.0);
    s.c = s.padded.data();
    for (int r = 0; r < costs_.rows; ++r) {
      for (int c = 0; c < costs_.cols; ++c) s.at(r, c) = costs_(r, c);
    }
  }
  if (n == 0) return;
  detail::AugmentingPathSolver& solver = s.solver;
  // Feasible starting duals: row minima, then column minima of what is left (square, so columns
  // carry no sign constraint); each column's minimum row takes it when still free (Jonker &
  // Volgenant's column reduction). Rows left free are added by augmenting paths.
  for (int r = 0; r < n; ++r) {
    const double* row = s.c + static_cast<std::size_t>(r) * n;
    solver.u[r] = *std::min_element(row, row + n);
  }
  solver.reduceColumns(s.c);
  for (int r = 0; r < n; ++r) {
    if (solver.col4row[r] < 0) {
      solver.augment(s.c, r);
      ++augmentations_;
    }
  }
}

DynamicHungarian::~DynamicHungarian() = default;

std::vector<int> DynamicHungarian::assignment() const {
  std::vector<int> out(static_cast<std::size_t>(costs_.rows), -1);
  for (int r = 0; r < costs_.rows; ++r) {
    const int c = state_->solver.col4row[r];
    out[r] = c < costs_.cols ? c : -1;  // a padding column: not assigned
  }
  return out;
}

double DynamicHungarian::reducedCost(int row, int col) const {
  const State& s = *state_;
  return s.c[static_cast<std::size_t>(row) * s.n + col] - s.solver.u[row] - s.solver.v[col];
}

CostMatrix DynamicHungarian::takeCosts() {
  CostMatrix out = std::move(costs_);
  costs_ = CostMatrix();
  state_ = std::make_unique<State>(0);
  return out;
}

void DynamicHungarian::reducedCosts(int row, std::vector<double>& out) const {
  const State& s = *state_;
  out.resize(static_cast<std::size_t>(costs_.cols));
  const double* c = s.c + static_cast<std::size_t>(row) * s.n;
  const double u = s.solver.u[row];
  for (int col = 0; col < costs_.cols; ++col)
    out[static_cast<std::size_t>(col)] = c[col] - u - s.solver.v[col];
}

void DynamicHungarian::duals(std::vector<double>& u, std::vector<double>& v) const {
  const State& s = *state_;
  u.assign(s.solver.u.begin(), s.solver.u.begin() + costs_.rows);
  v.assign(s.solver.v.begin(), s.solver.v.begin() + costs_.cols);
}

void DynamicHungarian::raise(const std::vector<CostRaise>& updates) {
  State& s = *state_;
  // Validation before anything changes. An update must not fall below the entry's value before
  // it: the matrix's, or an earlier update's of the same entry in this call. Entries are stamped
  // with the call's number; only a call that updates an entry twice needs the map of pending values.
  if (s.stamp.empty()) s.stamp.assign(costs_.values.size(), 0);
  ++s.epoch;
  bool repeated = false;
  const auto fallsError = [](const CostRaise& u, double before) {
    return Error("dynamic hungarian: cost (" + std::to_string(u.row) + ", " + std::to_string(u.col) +
                 ") would fall from " + std::to_string(before) + " to " + std::to_string(u.cost) +
                 " (costs may only rise)");
  };
  for (const CostRaise& u : updates) {
    if (u.row < 0 || u.row >= costs_.rows || u.col < 0 || u.col >= costs_.cols) {
      throw Error("dynamic hungarian: entry (" + std::to_string(u.row) + ", " + std::to_string(u.col) +
                  ") is outside the " + std::to_string(costs_.rows) + " x " + std::to_string(costs_.cols) +
                  " matrix");
    }
    checkMagnitude(u.cost, u.row, u.col);
    const std::size_t key = static_cast<std::size_t>(u.row) * costs_.cols + u.col;
    if (s.stamp[key] == s.epoch) {
      repeated = true;
      continue;
    }
    s.stamp[key] = s.epoch;
    if (u.cost < costs_.values[key]) throw fallsError(u, costs_.values[key]);
  }
  if (repeated) {
    std::unordered_map<std::size_t, double> pending;  // entries updated earlier in this call
    for (const CostRaise& u : updates) {
      const std::size_t key = static_cast<std::size_t>(u.row) * costs_.cols + u.col;
      auto it = pending.find(key);
      const double before = it != pending.end() ? it->second : costs_.values[key];
      if (u.cost < before) throw fallsError(u, before);
      pending[key] = u.cost;
    }
  }
  detail::AugmentingPathSolver& solver = s.solver;
  std::vector<int> risen;  // matched rows whose matched entry rose
  for (const CostRaise& u : updates) {
    if (u.cost == costs_(u.row, u.col)) continue;
    costs_(u.row, u.col) = u.cost;
    s.at(u.row, u.col) = u.cost;  // the same entry when square
    if (solver.col4row[u.row] == u.col) risen.push_back(u.row);
  }
  std::sort(risen.begin(), risen.end());
  risen.erase(std::unique(risen.begin(), risen.end()), risen.end());
  std::vector<int> freed;
  for (int r : risen) {
    // The matched entry is no longer tight by `gap`. Raising u_r by gap makes it tight again and
    // keeps the duals feasible if every other reduced cost of the row is at least gap: then the
    // matching is still optimal and no search is needed. Otherwise raise u_r as far as feasible
    // (a tighter start) and unmatch the row.
    const int matched = solver.col4row[r];
    const double* row = s.c + static_cast<std::size_t>(r) * s.n;
    const double gap = row[matched] - solver.u[r] - solver.v[matched];
    double slack = std::numeric_limits<double>::infinity();
    for (int c = 0; c < s.n; ++c) {
      if (c != matched) slack = std::min(slack, row[c] - solver.u[r] - solver.v[c]);
    }
    if (gap <= slack) {
      solver.u[r] += gap;
      continue;
    }
    solver.u[r] += std::max(0.0, slack);
    solver.row4col[matched] = -1;
    solver.col4row[r] = -1;
    freed.push_back(r);
  }
  for (int r : freed) {
    solver.augment(s.c, r);
    ++augmentations_;
  }
}

}  // namespace rbso
