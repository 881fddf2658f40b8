// DynamicHungarian (warm re-solves when costs rise) and LazyAllocator (exact allocation that plans
// only what an optimal assignment on lower bounds keeps using), against independent computations:
// brute force on small matrices, the cold solver on larger ones, and the full evaluation.

#include "rbso/allocation/dynamic_hungarian.hpp"
#include "rbso/allocation/hungarian.hpp"
#include "rbso/allocation/lazy_allocator.hpp"

#include "assignment_checks.hpp"

#include "rbso/core/allocator.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace rbso {
namespace {

using testutil::bruteForceOptimum;
using testutil::isValidAssignment;

double tolerance(double optimum) { return 1e-9 * std::max(1.0, std::abs(optimum)); }

// Entries from one of four families: uniform, small integers (many ties), a few distinct values
// (ties everywhere), path lengths with unreachable penalties (1000 x a 1000 x 1000 map's diagonal).
double drawCost(int family, Rng& rng) {
  const double penalty = 1000.0 * std::hypot(1000.0, 1000.0);
  switch (family % 4) {
    case 0:
      return rng.uniform(0.0, 1000.0);
    case 1:
      return static_cast<double>(rng.index(5));
    case 2:
      return rng.uniform() < 0.5 ? 10.0 : 20.0;
    default: {
      const double d = rng.uniform(0.0, 1414.0);
      return rng.uniform() < 0.2 ? penalty + d : d;
    }
  }
}

CostMatrix randomMatrix(int rows, int cols, int family, Rng& rng) {
  CostMatrix m(rows, cols);
  for (double& x : m.values) x = drawCost(family, rng);
  return m;
}

int drawSide(Rng& rng, int most) { return 1 + static_cast<int>(rng.index(static_cast<std::uint64_t>(most))); }

TEST(DynamicHungarian, ColdSolveMatchesBruteForceOnSmallMatrices) {
  Rng rng(11001);
  for (int trial = 0; trial < 1500; ++trial) {
    const int rows = drawSide(rng, 7), cols = drawSide(rng, 7);
    const CostMatrix m = randomMatrix(rows, cols, trial, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols));
    const std::vector<int> assignment = DynamicHungarian(m).assignment();
    ASSERT_TRUE(isValidAssignment(m, assignment));
    const double optimum = bruteForceOptimum(m);
    ASSERT_NEAR(assignmentCost(m, assignment), optimum, tolerance(optimum));
  }
}

// The duals stay feasible and tight on the assignment; the row form equals the entry form, and
// both equal the cost less the duals.
void expectFeasibleTightDuals(const DynamicHungarian& solver, const CostMatrix& m,
                              const std::vector<int>& assignment, double optimum) {
  std::vector<double> reduced, u, v;
  solver.duals(u, v);
  ASSERT_EQ(static_cast<int>(u.size()), m.rows);
  ASSERT_EQ(static_cast<int>(v.size()), m.cols);
  for (int r = 0; r < m.rows; ++r) {
    solver.reducedCosts(r, reduced);
    ASSERT_EQ(static_cast<int>(reduced.size()), m.cols);
    for (int c = 0; c < m.cols; ++c) {
      ASSERT_EQ(reduced[c], solver.reducedCost(r, c));
      ASSERT_EQ(reduced[c], m(r, c) - u[r] - v[c]);
      ASSERT_GE(reduced[c], -tolerance(m(r, c))) << "(" << r << ", " << c << ")";
    }
    if (assignment[r] >= 0) {
      ASSERT_NEAR(reduced[assignment[r]], 0.0, tolerance(optimum));
    }
  }
}

// Rounds of raises as lazy allocation makes them (the assigned entries, sometimes by 0, and a few
// others), each checked against `optimumOf` the raised matrix, with the duals.
template <typename Optimum>
void raiseAndCheck(DynamicHungarian& solver, CostMatrix& m, int family, int rounds, Rng& rng,
                   const Optimum& optimumOf) {
  for (int round = 0; round < rounds; ++round) {
    std::vector<CostRaise> raises;
    const std::vector<int> assigned = solver.assignment();
    for (int r = 0; r < m.rows; ++r) {
      if (assigned[r] >= 0 && rng.uniform() < 0.6) {
        const double by = rng.uniform() < 0.2 ? 0.0 : drawCost(family, rng);
        raises.push_back({r, assigned[r], m(r, assigned[r]) + by});
      }
      const int c = static_cast<int>(rng.index(static_cast<std::uint64_t>(m.cols)));
      raises.push_back({r, c, m(r, c) + rng.uniform(0.0, 50.0)});
    }
    for (const CostRaise& u : raises) m(u.row, u.col) = std::max(m(u.row, u.col), u.cost);
    // Two raises of one entry: the larger must be applied last (costs only rise).
    std::vector<CostRaise> ordered;
    for (const CostRaise& u : raises) ordered.push_back({u.row, u.col, m(u.row, u.col)});
    solver.raise(ordered);
    const std::vector<int> assignment = solver.assignment();
    ASSERT_TRUE(isValidAssignment(m, assignment));
    EXPECT_EQ(solver.costs().values, m.values);
    const double optimum = optimumOf(m);
    ASSERT_NEAR(assignmentCost(m, assignment), optimum, tolerance(optimum)) << "round " << round;
    expectFeasibleTightDuals(solver, m, assignment, optimum);
  }
}

TEST(DynamicHungarian, StaysOptimalWhileEntriesRise) {
  Rng rng(11002);
  for (int trial = 0; trial < 400; ++trial) {
    const bool small = trial % 2 == 0;
    const int rows = drawSide(rng, small ? 7 : 40), cols = drawSide(rng, small ? 7 : 40);
    CostMatrix m = randomMatrix(rows, cols, trial, rng);
    DynamicHungarian solver(m);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols));
    raiseAndCheck(solver, m, trial, 6, rng, [&](const CostMatrix& now) {
      return small ? bruteForceOptimum(now) : assignmentCost(now, solveHungarian(now));
    });
    const CostMatrix taken = solver.takeCosts();  // square (no padding) and rectangular alike
    EXPECT_EQ(taken.rows, rows);
    EXPECT_EQ(taken.values, m.values);
    EXPECT_TRUE(solver.costs().values.empty());
  }
}

// From 128 columns on, the searches scan every column, and switch to the list of the remaining
// ones once a third is settled (augmenting_path.hpp): against the plain solver, cold and through
// raises, square and not.
TEST(DynamicHungarian, LargeProblemsAreOptimalColdAndThroughRaises) {
  Rng rng(11004);
  for (int trial = 0; trial < 16; ++trial) {
    const int rows = 120 + static_cast<int>(rng.index(140));
    const int cols = trial % 4 == 0 ? rows : 120 + static_cast<int>(rng.index(140));
    CostMatrix m = randomMatrix(rows, cols, trial, rng);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols));
    DynamicHungarian solver(m);
    const std::vector<int> assignment = solver.assignment();
    ASSERT_TRUE(isValidAssignment(m, assignment));
    const double optimum = assignmentCost(m, solveHungarian(m));
    ASSERT_NEAR(assignmentCost(m, assignment), optimum, tolerance(optimum));
    expectFeasibleTightDuals(solver, m, assignment, optimum);
    raiseAndCheck(solver, m, trial, 3, rng,
                  [](const CostMatrix& now) { return assignmentCost(now, solveHungarian(now)); });
  }
}

TEST(DynamicHungarian, RefusesFallingOutOfRangeAndNonFiniteUpdates) {
  const CostMatrix m(3, 4, 5.0);
  DynamicHungarian solver(m);
  EXPECT_THROW(solver.raise({{0, 0, 4.0}}), Error);  // costs may only rise
  EXPECT_THROW(solver.raise({{3, 0, 9.0}}), Error);
  EXPECT_THROW(solver.raise({{0, 4, 9.0}}), Error);
  EXPECT_THROW(solver.raise({{0, 0, std::nan("")}}), Error);
  EXPECT_THROW(solver.raise({{0, 0, 1e301}}), Error);
  EXPECT_THROW(solver.raise({{0, 0, 7.0}, {1, 1, 6.0}, {0, 0, 6.0}}),
               Error);                         // above 5, below the 7 before it
  EXPECT_EQ(solver.costs().values, m.values);  // nothing applied
  solver.raise({{0, 0, 6.0}, {0, 0, 7.0}});    // twice in one call, rising: the last stands
  EXPECT_EQ(solver.costs()(0, 0), 7.0);
  CostMatrix bad(2, 2, 1.0);
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(DynamicHungarian{bad}, Error);
}

// A cost model with a hidden true matrix and random admissible bounds; it prices asked cells
// (and, when `wholeRows`, the whole rows asked, as a row-search planner does) and counts them.
// With `refines`, it also offers the tighter bounds `refined` (CostModel::refinedBounds).
class HiddenCosts final : public CostModel {
 public:
  CostMatrix truth, bounds, refined;
  bool wholeRows = false;
  bool refines = false;
  std::set<std::pair<int, int>> priced;
  std::set<std::pair<int, int>> refinedAsked;

  bool refinesBounds() const override { return refines; }
  std::vector<double> refinedBounds(const std::vector<Vec2>&, const std::vector<Vec2>&,
                                    const std::vector<MatrixCell>& cells, double) override {
    std::vector<double> out;
    for (const MatrixCell& cell : cells) {
      EXPECT_TRUE(refinedAsked.insert({cell.row, cell.col}).second) << "refined twice";
      EXPECT_EQ(priced.count({cell.row, cell.col}), 0u) << "refined after it was priced";
      out.push_back(refined(cell.row, cell.col));
    }
    return out;
  }

  CostTable costs(const std::vector<Vec2>& starts, const std::vector<Vec2>& goals, double) override {
    CostTable table;
    table.costs = truth;
    table.queries = static_cast<int>(starts.size() * goals.size());
    return table;
  }
  double lowerBound(const Vec2& start, const Vec2& goal, double) const override {
    return bounds(static_cast<int>(start.x()), static_cast<int>(goal.x()));
  }
  CostBatch evaluate(const std::vector<Vec2>&, const std::vector<Vec2>&, const std::vector<MatrixCell>& cells,
                     double) override {
    CostBatch batch;
    for (const MatrixCell& cell : cells) {
      if (wholeRows) {
        for (int c = 0; c < truth.cols; ++c) add(batch, cell.row, c);
      } else {
        add(batch, cell.row, cell.col);
      }
    }
    return batch;
  }

 private:
  void add(CostBatch& batch, int r, int c) {
    ++batch.queries;
    priced.insert({r, c});
    PlanResult plan;
    plan.status = PlanStatus::ExactSolution;
    plan.length = truth(r, c);
    plan.path = {{static_cast<double>(r), 0.0}, {static_cast<double>(c), 1.0}};
    batch.entries.push_back({r, c, truth(r, c), plan});
  }
};

// A model with the same matrices and no record of what was asked.
HiddenCosts sameCosts(const HiddenCosts& m) {
  HiddenCosts fresh;
  fresh.truth = m.truth;
  fresh.bounds = m.bounds;
  fresh.refined = m.refined;
  fresh.wholeRows = m.wholeRows;
  fresh.refines = m.refines;
  return fresh;
}

// Two allocations are the same, counts included (not the times).
void expectSameAllocation(const Allocation& a, const Allocation& b) {
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_EQ(a.costs.values, b.costs.values);
  EXPECT_EQ(a.exact, b.exact);
  EXPECT_EQ(a.bounds, b.bounds);
  EXPECT_EQ(a.rounds, b.rounds);
  EXPECT_EQ(a.queries, b.queries);
  ASSERT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t r = 0; r < a.plans.size(); ++r) {
    ASSERT_EQ(a.plans[r].has_value(), b.plans[r].has_value()) << r;
    if (a.plans[r]) {
      EXPECT_EQ(a.plans[r]->path, b.plans[r]->path) << r;
    }
  }
}

// The robots' and goals' "positions" only carry their indices to HiddenCosts::lowerBound.
std::vector<Vec2> indices(int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) points.emplace_back(static_cast<double>(i), 0.0);
  return points;
}

TEST(LazyAllocator, EqualsTheFullEvaluationOn2000RandomMatrices) {
  Rng rng(11003);
  for (int trial = 0; trial < 2000; ++trial) {
    const int rows = drawSide(rng, trial % 10 == 0 ? 60 : 25),
              cols = drawSide(rng, trial % 10 == 0 ? 60 : 25);
    HiddenCosts model;
    model.truth = randomMatrix(rows, cols, trial, rng);
    model.wholeRows = trial % 3 == 0;
    model.bounds = CostMatrix(rows, cols);
    for (int k = 0; k < rows * cols; ++k) {
      // Admissible bounds: the truth itself, a fraction of it (ties kept where the truth ties), or 0.
      const double t = model.truth.values[k];
      const double u = rng.uniform();
      model.bounds.values[k] = u < 0.2 ? t : u < 0.9 ? t * (trial % 2 ? 0.5 : rng.uniform(0.0, 1.0)) : 0.0;
    }
    // Half the trials refine: a bound between the plain bound and the truth (the truth itself,
    // the plain bound, or anything between), as Bug2's length bound is.
    model.refines = trial % 4 >= 2;
    model.refined = model.bounds;
    for (int k = 0; k < rows * cols; ++k) {
      const double b = model.bounds.values[k], t = model.truth.values[k], u = rng.uniform();
      model.refined.values[k] = u < 0.5 ? t : u < 0.7 ? b : b + rng.uniform() * (t - b);
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(rows) + " x " +
                 std::to_string(cols) + (model.refines ? ", refining" : ""));
    HungarianAssigner hungarian;
    const Allocation full = FullAllocator(model, hungarian).allocate(indices(rows), indices(cols), 1.0);
    // Refining nothing ahead, so that what the model was asked is what the rounds asked.
    const Allocation lazy =
        LazyAllocator(model, RefineAhead::Off).allocate(indices(rows), indices(cols), 1.0);
    ASSERT_TRUE(isValidAssignment(model.truth, lazy.assignment));
    if (model.refines) {
      // Refining each row's next batch ahead changes nothing but which calls computed a bound (and
      // computes none twice, nor one already planned: HiddenCosts checks).
      HiddenCosts again = sameCosts(model);
      const Allocation ahead =
          LazyAllocator(again, RefineAhead::Everything).allocate(indices(rows), indices(cols), 1.0);
      expectSameAllocation(lazy, ahead);
      EXPECT_GE(again.refinedAsked.size(), model.refinedAsked.size());
      for (const auto& cell : model.refinedAsked) EXPECT_EQ(again.refinedAsked.count(cell), 1u);
    }
    const double optimum = assignmentCost(model.truth, full.assignment);
    ASSERT_NEAR(assignmentCost(model.truth, lazy.assignment), optimum, tolerance(optimum));
    // What the assigner saw: the truth where priced, the (refined where asked) bound elsewhere;
    // assigned entries priced, and with a refining model refined first.
    EXPECT_EQ(lazy.bounds, static_cast<int>(model.refinedAsked.size()));
    if (!model.refines) {
      EXPECT_EQ(lazy.bounds, 0);
    }
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const bool exact = lazy.exact[static_cast<std::size_t>(r) * cols + c] != 0;
        const bool refined = model.refinedAsked.count({r, c}) == 1;
        ASSERT_EQ(exact, model.priced.count({r, c}) == 1) << r << ", " << c;
        const double bound = refined ? std::max(model.bounds(r, c), model.refined(r, c)) : model.bounds(r, c);
        ASSERT_EQ(lazy.costs(r, c), exact ? model.truth(r, c) : bound) << r << ", " << c;
        if (model.refines && exact && !model.wholeRows) {
          ASSERT_TRUE(refined) << r << ", " << c;
        }
      }
      if (lazy.assignment[r] >= 0) {
        ASSERT_TRUE(lazy.exact[static_cast<std::size_t>(r) * cols + lazy.assignment[r]]);
        ASSERT_TRUE(lazy.plans[r].has_value());  // the plan behind the assigned cost is handed over
        EXPECT_EQ(lazy.plans[r]->path.back().x(), lazy.assignment[r]);
      } else {
        EXPECT_FALSE(lazy.plans[r].has_value());
      }
    }
    EXPECT_GE(lazy.rounds, 1);
    // Every cell at most once, plus the re-plans of assigned pairs whose paths were dropped (a
    // row each for a row-answering model).
    EXPECT_LE(static_cast<int>(model.priced.size()), rows * cols);
    EXPECT_LE(lazy.queries, rows * cols + (model.wholeRows ? rows * cols : rows));
  }
}

// Refining ahead on a second thread while the solver re-solves (the default) stops at whatever
// point the re-solve ends, and must leave the allocation as it is without (run under TSan too).
TEST(LazyAllocator, RefiningAheadWhileSolvingChangesNothing) {
  Rng rng(11005);
  const std::size_t budget = threadBudget();
  setThreadBudget(2);
  for (int trial = 0; trial < 12; ++trial) {
    const int rows = 150 + static_cast<int>(rng.index(60)), cols = 150 + static_cast<int>(rng.index(60));
    HiddenCosts model;
    model.truth = randomMatrix(rows, cols, trial % 2 == 0 ? 0 : 3, rng);
    model.bounds = model.truth;
    model.refined = model.truth;
    for (int k = 0; k < rows * cols; ++k) {
      model.bounds.values[k] *= 0.3 * rng.uniform();
      model.refined.values[k] =
          model.bounds.values[k] + rng.uniform() * (model.truth.values[k] - model.bounds.values[k]);
    }
    model.refines = true;
    SCOPED_TRACE("trial " + std::to_string(trial));
    HiddenCosts again = sameCosts(model);
    const Allocation off = LazyAllocator(model, RefineAhead::Off).allocate(indices(rows), indices(cols), 1.0);
    const Allocation ahead =
        LazyAllocator(again, RefineAhead::WhileSolving).allocate(indices(rows), indices(cols), 1.0);
    expectSameAllocation(off, ahead);
    for (const auto& cell : model.refinedAsked) EXPECT_EQ(again.refinedAsked.count(cell), 1u);
  }
  setThreadBudget(budget);
}

TEST(LazyAllocator, PricesOnlyTheAssignedPairsWhenTheBoundsAreTight) {
  Rng rng(11004);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = drawSide(rng, 40), cols = drawSide(rng, 40);
    HiddenCosts model;
    model.truth = randomMatrix(rows, cols, 0, rng);
    model.bounds = model.truth;  // tight, though the model does not claim them exact
    const Allocation lazy = LazyAllocator(model).allocate(indices(rows), indices(cols), 1.0);
    EXPECT_EQ(lazy.queries, std::min(rows, cols));
    EXPECT_EQ(lazy.rounds, 2);  // solve, price the assignment, confirm it
    EXPECT_NEAR(assignmentCost(model.truth, lazy.assignment),
                assignmentCost(model.truth, solveHungarian(model.truth)), 1e-9 * rows * 1000);
  }
}

TEST(LazyAllocator, PricesNothingWhenTheBoundsAreTheCosts) {
  class Exact final : public CostModel {
   public:
    CostTable costs(const std::vector<Vec2>&, const std::vector<Vec2>&, double) override {
      throw Error("costs() must not be called");
    }
    bool boundIsExact() const override { return true; }
    CostBatch evaluate(const std::vector<Vec2>&, const std::vector<Vec2>&, const std::vector<MatrixCell>&,
                       double) override {
      throw Error("evaluate() must not be called");
    }
  } model;
  const std::vector<Vec2> starts = {{0, 0}, {10, 0}, {20, 0}}, goals = {{21, 0}, {1, 0}, {11, 0}};
  const Allocation a = LazyAllocator(model).allocate(starts, goals, 1.0);
  EXPECT_EQ(a.assignment, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(a.queries, 0);
  EXPECT_EQ(a.rounds, 1);
  EXPECT_TRUE(std::all_of(a.exact.begin(), a.exact.end(), [](char e) { return e != 0; }));
}

TEST(LazyAllocator, RefusesARefinedBoundAboveTheCost) {
  HiddenCosts model;
  model.truth = CostMatrix(2, 2, 10.0);
  model.bounds = CostMatrix(2, 2, 1.0);
  model.refines = true;
  model.refined = CostMatrix(2, 2, 10.0);
  model.refined(0, 0) = model.refined(1, 1) = 12.0;  // above the truth: not admissible
  model.refined(0, 1) = model.refined(1, 0) = 20.0;
  EXPECT_THROW(LazyAllocator(model).allocate(indices(2), indices(2), 1.0), Error);
}

TEST(LazyAllocator, RefusesAModelThatLeavesAnAskedCellUnpriced) {
  class Forgetful final : public CostModel {
   public:
    CostTable costs(const std::vector<Vec2>&, const std::vector<Vec2>&, double) override { return {}; }
    CostBatch evaluate(const std::vector<Vec2>&, const std::vector<Vec2>&, const std::vector<MatrixCell>&,
                       double) override {
      return {};
    }
  } model;
  EXPECT_THROW(LazyAllocator(model).allocate({{0, 0}, {5, 5}}, {{1, 1}, {4, 4}}, 1.0), Error);
}

}  // namespace
}  // namespace rbso
