#include "rbso/planning/free_space.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace rbso {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double signedArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

double clearance(const World& w, const Vec2& p) {
  double best = kInf;
  for (const Shape& s : w.obstacles) best = std::min(best, distance(s, p));
  return best;
}

// How far p is inside the bounds shrunk by r (< 0: outside).
double boundsSlack(const World& w, const Vec2& p, double r) {
  const Rect& b = w.bounds;
  return std::min(
      {p.x() - r - b.min.x(), b.max.x() - r - p.x(), p.y() - r - b.min.y(), b.max.y() - r - p.y()});
}

// A map with every kind of shape: rectangles (two overlapping), circles, a convex and a concave
// polygon, and an obstacle sticking out of the bounds.
World mixedWorld() {
  World w;
  w.bounds = {{0.0, 0.0}, {400.0, 300.0}};
  w.obstacles.push_back(Rect{{40.0, 40.0}, {120.0, 90.0}});
  w.obstacles.push_back(Rect{{100.0, 70.0}, {150.0, 160.0}});  // overlaps the first
  w.obstacles.push_back(Circle{{250.0, 80.0}, 30.0});
  w.obstacles.push_back(Polygon({{300.0, 150.0}, {360.0, 170.0}, {330.0, 230.0}}));
  // concave U opening up
  w.obstacles.push_back(Polygon({{60.0, 200.0},
                                 {160.0, 200.0},
                                 {160.0, 280.0},
                                 {145.0, 280.0},
                                 {145.0, 215.0},
                                 {75.0, 215.0},
                                 {75.0, 280.0},
                                 {60.0, 280.0}}));
  w.obstacles.push_back(Rect{{380.0, -20.0}, {420.0, 60.0}});  // crosses the bounds' edge
  return w;
}

TEST(FreeSpace, EmptyWorldIsTheShrunkBounds) {
  World w;
  w.bounds = {{0.0, 0.0}, {100.0, 50.0}};
  const FreeSpace fs(w, 5.0);
  ASSERT_EQ(fs.rings().size(), 1u);
  EXPECT_EQ(fs.rings()[0].size(), 4u);
  EXPECT_FALSE(fs.isHole(0));
  EXPECT_EQ(fs.componentCount(), 1);
  EXPECT_NEAR(fs.bounds().min.x(), 5.0, 1e-3);  // r plus the margin (1e-6 of the scale)
  EXPECT_NEAR(fs.bounds().max.y(), 45.0, 1e-3);
  EXPECT_NEAR(fs.perimeter(0), 2.0 * (90.0 + 40.0), 1e-2);
  EXPECT_FALSE(fs.blocked({50.0, 25.0}));
  EXPECT_FALSE(fs.blocked({5.0 + 1e-3, 25.0}));
  EXPECT_TRUE(fs.blocked({4.9, 25.0}));
  EXPECT_TRUE(fs.cObstacles().empty());
}

TEST(FreeSpace, RingsAreOrientedWithTheFreeSpaceOnTheLeft) {
  const FreeSpace fs(mixedWorld(), 5.0);
  ASSERT_FALSE(fs.rings().empty());
  int holes = 0;
  for (std::size_t i = 0; i < fs.rings().size(); ++i) {
    const double area = signedArea(fs.rings()[i]);
    if (fs.isHole(static_cast<int>(i))) {
      ++holes;
      EXPECT_LT(area, 0.0) << "ring " << i;
    } else {
      EXPECT_GT(area, 0.0) << "ring " << i;
    }
  }
  // The overlapping rectangles merge; the obstacle crossing the bounds joins the outer ring.
  EXPECT_EQ(holes, 4);
  EXPECT_EQ(fs.componentCount(), 1);
  EXPECT_EQ(fs.cObstacles().size(), 5u);
}

TEST(FreeSpace, OverlappingObstaclesFormOneOutline) {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  w.obstacles.push_back(Rect{{50.0, 50.0}, {110.0, 110.0}});
  w.obstacles.push_back(Rect{{90.0, 90.0}, {150.0, 150.0}});
  w.obstacles.push_back(Circle{{150.0, 67.0}, 10.0});  // 13 from the second rect: merges at r = 7
  const FreeSpace fs(w, 7.0);
  ASSERT_EQ(fs.rings().size(), 2u);
  ASSERT_TRUE(fs.isHole(1));
  EXPECT_EQ(fs.cObstacles().size(), 1u);
  // Points in the overlap and in the merged gap are blocked; the notch corners are not.
  EXPECT_TRUE(fs.blocked({100.0, 100.0}));
  EXPECT_TRUE(fs.blocked({150.0, 82.0}));
  EXPECT_FALSE(fs.blocked({60.0, 140.0}));
  // Apart at a smaller radius.
  const FreeSpace small(w, 2.0);
  EXPECT_EQ(small.rings().size(), 3u);
}

TEST(FreeSpace, BoundaryKeepsTheRobotRadiusFromEveryObstacle) {
  for (double r : {0.5, 5.0, 12.0}) {
    const World w = mixedWorld();
    const FreeSpace fs(w, r, 16);
    for (std::size_t k = 0; k < fs.rings().size(); ++k) {
      const auto& ring = fs.rings()[k];
      for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2& a = ring[i];
        const Vec2& b = ring[(i + 1) % ring.size()];
        EXPECT_GE(clearance(w, a), r - 1e-9) << "r " << r << " ring " << k << " vertex " << i;
        EXPECT_GE(boundsSlack(w, a, r), -1e-9);
        for (const Shape& s : w.obstacles) {
          ASSERT_GE(segmentDistance(s, a, b), r - 1e-9) << "r " << r << " ring " << k << " edge " << i;
        }
      }
    }
  }
}

TEST(FreeSpace, BoundaryIsTightUpToTheBand) {
  // Every boundary vertex is at most the band farther than r from the obstacles or the bounds.
  const World w = mixedWorld();
  const FreeSpace fs(w, 5.0);
  for (const auto& ring : fs.rings()) {
    for (const Vec2& v : ring) {
      const double gap = std::min(clearance(w, v) - 5.0, boundsSlack(w, v, 5.0));
      EXPECT_LE(gap, fs.maxBandWidth() + 1e-6);
    }
  }
}

TEST(FreeSpace, BlockedAgreesWithExactClearanceOutsideTheBand) {
  const World w = mixedWorld();
  for (double r : {3.0, 8.0}) {
    const FreeSpace fs(w, r, 32);
    const double band = fs.maxBandWidth() + 1e-6;
    Rng rng(7);
    int compared = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p(rng.uniform(-10.0, 410.0), rng.uniform(-10.0, 310.0));
      const double c = std::min(clearance(w, p) - r, boundsSlack(w, p, r));
      if (c > -1e-6 && c < band) continue;  // the thin band: either answer is right
      ++compared;
      EXPECT_EQ(fs.blocked(p), c < 0.0) << "r " << r << " p " << p.transpose() << " clearance " << c;
    }
    EXPECT_GT(compared, 19000);
  }
}

TEST(FreeSpace, FirstEntryIsWhereTheSegmentBecomesBlocked) {
  const World w = mixedWorld();
  const FreeSpace fs(w, 5.0);
  Rng rng(11);
  int entries = 0, clear = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 a(rng.uniform(0.0, 400.0), rng.uniform(0.0, 300.0));
    const Vec2 b(rng.uniform(0.0, 400.0), rng.uniform(0.0, 300.0));
    if (fs.blocked(a)) continue;
    const auto hit = fs.firstEntry(a, b);
    const double len = (b - a).norm();
    const double end = hit ? hit->t : 1.0;
    // Free before the entry (sampled), blocked just after it.
    for (int k = 0; k < 50; ++k) {
      const double t = end * (k + 0.5) / 50.0;
      ASSERT_FALSE(fs.blocked(a + t * (b - a))) << "sample " << k << " of segment " << i;
    }
    if (hit) {
      ++entries;
      EXPECT_NEAR((hit->where.point - (a + hit->t * (b - a))).norm(), 0.0, 1e-7);
      const double after = std::min(1.0, hit->t + 1e-4 / len);
      EXPECT_TRUE(fs.blocked(a + after * (b - a))) << "segment " << i;
      EXPECT_FALSE(fs.blocked(hit->where.point));
    } else {
      ++clear;
    }
  }
  EXPECT_GT(entries, 100);
  EXPECT_GT(clear, 100);
}

// Long segments across a map with hundreds of obstacles, where the query walks many grid cells and
// stops early: the entry is still the first one (free before it, blocked after it).
TEST(FreeSpace, FirstEntryOfLongSegmentsAcrossManyObstaclesIsTheFirst) {
  RectMapSpec spec;
  spec.bounds = {{0.0, 0.0}, {5000.0, 5000.0}};
  spec.count = 500;
  Rng rng(12);
  const World w = generateRectMap(spec, rng);
  const FreeSpace fs(w, 5.0);
  int entries = 0, far = 0;
  for (int i = 0; i < 1500; ++i) {
    const Vec2 a(rng.uniform(0.0, 5000.0), rng.uniform(0.0, 5000.0));
    const Vec2 b(rng.uniform(0.0, 5000.0), rng.uniform(0.0, 5000.0));
    if (fs.blocked(a)) continue;
    const auto hit = fs.firstEntry(a, b);
    const double len = (b - a).norm();
    const double end = hit ? hit->t : 1.0;
    // Free before the entry (sampled every 2 units: obstacles are >= 40 units wide).
    const int samples = static_cast<int>(std::ceil(end * len / 2.0));
    for (int k = 0; k < samples; ++k) {
      const double t = end * (k + 0.5) / samples;
      ASSERT_FALSE(fs.blocked(a + t * (b - a))) << "sample " << k << " of segment " << i;
    }
    if (hit) {
      ++entries;
      far += hit->t > 1.0 / 16.0;  // far along the segment
      EXPECT_NEAR((hit->where.point - (a + hit->t * (b - a))).norm(), 0.0, 1e-6);
      EXPECT_TRUE(fs.blocked(a + std::min(1.0, hit->t + 1e-4 / len) * (b - a))) << "segment " << i;
    }
  }
  EXPECT_GT(entries, 1000);
  EXPECT_GT(far, 50);
}

TEST(FreeSpace, SlidingAlongAnEdgeAndGrazingAVertexAreNotEntries) {
  World w;
  w.bounds = {{0.0, 0.0}, {100.0, 100.0}};
  w.obstacles.push_back(Rect{{40.0, 40.0}, {60.0, 60.0}});
  const FreeSpace fs(w, 5.0);
  const double y = 60.0 + fs.inflation();
  // Along the top side of the grown square (straight, exactly r away).
  EXPECT_FALSE(fs.firstEntry({20.0, y}, {80.0, y}).has_value());
  // Into it from above.
  const auto hit = fs.firstEntry({50.0, 90.0}, {50.0, 10.0});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->where.point.y(), y, 1e-9);
  // From the boundary point outwards: free; inwards: an entry at t = 0.
  EXPECT_FALSE(fs.firstEntry(hit->where.point, {50.0, 90.0}).has_value());
  const auto in = fs.firstEntry(hit->where.point, {50.0, 10.0});
  ASSERT_TRUE(in.has_value());
  EXPECT_EQ(in->t, 0.0);
  EXPECT_TRUE(fs.entersObstacle(hit->where, {0.0, -1.0}));
  EXPECT_FALSE(fs.entersObstacle(hit->where, {1.0, 0.0}));
  EXPECT_FALSE(fs.entersObstacle(hit->where, {0.0, 1.0}));
  // Along every ring edge from its first vertex: never an entry.
  for (std::size_t k = 0; k < fs.rings().size(); ++k) {
    for (std::size_t i = 0; i < fs.rings()[k].size(); ++i) {
      const auto [a, b] = fs.edge(static_cast<int>(k), static_cast<int>(i));
      EXPECT_FALSE(fs.firstEntry(a, b).has_value()) << "ring " << k << " edge " << i;
    }
  }
}

TEST(FreeSpace, NearestFreePointProjectsOntoTheBoundary) {
  const World w = mixedWorld();
  const FreeSpace fs(w, 5.0);
  Rng rng(3);
  int projected = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(rng.uniform(0.0, 400.0), rng.uniform(0.0, 300.0));
    const Vec2 q = fs.nearestFreePoint(p);
    if (!fs.blocked(p)) {
      EXPECT_EQ(q, p);
      continue;
    }
    ++projected;
    // The brute-force nearest boundary point.
    double best = kInf;
    for (const auto& ring : fs.rings()) {
      for (std::size_t k = 0; k < ring.size(); ++k) {
        best = std::min(best, pointSegmentDistance(p, ring[k], ring[(k + 1) % ring.size()]));
      }
    }
    EXPECT_NEAR((q - p).norm(), best, 1e-9);
    EXPECT_FALSE(fs.blocked(q)) << q.transpose();
  }
  EXPECT_GT(projected, 100);
}

TEST(FreeSpace, EnclosedPocketIsItsOwnComponent) {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  w.obstacles.push_back(Rect{{50.0, 50.0}, {150.0, 60.0}});
  w.obstacles.push_back(Rect{{50.0, 140.0}, {150.0, 150.0}});
  w.obstacles.push_back(Rect{{50.0, 50.0}, {60.0, 150.0}});
  w.obstacles.push_back(Rect{{140.0, 50.0}, {150.0, 150.0}});
  const FreeSpace fs(w, 5.0);
  EXPECT_EQ(fs.componentCount(), 2);
  const int outside = fs.componentOf({20.0, 20.0});
  const int inside = fs.componentOf({100.0, 100.0});
  EXPECT_GE(outside, 0);
  EXPECT_GE(inside, 0);
  EXPECT_NE(outside, inside);
  EXPECT_EQ(fs.componentOf({55.0, 100.0}), -1);
}

TEST(FreeSpace, RobotTooLargeForTheMapLeavesNoFreeSpace) {
  World w;
  w.bounds = {{0.0, 0.0}, {10.0, 10.0}};
  const FreeSpace fs(w, 6.0);
  EXPECT_TRUE(fs.rings().empty());
  EXPECT_EQ(fs.componentCount(), 0);
  EXPECT_TRUE(fs.blocked({5.0, 5.0}));
  EXPECT_EQ(fs.nearestBoundaryPoint({5.0, 5.0}).ring, -1);
  EXPECT_THROW(FreeSpace(w, -1.0), GeometryError);
}

TEST(FreeSpace, PaperStyleMapsKeepTheRadius) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    Rng rng(seed);
    RectMapSpec spec;
    spec.minGap = 5.0;  // some rectangles close enough to merge at r = 5
    const World w = generateRectMap(spec, rng);
    const FreeSpace fs(w, 5.0);
    EXPECT_GE(fs.componentCount(), 1);
    for (const auto& ring : fs.rings()) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        for (const Shape& s : w.obstacles) {
          ASSERT_GE(segmentDistance(s, ring[i], ring[(i + 1) % ring.size()]), 5.0 - 1e-9);
        }
      }
    }
  }
}

TEST(FreeSpace, ConcurrentQueriesAgree) {
  const FreeSpace fs(mixedWorld(), 5.0);
  std::vector<Vec2> points;
  Rng rng(17);
  for (int i = 0; i < 400; ++i) points.emplace_back(rng.uniform(0.0, 400.0), rng.uniform(0.0, 300.0));
  auto run = [&](std::vector<double>& out) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const auto hit = fs.firstEntry(points[i], points[i + 1]);
      out.push_back(hit ? hit->t : -1.0);
      out.push_back(fs.blocked(points[i]) ? 1.0 : 0.0);
      out.push_back(fs.nearestFreePoint(points[i]).x());
    }
  };
  std::vector<double> alone, a, b;
  run(alone);
  std::thread ta([&] { run(a); });
  std::thread tb([&] { run(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, alone);
  EXPECT_EQ(b, alone);
}

// The indexed queries (firstEntry, nearestBoundaryPoint, blocked) against brute force over every
// ring edge, computed here from the rings alone: the first crossing into a blocked side (free is on
// the left of every edge), the least distance, and the winding number (free iff 1: inside an outer
// ring and no hole). Segments and points reach past the map and the grid the queries use (some
// points a billion times farther out, some segments start ten thousand times farther out); a
// quarter of the segments are axis-parallel, which the cell walk steps through differently. Cases
// within 1e-6 of a vertex or an edge (where the queries' tolerances decide) are left out, counted.
TEST(FreeSpace, IndexedQueriesEqualBruteForceOverEveryEdge) {
  RectMapSpec spec;
  spec.bounds = {{0.0, 0.0}, {2000.0, 2000.0}};
  spec.count = 80;
  Rng mapRng(31);
  for (const World& w : {generateRectMap(spec, mapRng), mixedWorld()}) {
    const FreeSpace fs(w, 5.0);
    std::vector<std::pair<Vec2, Vec2>> edges;
    for (const auto& ring : fs.rings()) {
      for (std::size_t k = 0; k < ring.size(); ++k) edges.emplace_back(ring[k], ring[(k + 1) % ring.size()]);
    }
    const Vec2 pad = 0.15 * (w.bounds.max - w.bounds.min);
    const Vec2 lo = w.bounds.min - pad, hi = w.bounds.max + pad;
    Rng rng(32);
    auto sample = [&] { return Vec2(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y())); };
    auto cross2 = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
    int compared = 0, hits = 0, skipped = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec2 a = i % 50 == 0 ? Vec2(sample() * 1e4) : sample();  // from far outside, at times
      Vec2 b = sample();
      if (i % 8 == 1) b.x() = a.x();
      if (i % 8 == 2) b.y() = a.y();
      const Vec2 s = b - a;
      double first = kInf;
      bool degenerate = false;
      for (const auto& [p, q] : edges) {
        const Vec2 e = q - p;
        const double denom = cross2(s, e);
        if (std::abs(denom) < 1e-9 * s.norm() * e.norm()) {
          degenerate |= std::abs(cross2(s, p - a)) < 1e-6 * s.norm();
          continue;
        }
        const double t = cross2(p - a, e) / denom, u = cross2(p - a, s) / denom;
        const double nearT = 1e-6 / s.norm(), nearU = 1e-6 / e.norm();
        if (t < -nearT || t > 1.0 + nearT || u < -nearU || u > 1.0 + nearU) continue;
        if (t < nearT || t > 1.0 - nearT || u < nearU || u > 1.0 - nearU) {
          degenerate = true;  // at an end of the segment or of the edge
          continue;
        }
        if (cross2(e, s) < 0.0) first = std::min(first, t);  // into the edge's right: blocked
      }
      if (degenerate) {
        ++skipped;
        continue;
      }
      ++compared;
      const auto hit = fs.firstEntry(a, b);
      ASSERT_EQ(hit.has_value(), first < kInf) << "segment " << i;
      if (hit) {
        ++hits;
        ASSERT_NEAR(hit->t, first, 1e-9) << "segment " << i;
      }
    }
    EXPECT_GT(hits, 1000);
    EXPECT_LT(skipped, compared / 20);

    int points = 0, near = 0, free = 0;
    for (int i = 0; i < 4000; ++i) {
      // Every 50th point far outside the map (beyond the int range in grid cells).
      const Vec2 p = i % 50 == 0 ? Vec2(sample() * 1e9) : sample();
      double best = kInf;
      int winding = 0;
      for (const auto& [a, b] : edges) {
        best = std::min(best, pointSegmentDistance(p, a, b));
        // Crossings of the ray from p towards +x, signed by the edge's direction.
        if ((a.y() <= p.y()) != (b.y() <= p.y())) {
          const double x = a.x() + (p.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
          if (x > p.x()) winding += b.y() > a.y() ? 1 : -1;
        }
      }
      ASSERT_NEAR((fs.nearestBoundaryPoint(p).point - p).norm(), best, 1e-9 * std::max(1.0, best))
          << p.transpose();
      if (best < 1e-6) {
        ++near;
        continue;
      }
      ++points;
      free += winding == 1;
      ASSERT_EQ(fs.blocked(p), winding != 1) << p.transpose();
    }
    EXPECT_GT(free, 1000);
    EXPECT_GT(points - free, 1000);  // blocked: inside obstacles or outside the map
    EXPECT_LT(near, 10);
  }
}

// The build runs obstacles and the halves of the union on the thread budget; the same merges in
// the same order give the same rings, bit for bit. Box queries (the grid's cells) return exactly
// the edges whose box meets the query box.
TEST(FreeSpace, RingsDoNotDependOnTheThreadsAndBoxQueriesEqualBruteForce) {
  RectMapSpec spec;
  spec.bounds = {{0.0, 0.0}, {2000.0, 2000.0}};
  spec.count = 120;  // enough pieces for the build to go parallel
  Rng mapRng(41);
  const World w = generateRectMap(spec, mapRng);
  std::vector<std::vector<Vec2>> rings[2];
  for (const std::size_t threads : {1, 2}) {
    setThreadBudget(threads);
    const FreeSpace fs(w, 5.0);
    rings[threads - 1] = fs.rings();
  }
  setThreadBudget(0);
  ASSERT_EQ(rings[0].size(), rings[1].size());
  for (std::size_t k = 0; k < rings[0].size(); ++k) ASSERT_EQ(rings[0][k], rings[1][k]) << "ring " << k;

  const FreeSpace fs(w, 5.0);
  Rng rng(42);
  int found = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 c(rng.uniform(-200.0, 2200.0), rng.uniform(-200.0, 2200.0));
    const double radius = i % 100 == 0 ? 3000.0 : rng.uniform(0.0, 60.0);
    std::vector<std::pair<int, int>> expected;
    for (std::size_t k = 0; k < fs.rings().size(); ++k) {
      const auto& ring = fs.rings()[k];
      for (std::size_t e = 0; e < ring.size(); ++e) {
        const Vec2 lo = ring[e].cwiseMin(ring[(e + 1) % ring.size()]);
        const Vec2 hi = ring[e].cwiseMax(ring[(e + 1) % ring.size()]);
        if (lo.x() <= c.x() + radius && c.x() - radius <= hi.x() && lo.y() <= c.y() + radius &&
            c.y() - radius <= hi.y()) {
          expected.emplace_back(static_cast<int>(k), static_cast<int>(e));
        }
      }
    }
    ASSERT_EQ(fs.edgesNear(c, radius), expected) << "box " << i;
    found += !expected.empty();
  }
  EXPECT_GT(found, 500);
}

TEST(FreeSpace, GridOfCellsSharingEdges) {
  // Grid maps become unit cells that share edges and corners: the hardest input for the union.
  Rng rng(5);
  World w;
  w.bounds = {{0.0, 0.0}, {24.0, 24.0}};
  for (int x = 0; x < 24; ++x) {
    for (int y = 0; y < 24; ++y) {
      if (rng.uniform() < 0.25) w.obstacles.push_back(Rect{{double(x), double(y)}, {x + 1.0, y + 1.0}});
    }
  }
  for (double r : {0.2, 0.45}) {
    const FreeSpace fs(w, r);
    for (const auto& ring : fs.rings()) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        for (const Shape& s : w.obstacles) {
          ASSERT_GE(segmentDistance(s, ring[i], ring[(i + 1) % ring.size()]), r - 1e-9);
        }
      }
    }
    const double band = fs.maxBandWidth() + 1e-6;
    for (int i = 0; i < 5000; ++i) {
      const Vec2 p(rng.uniform(0.0, 24.0), rng.uniform(0.0, 24.0));
      const double c = std::min(clearance(w, p) - r, boundsSlack(w, p, r));
      if (c > -1e-6 && c < band) continue;
      ASSERT_EQ(fs.blocked(p), c < 0.0) << "r " << r << " p " << p.transpose();
    }
  }
}

}  // namespace
}  // namespace rbso
