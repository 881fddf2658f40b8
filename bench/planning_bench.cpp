// Bug planners filling the cost matrix of one RBSO iteration: 20 robots x 20 goals on the paper map
// (maps/paper-map.yaml: 1000 x 1000, 20 rectangles of side 40-160, gaps >= 30), robot radius 5,
// FCL collision world. Reported: wall time per 400-query matrix (ms_per_matrix) with the planner's
// free space already built (the mission keeps one planner), and separately the free-space build.
// BM_BugScaleQueries: bug2 queries between random free points of the 1,000-robot scale map
// (maps/swarm-1000-map.yaml: 10,000 x 10,000, 2,000 rectangles), one thread: us_per_query.
// BM_BugScaleBounds: Bug2's length bounds (Planner::lengthBounds) on the same map for the pairs a
// lazy allocation refines, each of 1,000 random starts to its 32 nearest of 1,000 random goals and
// to 32 others drawn at random, one thread: us_per_bound.
#include "paper_world.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"
#include "rbso/planning/builtin_planners.hpp"
#include "rbso/planning/free_space.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using rbso::Vec2;

constexpr double kRadius = 5.0;
constexpr int kRobots = 20;

using rbso::bench::paperWorld;

void costMatrix(benchmark::State& state, const std::string& planner) {
  const rbso::World& world = paperWorld();
  rbso::Rng rng(7);
  const std::vector<Vec2> robots = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
  const std::vector<Vec2> goals = rbso::sampleFreePoints(world, kRobots, kRadius, 0.0, rng);
  const rbso::CollisionWorld collision(world);
  rbso::registerBuiltinPlanners();
  rbso::PlannerContext context;
  context.collision = &collision;
  auto bug = rbso::plannerRegistry().create(planner, context, {"bench", 0}, "planner.name");
  bug->plan({robots[0], goals[0], kRadius}, rbso::StopCondition{});  // builds the free space

  int solved = 0;
  double length = 0.0;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    solved = 0;
    length = 0.0;
    for (const Vec2& r : robots) {
      for (const Vec2& g : goals) {
        const rbso::PlanResult result = bug->plan({r, g, kRadius}, rbso::StopCondition{});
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

void BM_BugCostMatrix(benchmark::State& state, const char* planner) { costMatrix(state, planner); }
BENCHMARK_CAPTURE(BM_BugCostMatrix, bug2, "bug2")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BugCostMatrix, bug1, "bug1")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BugCostMatrix, bug0, "bug0")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BugCostMatrix, tangent, "tangent")->Unit(benchmark::kMillisecond);

void BM_BugScaleQueries(benchmark::State& state) {
  const rbso::World world = rbso::loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/swarm-1000-map.yaml");
  rbso::Rng rng(11);
  const std::vector<Vec2> starts = rbso::sampleFreePoints(world, 400, kRadius, 0.0, rng);
  const std::vector<Vec2> goals = rbso::sampleFreePoints(world, 400, kRadius, 0.0, rng);
  const rbso::CollisionWorld collision(world);
  rbso::registerBuiltinPlanners();
  rbso::PlannerContext context;
  context.collision = &collision;
  auto bug = rbso::plannerRegistry().create("bug2", context, {"bench", 0}, "planner.name");
  bug->plan({starts[0], goals[0], kRadius}, rbso::StopCondition{});  // builds the free space
  double length = 0.0;
  std::size_t queries = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < starts.size(); ++i) {
      length += bug->plan({starts[i], goals[i], kRadius}, rbso::StopCondition{}).length;
    }
    queries += starts.size();
  }
  state.counters["mean_length"] = length / static_cast<double>(queries);
  state.counters["us_per_query"] = benchmark::Counter(
      static_cast<double>(queries) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BugScaleQueries)->Unit(benchmark::kMillisecond);

void BM_BugScaleBounds(benchmark::State& state) {
  const rbso::World world = rbso::loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/swarm-1000-map.yaml");
  rbso::Rng rng(13);
  const std::vector<Vec2> starts = rbso::sampleFreePoints(world, 1000, kRadius, 0.0, rng);
  const std::vector<Vec2> goals = rbso::sampleFreePoints(world, 1000, kRadius, 0.0, rng);
  std::vector<rbso::PlanRequest> requests;
  std::vector<std::pair<double, std::size_t>> byDistance;
  for (const Vec2& s : starts) {
    byDistance.clear();
    for (std::size_t g = 0; g < goals.size(); ++g) byDistance.emplace_back((goals[g] - s).norm(), g);
    std::partial_sort(byDistance.begin(), byDistance.begin() + 32, byDistance.end());
    for (int k = 0; k < 32; ++k)
      requests.push_back({s, goals[byDistance[static_cast<std::size_t>(k)].second], kRadius});
    for (int k = 0; k < 32; ++k) requests.push_back({s, goals[rng.index(goals.size())], kRadius});
  }
  const rbso::CollisionWorld collision(world);
  rbso::registerBuiltinPlanners();
  rbso::PlannerContext context;
  context.collision = &collision;
  auto bug = rbso::plannerRegistry().create("bug2", context, {"bench", 0}, "planner.name");
  const std::size_t threads = rbso::threadBudget();
  rbso::setThreadBudget(1);
  bug->lengthBounds({requests.front()});  // builds the free space and the bound's grid
  double sum = 0.0;
  std::size_t bounds = 0;
  std::uint64_t hash = 0;  // of the bounds' bits: versions that must agree bit for bit compare it
  for (auto _ : state) {
    hash = 1469598103934665603ULL;
    for (const double b : bug->lengthBounds(requests)) {
      sum += b;
      std::uint64_t bits = 0;
      std::memcpy(&bits, &b, sizeof bits);
      hash = (hash ^ bits) * 1099511628211ULL;
    }
    bounds += requests.size();
  }
  rbso::setThreadBudget(threads);
  char label[32];
  std::snprintf(label, sizeof label, "bounds %016llx", static_cast<unsigned long long>(hash));
  state.SetLabel(label);
  state.counters["mean_bound"] = sum / static_cast<double>(bounds);
  state.counters["us_per_bound"] = benchmark::Counter(
      static_cast<double>(bounds) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BugScaleBounds)->Unit(benchmark::kMillisecond);

void BM_FreeSpaceBuild(benchmark::State& state) {
  for (auto _ : state) {
    const rbso::FreeSpace space(paperWorld(), kRadius);
    benchmark::DoNotOptimize(space.rings().size());
  }
}
BENCHMARK(BM_FreeSpaceBuild)->Unit(benchmark::kMillisecond);

}  // namespace
