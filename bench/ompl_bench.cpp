// OMPL planners filling the path-length cost matrix of one RBSO iteration: 20 robots x 20 goals on the
// paper map (maps/paper-map.yaml: 1000 x 1000, 20 rectangles), robot radius 5, FCL collision world,
// every planner with the same per-query time limit (kTimeLimit).
// - ours: one planner for the mission, one planRows call (the path_length cost model);
//   first_ms is the first matrix (roadmaps are built during it), ms the second (structures kept).
// - naive: 400 plan() calls, each on a fresh planner with the same time limit (a fresh roadmap
//   planner gets the time limit for its roadmap too, as OMPL's PRM::solve would).
// Counters: *_ms wall time of one matrix, speedup = naive_ms / ms, *_ratio the mean over solved pairs
// of length / optimum (optimum: the geodesic planner, exact up to its corner polygons), *_solved the
// exact solutions of 400. The naive matrices take minutes (about 4 in all on 2 cores); select with
// --benchmark_filter (e.g. 'lazyprm/|spars').
#include "paper_world.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace {

using rbso::Vec2;
using Clock = std::chrono::steady_clock;

constexpr double kRadius = 5.0;
constexpr int kRobots = 20;
constexpr const char* kTimeLimit = "0.04";  // s per query

struct Scene {
  rbso::World world;
  std::unique_ptr<rbso::CollisionWorld> collision;
  std::vector<Vec2> robots;
  std::vector<Vec2> goals;
  std::vector<double> optimum;  // row-major; 0 when unknown
};

const Scene& scene() {
  static const Scene s = [] {
    Scene out;
    out.world = rbso::bench::paperWorld();
    out.collision = std::make_unique<rbso::CollisionWorld>(out.world);
    rbso::Rng rng(7);
    out.robots = rbso::sampleFreePoints(out.world, kRobots, kRadius, 0.0, rng);
    out.goals = rbso::sampleFreePoints(out.world, kRobots, kRadius, 0.0, rng);
    rbso::registerBuiltinPlanners();
    out.optimum.assign(static_cast<std::size_t>(kRobots) * kRobots, 0.0);
    if (rbso::plannerRegistry().has("geodesic")) {
      auto geodesic = rbso::plannerRegistry().create("geodesic", {out.collision.get(), {}, 1}, {"bench", 0},
                                                     "planner.name");
      for (int r = 0; r < kRobots; ++r) {
        const auto row = geodesic->planRows({{out.robots[r]}, out.goals, kRadius}, {}).front();
        for (int g = 0; g < kRobots; ++g) {
          if (row[g].solved()) out.optimum[static_cast<std::size_t>(r) * kRobots + g] = row[g].length;
        }
      }
    }
    return out;
  }();
  return s;
}

std::unique_ptr<rbso::Planner> makePlanner(const std::string& name, bool naive, std::uint64_t seed,
                                           const rbso::ParamEntries& extra = {}) {
  const Scene& s = scene();
  rbso::PlannerContext context{s.collision.get(), {{"time_limit", kTimeLimit, {}}}, seed};
  context.params.insert(context.params.end(), extra.begin(), extra.end());
  if (naive && (name == "prm" || name == "prmstar" || name == "lazyprm" || name == "lazyprmstar")) {
    context.params.push_back({"roadmap_time", kTimeLimit, {}});
    context.params.push_back({"roadmap_vertices", "100000000", {}});
  }
  return rbso::plannerRegistry().create(name, context, {"bench", 0}, "planner.name");
}

struct MatrixStats {
  double ms = 0.0;
  double ratio = 0.0;
  int solved = 0;
};

MatrixStats summarise(const std::vector<rbso::PlanResult>& results, double seconds) {
  const Scene& s = scene();
  MatrixStats st;
  st.ms = 1e3 * seconds;
  double sum = 0.0;
  int counted = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!results[i].solved()) continue;
    ++st.solved;
    if (s.optimum[i] > 0.0) {
      sum += results[i].length / s.optimum[i];
      ++counted;
    }
  }
  st.ratio = counted > 0 ? sum / counted : 0.0;
  return st;
}

MatrixStats oursMatrix(rbso::Planner& planner) {
  const Scene& s = scene();
  std::vector<rbso::PlanResult> all;
  const auto t0 = Clock::now();
  for (auto& row : planner.planRows({s.robots, s.goals, kRadius}, rbso::StopCondition{})) {
    for (auto& x : row) all.push_back(std::move(x));
  }
  return summarise(all, std::chrono::duration<double>(Clock::now() - t0).count());
}

MatrixStats naiveMatrix(const std::string& name) {
  const Scene& s = scene();
  std::vector<rbso::PlanResult> all;
  const auto t0 = Clock::now();
  std::uint64_t seed = 1;
  for (const Vec2& r : s.robots) {
    for (const Vec2& g : s.goals) {
      auto planner = makePlanner(name, true, seed++);
      all.push_back(planner->plan({r, g, kRadius}, rbso::StopCondition{}));
    }
  }
  return summarise(all, std::chrono::duration<double>(Clock::now() - t0).count());
}

void BM_OmplCostMatrix(benchmark::State& state, const char* name, bool withNaive,
                       rbso::ParamEntries extra = {}) {
  MatrixStats first, second, naive;
  for (auto _ : state) {
    auto planner = makePlanner(name, false, 1, extra);
    first = oursMatrix(*planner);
    second = oursMatrix(*planner);
    if (withNaive) naive = naiveMatrix(name);
  }
  state.counters["first_ms"] = first.ms;
  state.counters["ms"] = second.ms;
  state.counters["ratio"] = second.ratio;
  state.counters["solved"] = second.solved;
  if (withNaive) {
    state.counters["naive_ms"] = naive.ms;
    state.counters["naive_ratio"] = naive.ratio;
    state.counters["naive_solved"] = naive.solved;
    state.counters["speedup"] = naive.ms / second.ms;
    state.counters["speedup_first"] = naive.ms / first.ms;
  }
}

#define RBSO_OMPL_MATRIX(name, naive) \
  BENCHMARK_CAPTURE(BM_OmplCostMatrix, name, #name, naive)->Iterations(1)->Unit(benchmark::kMillisecond)
// The five, against naive per-pair planning.
RBSO_OMPL_MATRIX(prm, true);
RBSO_OMPL_MATRIX(prmstar, true);
RBSO_OMPL_MATRIX(lazyprmstar, true);
RBSO_OMPL_MATRIX(rrtstar, true);
RBSO_OMPL_MATRIX(rrtconnect, true);
// Other row strategies, ours only.
RBSO_OMPL_MATRIX(lazyprm, false);
RBSO_OMPL_MATRIX(spars, false);
RBSO_OMPL_MATRIX(spars2, false);
RBSO_OMPL_MATRIX(informedrrtstar, false);
RBSO_OMPL_MATRIX(fmt, false);
RBSO_OMPL_MATRIX(rrt, false);
RBSO_OMPL_MATRIX(kpiece1, false);
// RRT* tree rows by time only (the like-for-like comparison uses the defaults above).
BENCHMARK_CAPTURE(BM_OmplCostMatrix, rrtstar_time_only, "rrtstar", false, {{"iterations", "0", {}}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OmplCostMatrix, rrtstar_500_iterations, "rrtstar", false, {{"iterations", "500", {}}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
