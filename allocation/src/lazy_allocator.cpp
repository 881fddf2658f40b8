#include "rbso/allocation/lazy_allocator.hpp"

#include "least_first.hpp"
#include "rbso/allocation/dynamic_hungarian.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace rbso {
namespace {

using Clock = std::chrono::steady_clock;
using allocation_detail::leastFirst;

constexpr std::size_t kAheadCells = 250000;  // RefineAhead::Auto's least matrix (lazy_allocator.hpp)
constexpr std::size_t kAheadChunk = 32;      // cells refined ahead per call (the stop is checked between)
constexpr std::size_t kNearest = 64;         // cells per row refined ahead during the cold solve, at most
constexpr std::size_t kAskBlock = 16;        // rows per take when a round's candidates run in parallel

double seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

}  // namespace

Allocation LazyAllocator::allocate(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals,
                                   double robotRadius) {
  const int rows = static_cast<int>(starts.size());
  const int cols = static_cast<int>(goals.size());
  Allocation out;
  CostMatrix bounds(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double b = model_.lowerBound(starts[r], goals[c], robotRadius);
      if (!std::isfinite(b)) {
        throw Error("lazy allocation: the cost model's lower bound of (" + std::to_string(r) + ", " +
                    std::to_string(c) + ") is not finite");
      }
      bounds(r, c) = b;
    }
  }
  out.exact.assign(bounds.values.size(), model_.boundIsExact() ? 1 : 0);
  const auto key = [cols](int r, int c) { return static_cast<long long>(r) * cols + c; };
  const bool refining = model_.refinesBounds();
  std::vector<char> refined(refining ? out.exact.size() : 0, 0);
  const bool whileSolving =
      ahead_ == RefineAhead::WhileSolving || (ahead_ == RefineAhead::Auto && out.exact.size() >= kAheadCells);
  const bool ahead = refining && (ahead_ == RefineAhead::Everything || (whileSolving && threadBudget() >= 2));
  const bool waitForAhead = ahead_ == RefineAhead::Everything;
  std::vector<double> aheadBound;  // per entry: its refined bound computed ahead, NaN where none
  if (ahead) aheadBound.assign(out.exact.size(), std::numeric_limits<double>::quiet_NaN());
  // Refines `cells` ahead; false when the model failed (the round that asks for them meets the
  // error itself).
  const auto refineCells = [&](const std::vector<MatrixCell>& cells) {
    std::vector<double> values;
    try {
      values = model_.refinedBounds(starts, goals, cells, robotRadius);
    } catch (...) {
      return false;
    }
    if (values.size() != cells.size()) return false;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (std::isfinite(values[k]))
        aheadBound[static_cast<std::size_t>(key(cells[k].row, cells[k].col))] = values[k];
    }
    return true;
  };
  // Refines ahead each row's cells nearest by the plain bound, the first 16 of every row, then the
  // next 16, then 32 (of those the rounds asked for 55%, 39% and 29% on the 1,000-robot scenario),
  // until `stop`. It reads nothing of the solver's: the plain bounds come from the model again.
  const auto refineNearest = [&](const std::atomic<bool>& stop) {
    std::vector<std::vector<int>> nearest(static_cast<std::size_t>(rows));
    std::vector<std::pair<double, int>> row;
    for (int r = 0; r < rows; ++r) {
      if (stop.load(std::memory_order_relaxed)) return;
      row.clear();
      for (int c = 0; c < cols; ++c) row.emplace_back(model_.lowerBound(starts[r], goals[c], robotRadius), c);
      const std::size_t size = leastFirst(row, kNearest);
      for (std::size_t k = 0; k < size; ++k) nearest[static_cast<std::size_t>(r)].push_back(row[k].second);
    }
    std::vector<MatrixCell> cells;
    for (const auto& [lo, hi] : {std::pair<std::size_t, std::size_t>{0, 16}, {16, 32}, {32, kNearest}}) {
      for (int r = 0; r < rows; ++r) {
        const std::vector<int>& list = nearest[static_cast<std::size_t>(r)];
        for (std::size_t k = lo; k < std::min(hi, list.size()); ++k) cells.push_back({r, list[k]});
        if (cells.size() < kAheadChunk && r + 1 < rows) continue;
        if (!waitForAhead && stop.load(std::memory_order_relaxed)) return;
        if (!refineCells(cells)) return;
        cells.clear();
      }
    }
  };
  // solve() on this thread and refine(stop) on the second, which stops once solve() is done
  // (unless it is to finish everything: RefineAhead::Everything).
  const auto solveWhileRefining = [&](const auto& solve, const auto& refine) {
    std::atomic<bool> stop{false};
    parallelInvoke(
        waitForAhead ? threadBudget() : 2,
        [&] {
          try {
            solve();
          } catch (...) {
            stop = true;
            throw;
          }
          stop = true;
        },
        [&] { refine(stop); });
  };
  const auto begin = Clock::now();
  // The solver keeps the matrix: the bound (plain or refined) where not priced, the cost where
  // priced. While it solves cold, the second thread refines each row's nearest cells ahead.
  std::optional<DynamicHungarian> solved;
  if (ahead) {
    solveWhileRefining([&] { solved.emplace(std::move(bounds)); },
                       [&](const std::atomic<bool>& stop) { refineNearest(stop); });
  } else {
    solved.emplace(std::move(bounds));
  }
  DynamicHungarian& solver = *solved;
  const CostMatrix& current = solver.costs();
  out.assignmentTime += seconds(begin);
  // Paths of the pairs planned so far. Past a budget of 4 per robot, the paths of pairs not assigned
  // now are dropped (memory stays O(N) paths); an assigned pair whose path was dropped is planned
  // again at the end.
  std::unordered_map<long long, PlanResult> plans;
  std::unordered_set<long long> dropped;
  // Cells asked per row and round: 1 at first, doubling each time the row is asked again (at
  // most 64). A row whose assigned pair keeps turning out dearer than its bound then prices its
  // next candidates (the least reduced costs under the current duals) in one batch: at most
  // twice the queries it needs, and only log2 as many rounds and re-solves.
  std::vector<int> batchSize(static_cast<std::size_t>(rows), 1);
  // With a model that refines its bounds, an entry is refined before it is planned: a row whose
  // assigned entry is a plain bound refines it (with its next candidates, 16, 32, then 64 at a time:
  // refining costs a fraction of planning), and only a refined assigned entry is planned. Rounds
  // that refine plan nothing, so no pair is planned for an assignment that refining would change.
  // A cap of 64 rather than 256: on the 1,000-robot scenario, seeds 1-4, a row that had asked for
  // 128 was asked again in the next round 12% of the time and one that had asked for 256 only 2%,
  // and the cap ran 7-20% faster (docs/large-swarms.md).
  std::vector<int> refineBatchSize(static_cast<std::size_t>(rows), 16);
  // For each ask {r, except, size}: the `size` cells of row r with the least reduced costs under
  // the current duals, other than column `except`, among those not yet planned and, with a
  // refining model, refined or not as `wantRefined` says (planning candidates are refined ones,
  // refining candidates the others), appended to `cells` after {r, except}, ask by ask. Rows are
  // independent (the solver is only read), so a round of many asks spreads them over the threads.
  struct RowAsk {
    int row, except, size;
  };
  const auto askWithCheapest = [&](const std::vector<RowAsk>& asks, bool wantRefined,
                                   std::vector<MatrixCell>& cells) {
    std::vector<std::vector<int>> lists(asks.size());
    const auto fill = [&](std::size_t first, std::size_t end) {
      std::vector<std::pair<double, int>> candidates;
      std::vector<double> reduced;
      for (std::size_t a = first; a < end; ++a) {
        const RowAsk& ask = asks[a];
        if (ask.size <= 0) continue;
        solver.reducedCosts(ask.row, reduced);
        const std::size_t first = static_cast<std::size_t>(key(ask.row, 0));
        allocation_detail::appendLeastColumns(
            reduced.data(), cols, static_cast<std::size_t>(ask.size),
            [&](int c) {
              const std::size_t k = first + static_cast<std::size_t>(c);
              return c != ask.except && !out.exact[k] && (!refining || (refined[k] != 0) == wantRefined);
            },
            candidates, lists[a]);
      }
    };
    const std::size_t blocks = (asks.size() + kAskBlock - 1) / kAskBlock;
    if (blocks >= 4) {
      parallelFor(blocks, threadBudget(),
                  [&](std::size_t b) { fill(b * kAskBlock, std::min(asks.size(), (b + 1) * kAskBlock)); });
    } else {
      fill(0, asks.size());
    }
    for (std::size_t a = 0; a < asks.size(); ++a) {
      cells.push_back({asks[a].row, asks[a].except});
      for (const int c : lists[a]) cells.push_back({asks[a].row, c});
    }
  };

  // Refining ahead: while the solver re-solves on this thread, a second one refines the cells the
  // rows just refined or planned would ask next (each row's next batch by reduced cost under the
  // duals before the re-solve). A refine round takes the bounds computed ahead and refines only the
  // rest; it asks for the same cells either way, and a refined bound depends on its cell alone, so
  // nothing but the time depends on it.
  std::vector<double> aheadU, aheadV;  // the duals before the re-solve
  // Until `stop`. It reads only entries neither planned nor refined: the re-solve writes none, but
  // it writes the others meanwhile, so an entry is tested before it is read (reading a whole row
  // first was a data race that TSan caught).
  const auto refineAhead = [&](const std::vector<int>& aheadRows, const std::atomic<bool>& stop) {
    std::vector<std::pair<double, int>> next;
    std::vector<MatrixCell> cells;
    for (const int r : aheadRows) {
      next.clear();
      const double* row = current.values.data() + static_cast<std::size_t>(r) * cols;
      for (int c = 0; c < cols; ++c) {
        const std::size_t k = static_cast<std::size_t>(key(r, c));
        if (out.exact[k] || refined[k] || !std::isnan(aheadBound[k])) continue;
        next.emplace_back(row[c] - aheadU[static_cast<std::size_t>(r)] - aheadV[static_cast<std::size_t>(c)],
                          c);
      }
      const std::size_t size =
          leastFirst(next, static_cast<std::size_t>(refineBatchSize[static_cast<std::size_t>(r)]));
      for (std::size_t first = 0; first < size; first += kAheadChunk) {
        if (!waitForAhead && stop.load(std::memory_order_relaxed)) return;
        cells.clear();
        for (std::size_t k = first; k < std::min(size, first + kAheadChunk); ++k)
          cells.push_back({r, next[k].second});
        if (!refineCells(cells)) return;
      }
    }
  };
  // solver.raise(raises), and meanwhile refineAhead() for the rows `asked` in this round.
  const auto raise = [&](const std::vector<CostRaise>& raises, const std::vector<MatrixCell>& asked) {
    const auto t = Clock::now();
    if (!ahead) {
      solver.raise(raises);
      out.assignmentTime += seconds(t);
      return;
    }
    std::vector<int> aheadRows;
    for (const MatrixCell& cell : asked) {
      if (aheadRows.empty() || aheadRows.back() != cell.row) aheadRows.push_back(cell.row);
    }
    // Smaller next batches first: they are the likelier to be asked for (a row that has asked for
    // 16 cells asks again in the next round about half the time, one that has asked for 64 about
    // 30%), and the re-solve often ends before every row is done.
    std::stable_sort(aheadRows.begin(), aheadRows.end(), [&](int a, int b) {
      return refineBatchSize[static_cast<std::size_t>(a)] < refineBatchSize[static_cast<std::size_t>(b)];
    });
    solver.duals(aheadU, aheadV);
    solveWhileRefining(
        [&] {
          solver.raise(raises);
          out.assignmentTime += seconds(t);
        },
        [&](const std::atomic<bool>& stop) { refineAhead(aheadRows, stop); });
  };

  for (;;) {
    ++out.rounds;
    const std::vector<int> assignment = solver.assignment();
    const std::size_t budget = 4 * static_cast<std::size_t>(rows) + 64;
    for (auto it = plans.begin(); plans.size() > budget && it != plans.end();) {
      const int r = static_cast<int>(it->first / cols), c = static_cast<int>(it->first % cols);
      if (assignment[r] == c) {
        ++it;
      } else {
        dropped.insert(it->first);
        it = plans.erase(it);
      }
    }
    std::vector<MatrixCell> toRefine;
    if (refining) {
      std::vector<RowAsk> asks;
      for (int r = 0; r < rows; ++r) {
        const int c = assignment[r];
        if (c < 0 || out.exact[static_cast<std::size_t>(key(r, c))] ||
            refined[static_cast<std::size_t>(key(r, c))]) {
          continue;
        }
        int& size = refineBatchSize[static_cast<std::size_t>(r)];
        asks.push_back({r, c, size - 1});
        size = std::min(2 * size, 64);
      }
      askWithCheapest(asks, false, toRefine);
    }
    if (!toRefine.empty()) {
      const auto refineBegin = Clock::now();
      std::vector<double> refinedBounds(toRefine.size());
      std::vector<MatrixCell> rest;  // not computed ahead
      std::vector<std::size_t> restAt;
      for (std::size_t k = 0; k < toRefine.size(); ++k) {
        const double known = ahead
                                 ? aheadBound[static_cast<std::size_t>(key(toRefine[k].row, toRefine[k].col))]
                                 : std::numeric_limits<double>::quiet_NaN();
        if (!std::isnan(known)) {
          refinedBounds[k] = known;
        } else {
          rest.push_back(toRefine[k]);
          restAt.push_back(k);
        }
      }
      if (!rest.empty()) {
        const std::vector<double> fresh = model_.refinedBounds(starts, goals, rest, robotRadius);
        if (fresh.size() != rest.size()) {
          throw Error("lazy allocation: the cost model refined " + std::to_string(fresh.size()) + " of " +
                      std::to_string(rest.size()) + " bounds");
        }
        for (std::size_t k = 0; k < rest.size(); ++k) refinedBounds[restAt[k]] = fresh[k];
      }
      out.boundTime += seconds(refineBegin);
      out.bounds += static_cast<int>(toRefine.size());
      std::vector<CostRaise> raises;
      for (std::size_t k = 0; k < toRefine.size(); ++k) {
        const auto [r, c] = toRefine[k];
        if (!std::isfinite(refinedBounds[k])) {
          throw Error("lazy allocation: the cost model's refined bound of (" + std::to_string(r) + ", " +
                      std::to_string(c) + ") is not finite");
        }
        refined[static_cast<std::size_t>(key(r, c))] = 1;
        if (refinedBounds[k] > current(r, c)) raises.push_back({r, c, refinedBounds[k]});
      }
      raise(raises, toRefine);
      continue;
    }
    std::vector<MatrixCell> needed;
    std::vector<RowAsk> asks;
    for (int r = 0; r < rows; ++r) {
      if (assignment[r] < 0 || out.exact[static_cast<std::size_t>(key(r, assignment[r]))]) continue;
      needed.push_back({r, assignment[r]});
      int& size = batchSize[static_cast<std::size_t>(r)];
      asks.push_back({r, assignment[r], size - 1});
      size = std::min(2 * size, 64);
    }
    std::vector<MatrixCell> asked;
    askWithCheapest(asks, true, asked);
    if (needed.empty()) {
      out.assignment = assignment;
      break;
    }
    CostBatch batch = model_.evaluate(starts, goals, asked, robotRadius);
    out.queries += batch.queries;
    out.failures += batch.failures;
    out.planningTime += batch.planningTime;
    std::vector<CostRaise> raises;
    raises.reserve(batch.entries.size());
    for (PricedEntry& e : batch.entries) {
      if (e.row < 0 || e.row >= rows || e.col < 0 || e.col >= cols) {
        throw Error("lazy allocation: the cost model priced (" + std::to_string(e.row) + ", " +
                    std::to_string(e.col) + "), outside the " + std::to_string(rows) + " x " +
                    std::to_string(cols) + " matrix");
      }
      char& known = out.exact[static_cast<std::size_t>(key(e.row, e.col))];
      if (known) continue;  // priced before (a row answered twice): the first answer stands
      known = 1;
      const double bound = current(e.row, e.col);
      if (!(e.cost >= bound - 1e-9 * std::max(1.0, std::abs(bound)))) {
        throw Error("lazy allocation: the cost model's lower bound " + std::to_string(bound) + " of (" +
                    std::to_string(e.row) + ", " + std::to_string(e.col) + ") is above its cost " +
                    std::to_string(e.cost) + " (not admissible)");
      }
      raises.push_back({e.row, e.col, std::max(e.cost, bound)});
      if (e.plan) plans.emplace(key(e.row, e.col), std::move(*e.plan));
    }
    for (const MatrixCell& cell : needed) {
      if (!out.exact[static_cast<std::size_t>(key(cell.row, cell.col))]) {
        throw Error("lazy allocation: the cost model did not price (" + std::to_string(cell.row) + ", " +
                    std::to_string(cell.col) + ")");
      }
    }
    raise(raises, needed);
  }

  // Assigned pairs whose path was dropped on the way: plan them again (deterministic planners give
  // the same path and cost; a time-limited one may not, and its new path is the one driven).
  std::vector<MatrixCell> replan;
  for (int r = 0; r < rows; ++r) {
    const int c = out.assignment[r];
    if (c >= 0 && plans.count(key(r, c)) == 0 && dropped.count(key(r, c)) == 1) replan.push_back({r, c});
  }
  if (!replan.empty()) {
    CostBatch batch = model_.evaluate(starts, goals, replan, robotRadius);
    out.queries += batch.queries;
    out.failures += batch.failures;
    out.planningTime += batch.planningTime;
    for (PricedEntry& e : batch.entries) {
      if (e.row >= 0 && e.row < rows && e.plan && out.assignment[e.row] == e.col) {
        plans[key(e.row, e.col)] = std::move(*e.plan);
      }
    }
  }
  out.plans.resize(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) {
    if (out.assignment[r] < 0) continue;
    auto it = plans.find(key(r, out.assignment[r]));
    if (it != plans.end()) out.plans[r] = std::move(it->second);
  }
  out.costs = solver.takeCosts();
  return out;
}

}  // namespace rbso
