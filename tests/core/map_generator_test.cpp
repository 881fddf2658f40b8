#include "rbso/formats/map_generator.hpp"

#include "rbso/core/error.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <variant>

namespace rbso {
namespace {

double rectGap(const Rect& a, const Rect& b) {
  const double dx = std::max({0.0, a.min.x() - b.max.x(), b.min.x() - a.max.x()});
  const double dy = std::max({0.0, a.min.y() - b.max.y(), b.min.y() - a.max.y()});
  return std::hypot(dx, dy);
}

std::vector<Rect> rects(const World& w) {
  std::vector<Rect> out;
  for (const Shape& s : w.obstacles) {
    const Rect* r = std::get_if<Rect>(&s);
    EXPECT_NE(r, nullptr) << "generateRectMap made a non-rectangle";
    if (r) out.push_back(*r);
  }
  return out;
}

/// Number of 4-connected components of the grid cells (pitch `step`) where a disc of radius
/// `radius` is free, and the number of free cells.
std::pair<int, int> freeComponents(const World& w, double radius, double step) {
  const int nx = static_cast<int>(w.bounds.width() / step);
  const int ny = static_cast<int>(w.bounds.height() / step);
  std::vector<char> free(static_cast<std::size_t>(nx * ny));
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      const Vec2 p(w.bounds.min.x() + (i + 0.5) * step, w.bounds.min.y() + (j + 0.5) * step);
      free[i * ny + j] = w.discFree(p, radius);
    }
  }
  std::vector<char> seen(free.size(), 0);
  int components = 0, cells = 0;
  for (int start = 0; start < nx * ny; ++start) {
    if (!free[start]) continue;
    ++cells;
    if (seen[start]) continue;
    ++components;
    std::queue<int> queue;
    queue.push(start);
    seen[start] = 1;
    while (!queue.empty()) {
      const int c = queue.front();
      queue.pop();
      const int i = c / ny, j = c % ny;
      const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[0] >= nx || n[1] < 0 || n[1] >= ny) continue;
        const int k = n[0] * ny + n[1];
        if (free[k] && !seen[k]) {
          seen[k] = 1;
          queue.push(k);
        }
      }
    }
  }
  return {components, cells};
}

TEST(GenerateRectMap, PaperSpecPlacesEveryRectangleInsideBoundsWithGaps) {
  const RectMapSpec spec;  // 20 rectangles of 40..160 in 1000 x 1000, gap 30
  for (std::uint64_t seed : {1u, 2u, 3u, 42u}) {
    Rng rng(seed);
    const World w = generateRectMap(spec, rng);
    EXPECT_EQ(w.bounds, spec.bounds);
    const std::vector<Rect> rs = rects(w);
    ASSERT_EQ(rs.size(), 20u) << "seed " << seed;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const Rect& r = rs[i];
      EXPECT_GE(r.width(), spec.minSize);
      EXPECT_LE(r.width(), spec.maxSize);
      EXPECT_GE(r.height(), spec.minSize);
      EXPECT_LE(r.height(), spec.maxSize);
      EXPECT_GE(r.min.x(), spec.bounds.min.x() + spec.minGap);
      EXPECT_GE(r.min.y(), spec.bounds.min.y() + spec.minGap);
      EXPECT_LE(r.max.x(), spec.bounds.max.x() - spec.minGap);
      EXPECT_LE(r.max.y(), spec.bounds.max.y() - spec.minGap);
      for (std::size_t j = i + 1; j < rs.size(); ++j) {
        EXPECT_GE(rectGap(r, rs[j]), spec.minGap) << "seed " << seed << " rects " << i << ", " << j;
      }
    }
  }
}

TEST(GenerateRectMap, OffsetBoundsAndZeroGap) {
  RectMapSpec spec;
  spec.bounds = Rect{{-500.0, 200.0}, {-100.0, 500.0}};
  spec.count = 8;
  spec.minSize = 10.0;
  spec.maxSize = 30.0;
  spec.minGap = 0.0;
  Rng rng(7);
  const World w = generateRectMap(spec, rng);
  const std::vector<Rect> rs = rects(w);
  ASSERT_EQ(rs.size(), 8u);
  for (std::size_t i = 0; i < rs.size(); ++i) {
    EXPECT_GE(rs[i].min.x(), -500.0);
    EXPECT_LE(rs[i].max.x(), -100.0);
    EXPECT_GE(rs[i].min.y(), 200.0);
    EXPECT_LE(rs[i].max.y(), 500.0);
    for (std::size_t j = i + 1; j < rs.size(); ++j) EXPECT_GE(rectGap(rs[i], rs[j]), 0.0);
  }
}

TEST(GenerateRectMap, SameSeedSameMapDifferentSeedDifferentMap) {
  const RectMapSpec spec;
  Rng a(11), b(11), c(12);
  const World wa = generateRectMap(spec, a);
  const World wb = generateRectMap(spec, b);
  const World wc = generateRectMap(spec, c);
  EXPECT_EQ(wa.obstacles, wb.obstacles);
  EXPECT_NE(wa.obstacles, wc.obstacles);
}

TEST(GenerateRectMap, ZeroCountGivesEmptyWorld) {
  RectMapSpec spec;
  spec.count = 0;
  Rng rng(1);
  const World w = generateRectMap(spec, rng);
  EXPECT_TRUE(w.obstacles.empty());
  EXPECT_EQ(w.bounds, spec.bounds);
}

TEST(GenerateRectMap, ThrowsWhenRectanglesCannotFit) {
  RectMapSpec spec;
  spec.count = 200;  // 200 squares of >= 100 with gap 30 cannot fit in 1000 x 1000 (at most 7 x 7)
  spec.minSize = 100.0;
  spec.maxSize = 120.0;
  Rng rng(1);
  EXPECT_THROW(generateRectMap(spec, rng), GeometryError);

  RectMapSpec tooBig;  // no single rectangle fits the box with the gap
  tooBig.bounds = Rect{{0.0, 0.0}, {100.0, 100.0}};
  tooBig.count = 1;
  tooBig.minSize = tooBig.maxSize = 90.0;
  tooBig.minGap = 10.0;
  Rng rng2(1);
  EXPECT_THROW(generateRectMap(tooBig, rng2), GeometryError);
}

TEST(GenerateRectMap, RejectsInvalidSpec) {
  Rng rng(1);
  RectMapSpec s;
  s.count = -1;
  EXPECT_THROW(generateRectMap(s, rng), GeometryError);
  s = RectMapSpec{};
  s.minSize = 0.0;
  EXPECT_THROW(generateRectMap(s, rng), GeometryError);
  s = RectMapSpec{};
  s.maxSize = s.minSize - 1.0;
  EXPECT_THROW(generateRectMap(s, rng), GeometryError);
  s = RectMapSpec{};
  s.minGap = -1.0;
  EXPECT_THROW(generateRectMap(s, rng), GeometryError);
  s = RectMapSpec{};
  s.bounds = Rect{{0.0, 0.0}, {0.0, 10.0}};
  EXPECT_THROW(generateRectMap(s, rng), GeometryError);
}

TEST(GenerateRectMap, FloodFillSeesAWallThatSplitsTheMap) {
  // The check below is only worth something if it can fail.
  World w;
  w.bounds = Rect{{0.0, 0.0}, {200.0, 100.0}};
  w.obstacles.push_back(Rect{{95.0, 0.0}, {105.0, 100.0}});
  EXPECT_EQ(freeComponents(w, 5.0, 5.0).first, 2);
  w.obstacles = {Rect{{95.0, 0.0}, {105.0, 80.0}}};  // a 20-unit gap lets a radius-5 disc through
  EXPECT_EQ(freeComponents(w, 5.0, 5.0).first, 1);
}

TEST(GenerateRectMap, FreeSpaceIsConnectedForPaperRobot) {
  // With gaps >= 2 r the inflated rectangles are disjoint and away from the edge, so the free
  // space of a radius-5 disc is one region; the grid flood fill checks the generator keeps that.
  const RectMapSpec spec;
  for (std::uint64_t seed : {1u, 5u}) {
    Rng rng(seed);
    const World w = generateRectMap(spec, rng);
    const auto [components, cells] = freeComponents(w, 5.0, 5.0);
    EXPECT_EQ(components, 1) << "seed " << seed;
    EXPECT_GT(cells, 0);
  }
}

// The hand-designed maps shipped in maps/: one free region for the paper's robot (radius 5), so
// every room and corridor can be reached, and room for the paper's 20 robots and 10 targets.
TEST(ShippedMaps, FreeSpaceIsConnectedForPaperRobot) {
  for (const char* name : {"office", "maze"}) {
    const World w = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/" + name + ".yaml");
    EXPECT_EQ(w.name, name);
    const auto [components, cells] = freeComponents(w, 5.0, 5.0);
    EXPECT_EQ(components, 1) << name;
    EXPECT_GT(cells, 1000) << name;
    const bool hasPolygon = std::any_of(w.obstacles.begin(), w.obstacles.end(),
                                        [](const Shape& s) { return std::holds_alternative<Polygon>(s); });
    EXPECT_TRUE(hasPolygon) << name << " should have a concave polygon obstacle";
    Rng rng(1);
    const std::vector<Vec2> targets = sampleFreePoints(w, 10, 5.0, 20.0, rng);
    EXPECT_EQ(sampleFreePoints(w, 20, 5.0, 12.0, rng, targets).size(), 20u) << name;
  }
}

TEST(SampleFreePoints, PointsAreFreeWithClearanceAndSeparated) {
  Rng mapRng(3);
  const World w = generateRectMap(RectMapSpec{}, mapRng);
  Rng rng(4);
  const std::vector<Vec2> avoid = {Vec2(500.0, 500.0), Vec2(100.0, 900.0)};
  const std::vector<Vec2> pts = sampleFreePoints(w, 30, 5.0, 40.0, rng, avoid);
  ASSERT_EQ(pts.size(), 30u);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_TRUE(w.discFree(pts[i], 5.0)) << pts[i].transpose();
    for (const Vec2& a : avoid) EXPECT_GE((pts[i] - a).norm(), 40.0);
    for (std::size_t j = i + 1; j < pts.size(); ++j) EXPECT_GE((pts[i] - pts[j]).norm(), 40.0);
  }
}

// The sampler's hash grid must not change a single decision: the same points as comparing every
// draw with every placed point (the reference below, written out here), crowded maps included,
// where UpTo returns what fits and sampleFreePoints throws naming that count.
TEST(SampleFreePoints, HashGridGivesTheBruteForcePoints) {
  const auto reference = [](const World& w, int n, double clearance, double separation, Rng& rng) {
    std::vector<Vec2> points;
    const Rect& b = w.bounds;
    const long long maxDraws = 1000LL * n + 10000;
    for (long long draw = 0; draw < maxDraws && static_cast<int>(points.size()) < n; ++draw) {
      const Vec2 p(rng.uniform(b.min.x() + clearance, b.max.x() - clearance),
                   rng.uniform(b.min.y() + clearance, b.max.y() - clearance));
      const bool far = std::all_of(points.begin(), points.end(),
                                   [&](const Vec2& q) { return (p - q).norm() >= separation; });
      if (far && w.discFree(p, clearance)) points.push_back(p);
    }
    return points;
  };
  Rng mapRng(3);
  const World w = generateRectMap(RectMapSpec{}, mapRng);
  for (const auto& [n, separation] :
       std::vector<std::pair<int, double>>{{50, 10.0}, {400, 30.0}, {1500, 25.0}}) {
    for (std::uint64_t seed : {1u, 2u}) {
      Rng a(seed), b(seed);
      const std::vector<Vec2> fast = sampleFreePointsUpTo(w, n, 5.0, separation, a);
      const std::vector<Vec2> slow = reference(w, n, 5.0, separation, b);
      EXPECT_EQ(fast, slow) << n << " points, separation " << separation;
      if (static_cast<int>(fast.size()) < n) {
        Rng c(seed);
        try {
          (void)sampleFreePoints(w, n, 5.0, separation, c);
          ADD_FAILURE() << "no throw";
        } catch (const GeometryError& e) {
          EXPECT_NE(std::string(e.what()).find("only " + std::to_string(fast.size()) + " of "),
                    std::string::npos)
              << e.what();
        }
      }
    }
  }
}

TEST(SampleFreePoints, DeterministicForSeed) {
  Rng mapRng(3);
  const World w = generateRectMap(RectMapSpec{}, mapRng);
  Rng a(9), b(9), c(10);
  const auto pa = sampleFreePoints(w, 10, 5.0, 10.0, a);
  const auto pb = sampleFreePoints(w, 10, 5.0, 10.0, b);
  const auto pc = sampleFreePoints(w, 10, 5.0, 10.0, c);
  EXPECT_EQ(pa, pb);
  EXPECT_NE(pa, pc);
}

TEST(SampleFreePoints, AvoidsCircleAndPolygonObstacles) {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {100.0, 100.0}};
  w.obstacles.push_back(Circle{{50.0, 50.0}, 30.0});
  w.obstacles.push_back(Polygon({{0, 0}, {100, 0}, {100, 15}, {15, 15}, {15, 100}, {0, 100}}));
  Rng rng(5);
  const auto pts = sampleFreePoints(w, 20, 3.0, 0.0, rng);
  ASSERT_EQ(pts.size(), 20u);
  for (const Vec2& p : pts) {
    EXPECT_GE((p - Vec2(50.0, 50.0)).norm(), 33.0);
    EXPECT_GE(p.x(), 18.0 - 1e-9);
    EXPECT_GE(p.y(), 18.0 - 1e-9);
    EXPECT_LE(p.x(), 97.0);
    EXPECT_LE(p.y(), 97.0);
  }
}

TEST(SampleFreePoints, ZeroPointsIsEmpty) {
  World w;
  Rng rng(1);
  EXPECT_TRUE(sampleFreePoints(w, 0, 5.0, 10.0, rng).empty());
}

TEST(SampleFreePoints, ThrowsWhenPointsDoNotFit) {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {100.0, 100.0}};
  Rng rng(1);
  // Points 60 apart: at most 4 fit (at the corners of the 90 x 90 centre square).
  EXPECT_THROW(sampleFreePoints(w, 10, 5.0, 60.0, rng), GeometryError);
  // A clearance wider than the map.
  EXPECT_THROW(sampleFreePoints(w, 1, 60.0, 0.0, rng), GeometryError);
  // No free space at all.
  w.obstacles.push_back(Rect{{-10.0, -10.0}, {110.0, 110.0}});
  EXPECT_THROW(sampleFreePoints(w, 1, 1.0, 0.0, rng), GeometryError);
}

TEST(SampleFreePoints, RejectsInvalidArguments) {
  World w;
  Rng rng(1);
  EXPECT_THROW(sampleFreePoints(w, -1, 5.0, 0.0, rng), GeometryError);
  EXPECT_THROW(sampleFreePoints(w, 1, -5.0, 0.0, rng), GeometryError);
  EXPECT_THROW(sampleFreePoints(w, 1, 5.0, -1.0, rng), GeometryError);
  EXPECT_THROW(sampleFreePoints(w, 1, std::nan(""), 0.0, rng), GeometryError);
}

}  // namespace
}  // namespace rbso
