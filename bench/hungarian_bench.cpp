// The Hungarian assigner (and the greedy baseline, for scale) on random uniform n x n cost
// matrices, n = 20 (the paper's swarm), 100 and 1000; entries uniform in [0, 1000), fixed seed.
#include "rbso/allocation/dynamic_hungarian.hpp"
#include "rbso/allocation/greedy.hpp"
#include "rbso/allocation/hungarian.hpp"
#include "rbso/core/rng.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace {

// The matrix for size n, drawn once (seed 42 + n) and shared between benchmarks.
const rbso::CostMatrix& uniformMatrix(int n) {
  static std::map<int, rbso::CostMatrix> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    rbso::CostMatrix m(n, n);
    rbso::Rng rng(42 + static_cast<std::uint64_t>(n));
    for (double& x : m.values) x = rng.uniform(0.0, 1000.0);
    it = cache.emplace(n, std::move(m)).first;
  }
  return it->second;
}

void hungarianUniform(benchmark::State& state) {
  const rbso::CostMatrix& m = uniformMatrix(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(rbso::solveHungarian(m));
  state.counters["total"] = rbso::assignmentCost(m, rbso::solveHungarian(m));
}

// The cold solve inside the lazy allocator (square, column-reduced start).
void dynamicHungarianUniform(benchmark::State& state) {
  const rbso::CostMatrix& m = uniformMatrix(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(rbso::DynamicHungarian(m).assignment());
  state.counters["total"] = rbso::assignmentCost(m, rbso::DynamicHungarian(m).assignment());
}

// The lazy allocator's first matrix at 1,000 robots: straight-line distances from robots spread
// uniformly over a 10,000 x 10,000 map to goals drawn round two centres (steps of up to 0.7 x the
// side, clamped onto the map), as BSO draws them (maps/swarm-1000.yaml).
void dynamicHungarianMission(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  rbso::Rng rng(7);
  std::vector<rbso::Vec2> robots, goals;
  for (int i = 0; i < n; ++i) robots.emplace_back(rng.uniform(5.0, 9995.0), rng.uniform(5.0, 9995.0));
  const rbso::Vec2 centres[2] = {{5300.0, 5000.0}, {4500.0, 4200.0}};
  for (int j = 0; j < n; ++j) {
    const double step = 7000.0 * rng.uniform() * rng.uniform(), angle = rng.uniform(0.0, 6.283185307179586);
    const rbso::Vec2 g = centres[j % 2] + step * rbso::Vec2(std::cos(angle), std::sin(angle));
    goals.emplace_back(std::clamp(g.x(), 5.0, 9995.0), std::clamp(g.y(), 5.0, 9995.0));
  }
  rbso::CostMatrix m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) m(i, j) = (goals[j] - robots[i]).norm();
  }
  for (auto _ : state) benchmark::DoNotOptimize(rbso::DynamicHungarian(m).assignment());
  state.counters["total"] = rbso::assignmentCost(m, rbso::DynamicHungarian(m).assignment());
}

// A matrix written by scripts/hungarian_vs_scipy.py (raw float64, row-major, n x n), so that scipy's
// linear_sum_assignment and ours are timed on the same entries: RBSO_MATRIX_FILE=path RBSO_MATRIX_N=n.
void hungarianFromFile(benchmark::State& state) {
  const char* path = std::getenv("RBSO_MATRIX_FILE");
  const char* size = std::getenv("RBSO_MATRIX_N");
  if (path == nullptr || size == nullptr) {
    state.SkipWithError("set RBSO_MATRIX_FILE and RBSO_MATRIX_N (scripts/hungarian_vs_scipy.py does)");
    return;
  }
  const int n = std::stoi(size);
  rbso::CostMatrix m(n, n);
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(m.values.data()),
          static_cast<std::streamsize>(m.values.size() * sizeof(double)));
  if (!in) {
    state.SkipWithError("cannot read the matrix file");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(rbso::solveHungarian(m));
  state.counters["total"] = rbso::assignmentCost(m, rbso::solveHungarian(m));
}

void greedyUniform(benchmark::State& state) {
  const rbso::CostMatrix& m = uniformMatrix(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(rbso::solveGreedy(m));
  state.counters["total"] = rbso::assignmentCost(m, rbso::solveGreedy(m));
}

}  // namespace

BENCHMARK(hungarianUniform)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(dynamicHungarianUniform)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(dynamicHungarianMission)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(hungarianFromFile)->Unit(benchmark::kMicrosecond);
BENCHMARK(greedyUniform)->Arg(20)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
