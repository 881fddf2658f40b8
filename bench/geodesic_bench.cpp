// The geodesic planner (navigation mesh + Polyanya). Reported:
// - BM_GeodesicStructure: building a radius' structure (FreeSpace and mesh) on the paper map with a
//   fresh planner, per circle_segments; counters vertices, triangles.
// - BM_GeodesicCostMatrix: one 20 x 20 cost matrix on the paper map (20 rows) with the mesh
//   built; new robot and goal positions every iteration (`fresh_points`) or the same (`warm`).
// - BM_GeodesicFirstQuery/<map>/<segments>: a fresh planner's first query (structure build + search)
//   on real maps (maps/real), between two free points drawn with a fixed seed (segments 0: the
//   default circle_segments; 64 and 32 on the 194 x 194 maps show what coarser corners save); `reference`
//   variants run the visibility-graph planner this one replaced (tests/support) on the same query, in the
//   same process, for the ratio.
// - BM_GeodesicLaterQueries/<map>: 200 queries between free points (fixed seed) on a built mesh;
//   counters median_ms and p90_ms per query.
// - BM_GeodesicMatrix1000: rows of the 1,000 x 1,000 cost matrix on maps/swarm-1000-map.yaml (robots
//   and goals drawn with a fixed seed): 20 rows with planRows on 2 threads, and the whole matrix
//   extrapolated from them (matrix_s; the full matrix takes minutes, too long for a benchmark run).
#include "paper_world.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"
#include "rbso/planning/geodesic_planner.hpp"
#include "visibility_graph_planner.hpp"

#include <algorithm>

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <type_traits>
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

void BM_GeodesicStructure(benchmark::State& state) {
  const rbso::CollisionWorld collision(paperWorld());
  const int segments = static_cast<int>(state.range(0));
  rbso::NavMeshStats stats;
  for (auto _ : state) {
    rbso::GeodesicPlanner planner(context(collision, segments));
    stats = planner.meshStats(kRadius);
    benchmark::DoNotOptimize(stats.triangles);
  }
  state.counters["vertices"] = stats.vertices;
  state.counters["triangles"] = stats.triangles;
}
BENCHMARK(BM_GeodesicStructure)->Arg(32)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);

void costMatrix(benchmark::State& state, bool warm) {
  const rbso::World& world = paperWorld();
  const rbso::CollisionWorld collision(world);
  rbso::GeodesicPlanner planner(context(collision, rbso::GeodesicParams{}.circleSegments));
  planner.meshStats(kRadius);  // builds the mesh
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
      // Kept by name: a range-for over .front() of the temporary would read freed memory.
      const auto rows = planner.planRows({{r}, goals, kRadius}, rbso::StopCondition{});
      for (const rbso::PlanResult& result : rows.front()) {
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

// ---- real maps ----

struct RealMap {
  const char* file;  // under maps/real
  double radius;
};
const RealMap kRealMaps[] = {
    {"movingai/lak303d.map", 0.3},
    {"movingai/lak503d.map", 0.3},
    {"movingai/warehouse-10-20-10-2-1.map", 0.3},
    {"movingai/room-64-64-8.map", 0.3},
    {"movingai/den312d.map", 0.3},
    {"movingai/arena.map", 0.3},
    {"movingai/maze-128-128-10.map", 0.3},
    {"ros/100by100_10.yaml", 0.1},
};

const rbso::World& realWorld(std::size_t i) {
  static std::map<std::size_t, rbso::World> worlds;
  auto it = worlds.find(i);
  if (it == worlds.end()) {
    it = worlds.emplace(i, rbso::loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/real/" + kRealMaps[i].file))
             .first;
  }
  return it->second;
}

std::vector<Vec2> freePoints(const rbso::World& world, int count, double radius, std::uint64_t seed) {
  rbso::Rng rng(seed);
  return rbso::sampleFreePoints(world, count, radius, 0.0, rng);
}

template <class Planner>
void firstQuery(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  const rbso::World& world = realWorld(i);
  const double r = kRealMaps[i].radius;
  const int segments =
      state.range(1) > 0 ? static_cast<int>(state.range(1)) : rbso::GeodesicParams{}.circleSegments;
  const rbso::CollisionWorld collision(world);
  const std::vector<Vec2> q = freePoints(world, 2, r, 1);
  double length = 0.0;
  for (auto _ : state) {
    Planner planner = [&] {
      if constexpr (std::is_same_v<Planner, rbso::GeodesicPlanner>) {
        return rbso::GeodesicPlanner(context(collision, segments));
      } else {
        return rbso::reference::VisibilityGraphPlanner(collision);
      }
    }();
    length = planner.plan({q[0], q[1], r}, rbso::StopCondition{}).length;
  }
  state.counters["length"] = length;
  state.SetLabel(kRealMaps[i].file);
}

// Arguments: the map (kRealMaps), and circle_segments (0: the default).
void BM_GeodesicFirstQuery(benchmark::State& state) { firstQuery<rbso::GeodesicPlanner>(state); }
BENCHMARK(BM_GeodesicFirstQuery)
    ->ArgsProduct({benchmark::CreateDenseRange(0, 7, 1), {0}})
    ->Unit(benchmark::kMillisecond);
// The price of the polygonised corners: the 194 x 194 maps with coarser circles.
BENCHMARK(BM_GeodesicFirstQuery)->ArgsProduct({{0, 1}, {64, 32}})->Unit(benchmark::kMillisecond);
void BM_GeodesicFirstQueryReference(benchmark::State& state) {
  firstQuery<rbso::reference::VisibilityGraphPlanner>(state);
}
BENCHMARK(BM_GeodesicFirstQueryReference)
    ->Args({0, 0})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void BM_GeodesicLaterQueries(benchmark::State& state) {
  const std::size_t i = static_cast<std::size_t>(state.range(0));
  const rbso::World& world = realWorld(i);
  const double r = kRealMaps[i].radius;
  const rbso::CollisionWorld collision(world);
  rbso::GeodesicPlanner planner(context(collision, rbso::GeodesicParams{}.circleSegments));
  planner.meshStats(r);
  const std::vector<Vec2> points = freePoints(world, 400, r, 2);
  std::vector<double> ms;
  for (auto _ : state) {
    ms.clear();
    for (std::size_t k = 0; k + 1 < points.size(); k += 2) {
      const auto t0 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(planner.plan({points[k], points[k + 1], r}, rbso::StopCondition{}).length);
      ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
  state.SetLabel(kRealMaps[i].file);
}
BENCHMARK(BM_GeodesicLaterQueries)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_GeodesicMatrix1000(benchmark::State& state) {
  const rbso::World world = rbso::loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/swarm-1000-map.yaml");
  const rbso::CollisionWorld collision(world);
  rbso::PlannerContext c = context(collision, rbso::GeodesicParams{}.circleSegments);
  c.params.push_back({"threads", "2", {}});
  rbso::GeodesicPlanner planner(c);
  const auto build0 = std::chrono::steady_clock::now();
  planner.meshStats(kRadius);
  const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - build0).count();
  std::vector<Vec2> robots = freePoints(world, 1000, kRadius, 3);
  const std::vector<Vec2> goals = freePoints(world, 1000, kRadius, 4);
  robots.resize(20);
  int solved = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    solved = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& row : planner.planRows({robots, goals, kRadius}, rbso::StopCondition{})) {
      for (const rbso::PlanResult& result : row) solved += result.solved() ? 1 : 0;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  state.counters["solved"] = solved;
  state.counters["structure_s"] = build;
  state.counters["matrix_s"] = seconds * 1000.0 / 20.0;
}
BENCHMARK(BM_GeodesicMatrix1000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
