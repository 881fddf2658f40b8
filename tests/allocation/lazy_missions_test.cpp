// Lazy against full allocation in whole paper missions (seeds 1-20, bug, geodesic and prm): the
// same captures and steps, or, where the runs part, an exact tie at the iteration where they part
// (the same inputs, two assignments of equal total under the full matrix). Before that point every
// lazy assignment is optimal for the full planned matrix, and its matrix holds planned costs where
// marked exact and the documented bound elsewhere: the straight-line distance, or the planner's
// length bound (Bug2: Planner::lengthBounds) where the allocator refined it, never above the full
// evaluation's cost.

#include "rbso/allocation/hungarian.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace rbso {
namespace {

struct Traced {
  RunRecord record;
  std::vector<IterationRecord> iterations;
  std::vector<CostMatrix> lengthBounds;  // per iteration: the planner's bound of every pair
};

Traced runPaper(const std::string& planner, int seed, const std::string& evaluation) {
  const std::string path = std::string(RBSO_SOURCE_DIR) + "/maps/paper.yaml";
  const SourceLocation here{"test", 0};
  MissionSetup mission(loadScenario(path, {{"planner.name", planner, here},
                                           {"seed", std::to_string(seed), here},
                                           {"allocation.evaluation", evaluation, here}}));
  Traced out;
  MissionOptions options;
  options.recordTrajectory = false;
  options.onIteration = [&](const IterationRecord& it) { out.iterations.push_back(it); };
  out.record = mission.run(options);
  const double r = mission.scenario().swarm.radius;
  for (const IterationRecord& it : out.iterations) {
    std::vector<PlanRequest> requests;
    for (const Vec2& p : it.positions) {
      for (const Vec2& g : it.goals) requests.push_back({p, g, r});
    }
    const std::vector<double> b = mission.planner().lengthBounds(requests);
    CostMatrix m(static_cast<int>(it.positions.size()), static_cast<int>(it.goals.size()));
    m.values = b;
    out.lengthBounds.push_back(std::move(m));
  }
  return out;
}

double total(const CostMatrix& costs, const std::vector<int>& assignment) {
  return assignmentCost(costs, assignment);
}

class LazyMissions : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(LazyMissions, SameCapturesAsTheFullEvaluationOrAnExactTie) {
  const auto& [planner, block] = GetParam();
  for (int seed = 5 * block + 1; seed <= 5 * block + 5; ++seed) {
    SCOPED_TRACE(planner + ", seed " + std::to_string(seed));
    const Traced lazy = runPaper(planner, seed, "lazy");
    const Traced full = runPaper(planner, seed, "full");
    ASSERT_FALSE(lazy.iterations.empty());
    const std::size_t common = std::min(lazy.iterations.size(), full.iterations.size());
    std::size_t parted = common;
    long long lazyQueries = 0, fullQueries = 0;  // over the iterations with the same inputs
    for (std::size_t k = 0; k < common; ++k) {
      const IterationRecord& l = lazy.iterations[k];
      const IterationRecord& f = full.iterations[k];
      lazyQueries += l.queries;
      fullQueries += f.queries;
      ASSERT_EQ(l.positions, f.positions) << "iteration " << k;
      ASSERT_EQ(l.goals, f.goals) << "iteration " << k;
      const int n = l.costs.rows, m = l.costs.cols;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < m; ++j) {
          const double straight = (l.goals[j] - l.positions[i]).norm();
          const double refined = std::max(straight, lazy.lengthBounds[k](i, j));
          ASSERT_LE(refined, f.costs(i, j) * (1 + 1e-12));  // admissible
          if (l.exact[static_cast<std::size_t>(i) * m + j]) {
            ASSERT_NEAR(l.costs(i, j), f.costs(i, j), 1e-9 * std::max(1.0, f.costs(i, j)));
          } else if (l.costs(i, j) != straight) {
            ASSERT_EQ(l.costs(i, j), refined);
          }
        }
        if (l.assignment[i] >= 0) {
          ASSERT_TRUE(l.exact[static_cast<std::size_t>(i) * m + l.assignment[i]]);
        }
      }
      // Optimal for the full matrix: the full run's total, solved independently of the lazy run.
      const double optimum = total(f.costs, f.assignment);
      ASSERT_NEAR(total(f.costs, l.assignment), optimum, 1e-9 * std::max(1.0, optimum)) << "iteration " << k;
      ASSERT_NEAR(optimum, total(f.costs, solveHungarian(f.costs)), 1e-9 * std::max(1.0, optimum));
      if (l.assignment != f.assignment) {
        parted = k;  // an exact tie: both optimal, the runs go on differently from here
        break;
      }
    }
    if (parted == common) {
      EXPECT_EQ(lazy.iterations.size(), full.iterations.size());
      EXPECT_EQ(lazy.record.steps, full.record.steps);
      ASSERT_EQ(lazy.record.captures.size(), full.record.captures.size());
      for (std::size_t c = 0; c < lazy.record.captures.size(); ++c) {
        EXPECT_EQ(lazy.record.captures[c].step, full.record.captures[c].step);
        EXPECT_EQ(lazy.record.captures[c].target, full.record.captures[c].target);
        EXPECT_EQ(lazy.record.captures[c].robot, full.record.captures[c].robot);
      }
    } else {
      std::printf("[ tie      ] %s seed %d: runs part at iteration %zu on an exact tie\n", planner.c_str(),
                  seed, parted);
    }
    EXPECT_LE(lazyQueries, fullQueries);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperSeeds, LazyMissions,
                         ::testing::Combine(::testing::Values("bug", "geodesic", "prm"),
                                            ::testing::Range(0, 4)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_seeds" +
                                  std::to_string(5 * std::get<1>(info.param) + 1) + "to" +
                                  std::to_string(5 * std::get<1>(info.param) + 5);
                         });

}  // namespace
}  // namespace rbso
