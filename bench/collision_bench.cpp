// Disc and swept-disc queries per second: the FCL collision world against the exact linear scans
// of core geometry, on a paper-style map (1000 x 1000, ~20 rectangles) with robot radius 5.
#include "paper_world.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using rbso::Vec2;

constexpr double kRadius = 5.0;
constexpr std::size_t kQueries = 4096;  // a power of two: the index wraps with a mask

using rbso::bench::paperWorld;

const rbso::CollisionWorld& paperCollisionWorld() {
  static const rbso::CollisionWorld cw(paperWorld());
  return cw;
}

struct Queries {
  std::vector<Vec2> a, b;
};

// Uniform points in the bounds; motion segments of length up to `maxLength` from them.
Queries makeQueries(double maxLength) {
  const rbso::Rect& bounds = paperWorld().bounds;
  rbso::Rng rng(2);
  Queries q;
  for (std::size_t i = 0; i < kQueries; ++i) {
    q.a.emplace_back(rng.uniform(bounds.min.x(), bounds.max.x()),
                     rng.uniform(bounds.min.y(), bounds.max.y()));
    const double t = rng.uniform(0.0, 6.283185307179586), l = rng.uniform(0.0, maxLength);
    q.b.push_back(q.a.back() + l * Vec2(std::cos(t), std::sin(t)));
  }
  return q;
}

bool exactSweptFree(const rbso::World& w, const Vec2& a, const Vec2& b, double r) {
  const rbso::Rect& bd = w.bounds;
  for (const Vec2& p : {a, b}) {
    if (p.x() - r < bd.min.x() || p.x() + r > bd.max.x() || p.y() - r < bd.min.y() ||
        p.y() + r > bd.max.y()) {
      return false;
    }
  }
  for (const rbso::Shape& s : w.obstacles) {
    const double d = rbso::segmentDistance(s, a, b);
    if (d < r || d == 0.0) return false;
  }
  return true;
}

void BM_DiscFreeFcl(benchmark::State& state) {
  const auto& cw = paperCollisionWorld();
  const Queries q = makeQueries(0.0);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(cw.discFree(q.a[i++ & (kQueries - 1)], kRadius));
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(paperWorld().name);
}

void BM_DiscFreeExact(benchmark::State& state) {
  const auto& w = paperWorld();
  const Queries q = makeQueries(0.0);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(w.discFree(q.a[i++ & (kQueries - 1)], kRadius));
  state.SetItemsProcessed(state.iterations());
}

// state.range(0): the longest motion segment, map units.
void BM_SweptDiscFreeFcl(benchmark::State& state) {
  const auto& cw = paperCollisionWorld();
  const Queries q = makeQueries(static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kQueries - 1);
    benchmark::DoNotOptimize(cw.sweptDiscFree(q.a[k], q.b[k], kRadius));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_SweptDiscFreeExact(benchmark::State& state) {
  const auto& w = paperWorld();
  const Queries q = makeQueries(static_cast<double>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kQueries - 1);
    benchmark::DoNotOptimize(exactSweptFree(w, q.a[k], q.b[k], kRadius));
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_DiscFreeFcl);
BENCHMARK(BM_DiscFreeExact);
BENCHMARK(BM_SweptDiscFreeFcl)->Arg(20)->Arg(200);
BENCHMARK(BM_SweptDiscFreeExact)->Arg(20)->Arg(200);

}  // namespace
