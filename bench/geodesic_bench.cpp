// The geodesic planner on the paper map (maps/paper-map.yaml: 1000 x 1000, 20 rectangles of side
// 40-160, gaps >= 30), robot radius 5, FCL collision world. Reported:
// - BM_GeodesicGraphBuild: building a radius' visibility graph (FreeSpace included) with a fresh
//   planner, per circle_segments; counters vertices, edges, candidate_pairs (passed the tangency
//   test).
// - BM_GeodesicCostMatrix: one 20 x 20 cost matrix (20 planMany rows) with the graph already built
//   (the mission keeps one planner); every iteration takes new robot and goal positions, so the
//   points' links are computed as in a real iteration (ms_per_matrix). Its `warm` variant repeats
//   the same positions (links cached).
#include "paper_world.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/map_generator.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"
#include "rbso/planning/geodesic_planner.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <vector>

namespace {

using rbso::Vec2;

constexpr double kRadius = 5.0;
constexpr int kRobots = 20;

using rbso::bench::paperWorld;

rbso::PlannerContext context(const rbso::CollisionChecker& collision, int circleSegments) {
  rbso::PlannerContext c;
  c.collision = &collision;
  c.params = {{"circle_segments", std::to_string(circleSegments), {}}};
  return c;
}

void BM_GeodesicGraphBuild(benchmark::State& state) {
  const rbso::CollisionWorld collision(paperWorld());
  const int segments = static_cast<int>(state.range(0));
  rbso::VisibilityGraphStats stats;
  for (auto _ : state) {
    rbso::GeodesicPlanner planner(context(collision, segments));
    stats = planner.graphStats(kRadius);
    benchmark::DoNotOptimize(stats.edges);
  }
  state.counters["vertices"] = stats.vertices;
  state.counters["edges"] = stats.edges;
  state.counters["candidate_pairs"] = stats.candidatePairs;
}
BENCHMARK(BM_GeodesicGraphBuild)->Arg(32)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void costMatrix(benchmark::State& state, bool warm) {
  const rbso::World& world = paperWorld();
  const rbso::CollisionWorld collision(world);
  rbso::GeodesicPlanner planner(context(collision, rbso::GeodesicParams{}.circleSegments));
  planner.graphStats(kRadius);  // builds the graph
  rbso::Rng rng(7);
  std::vector<Vec2> robots = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
  std::vector<Vec2> goals = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
  int solved = 0;
  double length = 0.0;
  double seconds = 0.0;
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      robots = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
      goals = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
      state.ResumeTiming();
    }
    const auto t0 = std::chrono::steady_clock::now();
    solved = 0;
    length = 0.0;
    for (const Vec2& r : robots) {
      for (const rbso::PlanResult& result : planner.planMany({r, r, kRadius}, goals, rbso::StopCondition{})) {
        solved += result.solved() ? 1 : 0;
        length += result.length;
      }
    }
    benchmark::DoNotOptimize(length);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["ms_per_matrix"] = 1e3 * seconds / static_cast<double>(state.iterations());
  state.counters["solved"] = solved;
  state.counters["mean_length"] = length / (kRobots * kRobots);
}

void BM_GeodesicCostMatrix(benchmark::State& state, bool warm) { costMatrix(state, warm); }
BENCHMARK_CAPTURE(BM_GeodesicCostMatrix, fresh_points, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GeodesicCostMatrix, warm, true)->Unit(benchmark::kMillisecond);

}  // namespace
