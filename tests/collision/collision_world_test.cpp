#include "rbso/collision/collision_world.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>
#include <vector>

namespace rbso {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Answers must agree wherever the exact clearance is farther than this from the threshold.
constexpr double kTol = 1e-9;
constexpr double kPi = 3.14159265358979323846;
// Offsets from the exact clearance for the near-contact queries: the outer ones must be decided
// right, the inner ones (|offset| <= kTol) may go either way and are only counted.
constexpr double kNearOffsets[] = {-1e-6, -1e-8, -2e-9, -1e-10, 0.0, 1e-10, 2e-9, 1e-8, 1e-6};

// ---- exact references (core geometry, linear scans) ----

// How far the disc is inside the bounds (< 0: it sticks out).
double boundsSlack(const World& w, const Vec2& c, double r) {
  return std::min({c.x() - r - w.bounds.min.x(), w.bounds.max.x() - c.x() - r, c.y() - r - w.bounds.min.y(),
                   w.bounds.max.y() - c.y() - r});
}

double exactObstacleDistance(const World& w, const Vec2& p) {
  double best = kInf;
  for (const Shape& s : w.obstacles) best = std::min(best, distance(s, p));
  return best;
}

double exactSegmentClearance(const World& w, const Vec2& a, const Vec2& b) {
  double best = kInf;
  for (const Shape& s : w.obstacles) best = std::min(best, segmentDistance(s, a, b));
  return best;
}

// How deep p lies inside the shape (its distance to the boundary); 0 outside.
double depthInside(const Shape& shape, const Vec2& p) {
  if (!contains(shape, p)) return 0.0;
  return std::visit(
      [&](const auto& s) -> double {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          return std::min({p.x() - s.min.x(), s.max.x() - p.x(), p.y() - s.min.y(), s.max.y() - p.y()});
        } else if constexpr (std::is_same_v<T, Circle>) {
          return s.radius - (p - s.center).norm();
        } else {
          double d = kInf;
          const auto& v = s.vertices();
          for (std::size_t i = 0; i < v.size(); ++i)
            d = std::min(d, pointSegmentDistance(p, v[i], v[(i + 1) % v.size()]));
          return d;
        }
      },
      shape);
}

// Signed clearance: the distance to the obstacles outside them, minus the depth inside (the
// deepest single obstacle: a lower bound of the depth into their union, so never too strict).
double signedClearance(const World& w, const Vec2& p) {
  const double d = exactObstacleDistance(w, p);
  if (d > 0.0) return d;
  double depth = 0.0;
  for (const Shape& s : w.obstacles) depth = std::max(depth, depthInside(s, p));
  return -depth;
}

// The same for a segment, the depth sampled along it: without the sign, any r = 0 sweep that
// meets an obstacle would sit exactly on the threshold and nothing could be asserted about it.
double signedSegmentClearance(const World& w, const Vec2& a, const Vec2& b) {
  const double d = exactSegmentClearance(w, a, b);
  if (d > 0.0) return d;
  double worst = 0.0;
  for (int k = 0; k <= 64; ++k) worst = std::min(worst, signedClearance(w, a + (k / 64.0) * (b - a)));
  return worst;
}

// Blocked as World::discFree() defines it: closer than r, or touching when r = 0.
bool blockedBy(double clearance, double r) { return clearance < r || clearance == 0.0; }

bool exactSweptFree(const World& w, const Vec2& a, const Vec2& b, double r) {
  if (boundsSlack(w, a, r) < 0.0 || boundsSlack(w, b, r) < 0.0) return false;
  for (const Shape& s : w.obstacles) {
    if (blockedBy(segmentDistance(s, a, b), r)) return false;
  }
  return true;
}

// The exact first hit, with the distance of the runner-up (another obstacle or the bounds), and
// the first hit ignoring `range`.
struct ExactRay {
  std::optional<RayHit> hit;
  double unlimited = kInf;
  double runnerUp = kInf;
};

ExactRay exactRay(const World& w, const Vec2& origin, const Vec2& u, double range) {
  std::vector<std::pair<double, int>> hits;
  if (!contains(Shape{w.bounds}, origin)) {
    hits.emplace_back(0.0, -1);
  } else {
    double toEdge = kInf;
    for (int i = 0; i < 2; ++i) {
      if (u[i] > 0.0) toEdge = std::min(toEdge, (w.bounds.max[i] - origin[i]) / u[i]);
      if (u[i] < 0.0) toEdge = std::min(toEdge, (w.bounds.min[i] - origin[i]) / u[i]);
    }
    hits.emplace_back(toEdge, -1);
  }
  for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
    if (auto t = rayHit(w.obstacles[i], origin, u, kInf)) hits.emplace_back(*t, static_cast<int>(i));
  }
  std::sort(hits.begin(), hits.end());
  ExactRay out;
  out.unlimited = hits.front().first;
  if (hits.size() > 1) out.runnerUp = hits[1].first;
  if (out.unlimited <= range) {
    out.hit = RayHit{out.unlimited, origin + out.unlimited * u, hits.front().second};
  }
  return out;
}

// ---- random queries ----

struct QueryGen {
  const World& w;
  Rng rng;
  double extent;

  std::vector<std::array<Vec2, 3>> triangles;  // of the polygons, as CollisionWorld splits them

  QueryGen(const World& world, std::uint64_t seed)
      : w(world), rng(seed), extent(std::max(world.bounds.width(), world.bounds.height())) {
    for (const Shape& s : world.obstacles) {
      if (const auto* p = std::get_if<Polygon>(&s)) {
        for (const auto& t : triangulate(*p)) triangles.push_back(t);
      }
    }
  }

  // Mostly anywhere in and slightly around the bounds or close to an obstacle; sometimes exactly
  // on an edge of a polygon's triangles (its boundary, or a seam inside it).
  Vec2 point() {
    if (!triangles.empty() && rng.uniform() < 0.1) {
      const auto& t = triangles[rng.index(triangles.size())];
      const std::size_t e = rng.index(3);
      return t[e] + rng.uniform() * (t[(e + 1) % 3] - t[e]);
    }
    const double m = 0.05 * extent;
    Rect box{w.bounds.min - Vec2(m, m), w.bounds.max + Vec2(m, m)};
    if (!w.obstacles.empty() && rng.uniform() < 0.5) {
      box = boundingBox(w.obstacles[rng.index(w.obstacles.size())]);
      box.min -= Vec2(m, m);
      box.max += Vec2(m, m);
    }
    return {rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y())};
  }

  double radius() {
    const double u = rng.uniform();
    if (u < 0.1) return 0.0;
    if (u < 0.2) return rng.uniform(0.0, 1e-6);
    return rng.uniform(0.0, 0.05 * extent);
  }

  Vec2 unit() {
    const double t = rng.uniform(0.0, 2.0 * kPi);
    return {std::cos(t), std::sin(t)};
  }

  // Zero, very short, medium and very long (across the whole map).
  Vec2 segmentEnd(const Vec2& a) {
    const double u = rng.uniform();
    double length;
    if (u < 0.1) return a;
    if (u < 0.3) {
      length = std::pow(10.0, rng.uniform(-9.0, -3.0));
    } else if (u < 0.7) {
      length = rng.uniform(0.0, 0.1 * extent);
    } else {
      length = rng.uniform(0.1, 1.5) * extent;
    }
    return a + length * unit();
  }

  double range() { return rng.uniform() < 0.2 ? kInf : rng.uniform(0.0, 1.5 * extent); }
};

struct Tally {
  int disagreements = 0;
  int nearThreshold = 0;    // answers that differ where the exact clearance is within kTol...
  double widestNear = 0.0;  // ...of the threshold, by at most this much
  double worstError = 0.0;
  std::vector<std::string> examples;

  // A boolean answer that differs from the exact one: a disagreement unless the exact clearance
  // is within kTol of the threshold (`margin`).
  void differ(double margin, const std::string& what) {
    if (margin <= kTol) {
      ++nearThreshold;
      widestNear = std::max(widestNear, margin);
    } else {
      fail(what);
    }
  }

  void fail(const std::string& what) {
    ++disagreements;
    if (examples.size() < 5) examples.push_back(what);
  }
};

std::string str(const Vec2& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x() << ", " << v.y() << ")";
  return os.str();
}

void report(const std::string& world, const std::string& kind, int queries, const Tally& t) {
  std::cout << "[ compare ] " << world << " " << kind << ": " << queries << " queries, " << t.disagreements
            << " disagreements, " << t.nearThreshold << " near-threshold differences (within " << t.widestNear
            << "), worst distance error " << t.worstError << "\n";
  EXPECT_EQ(t.disagreements, 0) << world << " " << kind;
  for (const std::string& e : t.examples) ADD_FAILURE() << world << " " << kind << ": " << e;
}

// Draws `queries` random queries of each kind and checks every CollisionWorld answer against the
// exact one from core geometry.
void compareWithExact(const World& world, int queries, std::uint64_t seed) {
  SCOPED_TRACE("world " + world.name + ", seed " + std::to_string(seed));
  const CollisionWorld cw(world);
  QueryGen gen(world, seed);

  auto discMargin = [&](const Vec2& c, double r) {
    return std::min(std::abs(signedClearance(world, c) - r), std::abs(boundsSlack(world, c, r)));
  };
  auto sweptMargin = [&](const Vec2& a, const Vec2& b, double r) {
    return std::min({std::abs(signedSegmentClearance(world, a, b) - r), std::abs(boundsSlack(world, a, r)),
                     std::abs(boundsSlack(world, b, r))});
  };

  Tally disc;
  for (int i = 0; i < queries; ++i) {
    const Vec2 c = gen.point();
    const double r = gen.radius();
    if (cw.discFree(c, r) != world.discFree(c, r)) {
      disc.differ(discMargin(c, r), "discFree" + str(c) + " r=" + std::to_string(r));
    }
  }
  report(world.name, "discFree", queries, disc);

  Tally swept;
  for (int i = 0; i < queries; ++i) {
    const Vec2 a = gen.point();
    const Vec2 b = gen.segmentEnd(a);
    const double r = gen.radius();
    if (cw.sweptDiscFree(a, b, r) != exactSweptFree(world, a, b, r)) {
      swept.differ(sweptMargin(a, b, r),
                   "sweptDiscFree" + str(a) + "->" + str(b) + " r=" + std::to_string(r));
    }
  }
  report(world.name, "sweptDiscFree", queries, swept);

  // Radii set to the exact clearance plus a small offset, so every query probes the threshold
  // (uniform random queries almost never come within 1e-9 of it).
  Tally discNear, sweptNear;
  for (int i = 0; i < queries / 4; ++i) {
    const double offset = kNearOffsets[gen.rng.index(std::size(kNearOffsets))];
    const Vec2 a = gen.point();
    const Vec2 b = gen.segmentEnd(a);
    const double rDisc = exactObstacleDistance(world, a) + offset;
    if (std::isfinite(rDisc) && rDisc >= 0.0 && cw.discFree(a, rDisc) != world.discFree(a, rDisc)) {
      discNear.differ(discMargin(a, rDisc), "discFree" + str(a) + " clearance" + std::to_string(offset));
    }
    const double rSwept = exactSegmentClearance(world, a, b) + offset;
    if (std::isfinite(rSwept) && rSwept >= 0.0 &&
        cw.sweptDiscFree(a, b, rSwept) != exactSweptFree(world, a, b, rSwept)) {
      sweptNear.differ(sweptMargin(a, b, rSwept),
                       "sweptDiscFree" + str(a) + "->" + str(b) + " clearance" + std::to_string(offset));
    }
  }
  report(world.name, "discFree near contact", queries / 4, discNear);
  report(world.name, "sweptDiscFree near contact", queries / 4, sweptNear);

  Tally dist;
  for (int i = 0; i < queries; ++i) {
    const Vec2 p = gen.point();
    const double exact = exactObstacleDistance(world, p);
    const double got = cw.obstacleDistance(p);
    const double err = exact == got ? 0.0 : std::abs(exact - got);
    dist.worstError = std::max(dist.worstError, err);
    if (!(err <= kTol)) {
      dist.fail("obstacleDistance" + str(p) + " exact=" + std::to_string(exact) +
                " got=" + std::to_string(got));
    }
  }
  report(world.name, "obstacleDistance", queries, dist);

  Tally ray;
  for (int i = 0; i < queries; ++i) {
    const Vec2 origin = gen.point();
    const Vec2 u = gen.unit();
    const Vec2 direction = gen.rng.uniform(0.1, 10.0) * u;
    const double range = gen.range();
    const ExactRay exact = exactRay(world, origin, direction.normalized(), range);
    const std::optional<RayHit> got = cw.rayCast(origin, direction, range);
    const std::string what =
        "rayCast" + str(origin) + " dir " + str(direction) + " range " + std::to_string(range);
    if (got.has_value() != exact.hit.has_value()) {
      ray.differ(std::abs(exact.unlimited - range), what + (got ? ": hit" : ": no hit"));
      continue;
    }
    if (!got) continue;
    const double err = std::abs(got->distance - exact.hit->distance);
    ray.worstError = std::max(ray.worstError, err);
    const bool sameObstacle =
        got->obstacle == exact.hit->obstacle || exact.runnerUp - exact.unlimited <= kTol;
    if (!(err <= kTol) || !sameObstacle || !((got->point - exact.hit->point).norm() <= kTol)) {
      ray.fail(what + ": distance " + std::to_string(got->distance) + " vs " +
               std::to_string(exact.hit->distance) + ", obstacle " + std::to_string(got->obstacle) + " vs " +
               std::to_string(exact.hit->obstacle));
    }
  }
  report(world.name, "rayCast", queries, ray);
}

// ---- hand-built worlds ----

World rectWorld(std::uint64_t seed) {
  World w;
  w.name = "rects";
  Rng rng(seed);
  for (int i = 0; i < 26; ++i) {
    const Vec2 size(rng.uniform(10.0, 200.0), rng.uniform(10.0, 200.0));
    const Vec2 lo(rng.uniform(-50.0, 1000.0 - size.x() + 50.0), rng.uniform(-50.0, 1000.0 - size.y() + 50.0));
    w.obstacles.push_back(Rect{lo, lo + size});  // may overlap each other and the bounds' edge
  }
  w.obstacles.push_back(Rect{{0.0, 400.0}, {30.0, 450.0}});  // flush with the edge
  w.obstacles.push_back(Rect{{300.0, 300.0}, {400.0, 400.0}});
  w.obstacles.push_back(Rect{{400.0, 300.0}, {450.0, 350.0}});  // sharing an edge with the last
  return w;
}

World circleWorld(std::uint64_t seed) {
  World w;
  w.name = "circles";
  Rng rng(seed);
  for (int i = 0; i < 20; ++i) {
    w.obstacles.push_back(
        Circle{{rng.uniform(0.0, 1000.0), rng.uniform(0.0, 1000.0)}, rng.uniform(2.0, 90.0)});
  }
  w.obstacles.push_back(Circle{{500.0, 500.0}, 0.5});  // small
  return w;
}

Polygon star(const Vec2& c, double outer, double inner, int points) {
  std::vector<Vec2> v;
  for (int i = 0; i < 2 * points; ++i) {
    const double t = kPi * i / points;
    v.push_back(c + (i % 2 == 0 ? outer : inner) * Vec2(std::cos(t), std::sin(t)));
  }
  return Polygon(v);
}

// A comb: a spine of height `spine` with `teeth` teeth of `toothLength` on top of it.
Polygon comb(const Vec2& lo, int teeth, double toothWidth, double gap, double toothLength, double spine) {
  const double top = lo.y() + spine + toothLength;
  std::vector<Vec2> v{lo};
  const double right = lo.x() + teeth * toothWidth + (teeth - 1) * gap;
  v.emplace_back(right, lo.y());
  for (int i = teeth - 1; i >= 0; --i) {
    const double x0 = lo.x() + i * (toothWidth + gap);
    v.emplace_back(x0 + toothWidth, top);
    v.emplace_back(x0, top);
    if (i > 0) {
      v.emplace_back(x0, lo.y() + spine);
      v.emplace_back(x0 - gap, lo.y() + spine);
    }
  }
  return Polygon(v);
}

World polygonWorld() {
  World w;
  w.name = "polygons";
  w.obstacles.push_back(
      Polygon({{100, 100}, {300, 100}, {300, 150}, {150, 150}, {150, 300}, {100, 300}}));  // L
  w.obstacles.push_back(star({600, 250}, 150, 50, 5));
  w.obstacles.push_back(comb({100, 500}, 6, 20, 25, 200, 30));
  w.obstacles.push_back(Polygon({{700, 600}, {850, 620}, {900, 750}, {800, 880}, {680, 800}}));  // convex
  w.obstacles.push_back(Polygon({{450, 850}, {650, 900}, {450, 855}}));                          // sliver
  w.obstacles.push_back(Polygon({{400, 420}, {520, 420}, {520, 560}, {460, 480}, {400, 560}}));  // notch
  return w;
}

World thinWallWorld() {
  World w;
  w.name = "thin walls";
  w.obstacles.push_back(Rect{{500.0, 50.0}, {500.01, 950.0}});
  // A slanted wall 0.01 thick as a polygon, and a gap 0.01 wide between two rectangles.
  const Vec2 a(100, 100), b(400, 900);
  const Vec2 n = Vec2(b.y() - a.y(), a.x() - b.x()).normalized() * 0.01;
  w.obstacles.push_back(Polygon({a, b, b + n, a + n}));
  w.obstacles.push_back(Rect{{600.0, 100.0}, {900.0, 500.0}});
  w.obstacles.push_back(Rect{{600.0, 500.01}, {900.0, 900.0}});
  return w;
}

World mixedWorld() {
  World w = polygonWorld();
  w.name = "mixed";
  const World r = rectWorld(7), c = circleWorld(8);
  w.obstacles.insert(w.obstacles.end(), r.obstacles.begin(), r.obstacles.begin() + 10);
  w.obstacles.insert(w.obstacles.end(), c.obstacles.begin(), c.obstacles.begin() + 10);
  return w;
}

constexpr int kQueries = 100000;

TEST(CollisionWorld, MatchesExactGeometryOnRectangles) { compareWithExact(rectWorld(1), kQueries, 11); }
TEST(CollisionWorld, MatchesExactGeometryOnCircles) { compareWithExact(circleWorld(2), kQueries, 12); }
TEST(CollisionWorld, MatchesExactGeometryOnPolygons) { compareWithExact(polygonWorld(), kQueries, 13); }
TEST(CollisionWorld, MatchesExactGeometryOnThinWalls) { compareWithExact(thinWallWorld(), kQueries, 14); }
TEST(CollisionWorld, MatchesExactGeometryOnMixedShapes) { compareWithExact(mixedWorld(), kQueries / 4, 15); }

TEST(CollisionWorld, MatchesExactGeometryOnShippedMaps) {
  const std::filesystem::path dir = std::filesystem::path(RBSO_SOURCE_DIR) / "maps";
  int maps = 0;
  if (std::filesystem::is_directory(dir)) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".yaml") continue;
      World world;
      try {
        world = loadMap(entry.path().string());
      } catch (const MapFormatError& e) {
        if (e.key() != "map") throw;
        std::cout << "[ skip    ] " << entry.path().filename() << ": a scenario, not a map\n";
        continue;
      }
      // The exact oracle is linear in the obstacles: the large generated swarm maps (up to 2,000
      // rectangles) get fewer queries, at least 5,000 each, so that the suite stays quick under the
      // sanitizers (this test took 705 s under ASan at 100,000 queries per map).
      const std::size_t obstacles = std::max<std::size_t>(50, world.obstacles.size());
      const int queries = std::max(5000, static_cast<int>(kQueries * 50 / obstacles));
      compareWithExact(world, queries, 16 + maps);
      ++maps;
    }
  }
  if (maps == 0) GTEST_SKIP() << "no maps/*.yaml under " << dir;
}

// ---- focused cases ----

TEST(CollisionWorld, TouchingCountsAsFree) {
  World w;
  w.obstacles = {Rect{{100, 100}, {200, 200}}, Circle{{500, 500}, 50},
                 Polygon({{700, 100}, {900, 100}, {800, 300}})};
  const CollisionWorld cw(w);
  EXPECT_TRUE(cw.discFree({250, 150}, 50));  // box face
  EXPECT_FALSE(cw.discFree({250, 150}, 50 + 1e-8));
  EXPECT_TRUE(cw.discFree({203, 204}, 5));  // box corner (3-4-5)
  EXPECT_FALSE(cw.discFree({203, 204}, 5 + 1e-8));
  EXPECT_TRUE(cw.discFree({600, 500}, 50));  // circle
  EXPECT_FALSE(cw.discFree({600, 500}, 50 + 1e-8));
  EXPECT_TRUE(cw.discFree({800, 90}, 10));  // triangle edge
  EXPECT_FALSE(cw.discFree({800, 90}, 10 + 1e-8));
  EXPECT_TRUE(cw.discFree({5, 500}, 5));  // bounds
  EXPECT_FALSE(cw.discFree({5, 500}, 5 + 1e-8));
  EXPECT_TRUE(cw.sweptDiscFree({250, 60}, {250, 600}, 50));  // sweep along a face
  EXPECT_FALSE(cw.sweptDiscFree({250, 60}, {250, 600}, 50 + 1e-8));
  EXPECT_TRUE(cw.sweptDiscFree({400, 600}, {800, 600}, 50));  // grazing the circle's top
  EXPECT_FALSE(cw.sweptDiscFree({400, 600}, {800, 600}, 50 + 1e-8));
  // A point is blocked on an obstacle's boundary (closed obstacles) but free on the bounds' edge.
  EXPECT_FALSE(cw.discFree({200, 150}, 0));
  EXPECT_TRUE(cw.discFree({0, 700}, 0));
}

TEST(CollisionWorld, DecidesRightJustOutsideTheTolerance) {
  World w;
  w.obstacles = {Rect{{100, 100}, {200, 200}}, Circle{{500, 500}, 50},
                 Polygon({{700, 100}, {900, 100}, {800, 300}})};
  const CollisionWorld cw(w);
  for (const double e : {2e-9, 1e-8, 1e-6}) {
    SCOPED_TRACE("clearance offset " + std::to_string(e));
    // Sweeps passing a box face, a box corner, a circle and a triangle vertex at r -/+ e.
    EXPECT_TRUE(cw.sweptDiscFree({5, 205 + e}, {400, 205 + e}, 5));
    EXPECT_FALSE(cw.sweptDiscFree({5, 205 - e}, {400, 205 - e}, 5));
    const Vec2 d = Vec2(1, -1).normalized();
    const Vec2 corner(200, 200), n = Vec2(1, 1).normalized();
    EXPECT_TRUE(cw.sweptDiscFree(corner + (5 + e) * n - 100 * d, corner + (5 + e) * n + 100 * d, 5));
    EXPECT_FALSE(cw.sweptDiscFree(corner + (5 - e) * n - 100 * d, corner + (5 - e) * n + 100 * d, 5));
    EXPECT_TRUE(cw.sweptDiscFree({300, 555 + e}, {700, 555 + e}, 5));
    EXPECT_FALSE(cw.sweptDiscFree({300, 555 - e}, {700, 555 - e}, 5));
    EXPECT_TRUE(cw.sweptDiscFree({600, 305 + e}, {1000 - 5, 305 + e}, 5));
    EXPECT_FALSE(cw.sweptDiscFree({600, 305 - e}, {1000 - 5, 305 - e}, 5));
    EXPECT_TRUE(cw.sweptDiscFree({600, 300 + e}, {1000, 300 + e}, 0));  // a point sweep
    EXPECT_FALSE(cw.sweptDiscFree({600, 300 - e}, {1000, 300 - e}, 0));
    EXPECT_TRUE(cw.discFree({800, 305 + e}, 5));
    EXPECT_FALSE(cw.discFree({800, 305 - e}, 5));
  }
}

TEST(CollisionWorld, DiscWhollyInsideABigPolygonIsNotFree) {
  // fcl#418: FCL misses a shape lying wholly inside a closed mesh.
  World w;
  w.obstacles = {Polygon({{100, 100}, {900, 100}, {900, 900}, {500, 500}, {100, 900}})};
  const CollisionWorld cw(w);
  EXPECT_FALSE(cw.discFree({300, 300}, 5));
  EXPECT_FALSE(cw.discFree({300, 300}, 0));
  EXPECT_FALSE(cw.sweptDiscFree({200, 200}, {800, 200}, 5));
  EXPECT_FALSE(cw.sweptDiscFree({200, 200}, {800, 200}, 0));
  EXPECT_EQ(cw.obstacleDistance({300, 300}), 0.0);
  EXPECT_TRUE(cw.discFree({500, 800}, 5));  // in the notch
}

TEST(CollisionWorld, PointsOnTriangleSeamsAreInside) {
  // Polygons are triangulated; a point on an edge between two triangles must not slip through.
  const World w = polygonWorld();
  const CollisionWorld cw(w);
  int leaks = 0, samples = 0;
  for (const Shape& s : w.obstacles) {
    for (const auto& t : triangulate(std::get<Polygon>(s))) {
      for (int e = 0; e < 3; ++e) {
        for (int k = 0; k <= 100; ++k) {
          const Vec2 p = t[e] + (k / 100.0) * (t[(e + 1) % 3] - t[e]);
          ++samples;
          leaks += cw.discFree(p, 0);
          leaks += 1000 * (cw.obstacleDistance(p) != 0.0);
          leaks += 1000000 * cw.sweptDiscFree(p, p + Vec2(1e-9, 0), 0);
        }
      }
    }
  }
  EXPECT_EQ(leaks, 0) << "of " << samples;
}

TEST(CollisionWorld, SweepAcrossAThinWallIsBlocked) {
  World w;
  w.obstacles = {Rect{{500.0, 100.0}, {500.01, 900.0}}};
  const CollisionWorld cw(w);
  for (const double r : {0.0, 1e-6, 5.0}) {
    EXPECT_FALSE(cw.sweptDiscFree({10, 500}, {990, 500}, r)) << r;
    EXPECT_FALSE(cw.sweptDiscFree({499, 100}, {501, 900}, r)) << r;             // nearly along it
    EXPECT_TRUE(cw.discFree({10, 500}, r) && cw.discFree({990, 500}, r)) << r;  // both ends free
  }
  EXPECT_TRUE(cw.sweptDiscFree({400, 950}, {600, 950}, 5));  // above it
  EXPECT_TRUE(cw.sweptDiscFree({490, 100}, {490, 900}, 5));  // beside it
}

TEST(CollisionWorld, RobotsOverlappingExcludesIgnoreAndTouching) {
  CollisionWorld cw(World{});
  EXPECT_TRUE(cw.robotsOverlapping({100, 100}, 5).empty());  // no robots yet
  cw.setRobots({{100, 100}, {110, 100}, {120, 100}, {300, 300}}, 5);
  EXPECT_EQ(cw.robotsOverlapping({110, 100}, 5, 1), std::vector<int>{});  // neighbours touch only
  EXPECT_EQ(cw.robotsOverlapping({110, 100}, 5.000001, 1), (std::vector<int>{0, 2}));
  EXPECT_EQ(cw.robotsOverlapping({110, 100}, 5), std::vector<int>{1});
  EXPECT_EQ(cw.robotsOverlapping({110, 100}, 5.000001), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(cw.robotsOverlapping({300, 296}, 0), std::vector<int>{3});
  EXPECT_EQ(cw.robotsOverlapping({300, 295}, 0), std::vector<int>{});
  cw.setRobots({{300, 300}}, 1);  // replaces the discs
  EXPECT_EQ(cw.robotsOverlapping({110, 100}, 5), std::vector<int>{});
  EXPECT_EQ(cw.robotsOverlapping({301, 300}, 0.5), std::vector<int>{0});
}

TEST(CollisionWorld, RobotsOverlappingMatchesBruteForce) {
  Rng rng(21);
  CollisionWorld cw(World{});
  std::vector<Vec2> robots;
  for (int i = 0; i < 200; ++i) robots.emplace_back(rng.uniform(0, 1000), rng.uniform(0, 1000));
  cw.setRobots(robots, 5);
  int mismatches = 0;
  for (int q = 0; q < 20000; ++q) {
    const Vec2 c(rng.uniform(-20, 1020), rng.uniform(-20, 1020));
    const double r = rng.uniform(0, 60);
    const int ignore = static_cast<int>(rng.index(robots.size() + 1)) - 1;
    std::vector<int> expected;
    for (int i = 0; i < static_cast<int>(robots.size()); ++i) {
      if (i != ignore && (robots[static_cast<std::size_t>(i)] - c).norm() < r + 5) expected.push_back(i);
    }
    if (cw.robotsOverlapping(c, r, ignore) != expected) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(CollisionWorld, RayCastHitsTheBoundsWhenNothingIsInTheWay) {
  World w;
  w.bounds = Rect{{-100, 0}, {900, 500}};
  const CollisionWorld cw(w);
  auto hit = cw.rayCast({400, 250}, {3, 0}, 1e6);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->distance, 500);
  EXPECT_EQ(hit->obstacle, -1);
  EXPECT_TRUE(hit->point.isApprox(Vec2(900, 250)));
  hit = cw.rayCast({400, 250}, {-3, -4}, kInf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->distance, 312.5);  // reaches y = 0 at x = 212.5
  EXPECT_FALSE(cw.rayCast({400, 250}, {1, 0}, 499.9));
  hit = cw.rayCast({1000, 250}, {1, 0}, 10);  // outside the bounds: blocked at the origin
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 0.0);
}

TEST(CollisionWorld, RayCastStopsAtTheFirstObstacle) {
  World w;
  w.obstacles = {Rect{{600, 200}, {700, 300}}, Circle{{300, 250}, 20},
                 Polygon({{100, 0}, {150, 0}, {150, 500}})};
  const CollisionWorld cw(w);
  auto hit = cw.rayCast({400, 250}, {1, 0}, kInf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->distance, 200);
  EXPECT_EQ(hit->obstacle, 0);
  hit = cw.rayCast({400, 250}, {-1, 0}, kInf);
  ASSERT_TRUE(hit);
  EXPECT_DOUBLE_EQ(hit->distance, 80);
  EXPECT_EQ(hit->obstacle, 1);
  hit = cw.rayCast({650, 250}, {0, 1}, 5);  // inside an obstacle
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->distance, 0.0);
  EXPECT_EQ(hit->obstacle, 0);
  EXPECT_FALSE(cw.rayCast({400, 250}, {1, 0}, 199.0));
}

TEST(CollisionWorld, RayCastAgreesWithSphereTracing) {
  // compareWithExact() measures rays with core's rayHit() on both sides; this checks the hits
  // independently, by marching along the ray by the exact obstacle distance.
  const World w = mixedWorld();
  const CollisionWorld cw(w);
  Rng rng(41);
  int mismatches = 0, undecided = 0;
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 origin(rng.uniform(0, 1000), rng.uniform(0, 1000));
    const double t = rng.uniform(0.0, 2.0 * kPi);
    const Vec2 u(std::cos(t), std::sin(t));
    const auto hit = cw.rayCast(origin, u, kInf);
    ASSERT_TRUE(hit);  // the bounds stop every ray
    // March until within 1e-10 of an obstacle or past the hit reported.
    const double far = hit->distance + 1.0;
    double s = 0.0;
    int steps = 0;
    while (s < far && steps < 100000) {
      const double d = exactObstacleDistance(w, origin + s * u);
      if (d <= 1e-10) break;
      s += d;
      ++steps;
    }
    if (steps == 100000) {
      ++undecided;
      continue;
    }
    const double expected = std::min(s, far);
    if (hit->obstacle >= 0 || expected < hit->distance) {
      worst = std::max(worst, std::abs(expected - hit->distance));
      if (!(std::abs(expected - hit->distance) <= 1e-6)) ++mismatches;
    }
  }
  std::cout << "[ compare ] sphere tracing: worst ray distance difference " << worst << ", " << undecided
            << " undecided\n";
  EXPECT_EQ(mismatches, 0);
}

TEST(CollisionWorld, ObstacleDistanceIsZeroInsideAndExactOutside) {
  World w;
  w.obstacles = {Rect{{100, 100}, {200, 200}}, Circle{{500, 500}, 50},
                 Polygon({{700, 100}, {900, 100}, {900, 300}, {800, 150}, {700, 300}})};
  const CollisionWorld cw(w);
  EXPECT_EQ(cw.obstacleDistance({150, 150}), 0.0);
  EXPECT_EQ(cw.obstacleDistance({200, 150}), 0.0);  // on the boundary
  EXPECT_EQ(cw.obstacleDistance({510, 490}), 0.0);
  EXPECT_EQ(cw.obstacleDistance({720, 120}), 0.0);
  EXPECT_EQ(cw.obstacleDistance({890, 280}), 0.0);  // in one arm of the concave polygon
  EXPECT_NEAR(cw.obstacleDistance({800, 200}), 5000 / std::sqrt(32500.0), 1e-12);  // in the notch
  EXPECT_NEAR(cw.obstacleDistance({203, 204}), 5.0, 1e-12);
  EXPECT_NEAR(cw.obstacleDistance({500, 600}), 50.0, 1e-12);
  EXPECT_EQ(CollisionWorld(World{}).obstacleDistance({1, 1}), kInf);
}

TEST(CollisionWorld, BuildsOneObjectPerObstacle) {
  EXPECT_EQ(CollisionWorld(polygonWorld()).objectCount(), polygonWorld().obstacles.size());
  EXPECT_EQ(CollisionWorld(World{}).objectCount(), 0u);
}

TEST(CollisionWorld, RefusesMisuse) {
  const CollisionWorld cw(World{});
  EXPECT_THROW(cw.discFree({1, 1}, -1), GeometryError);
  EXPECT_THROW(cw.discFree({NAN, 1}, 1), GeometryError);
  EXPECT_THROW(cw.sweptDiscFree({1, 1}, {2, 2}, NAN), GeometryError);
  EXPECT_THROW(cw.rayCast({1, 1}, {0, 0}, 10), GeometryError);
  EXPECT_THROW(cw.rayCast({1, 1}, {1, 0}, -1), GeometryError);
  CollisionWorld mutableWorld(World{});
  EXPECT_THROW(mutableWorld.setRobots({{1, 1}}, 0), GeometryError);
}

TEST(CollisionWorld, ConcurrentQueriesAgreeWithSequentialOnes) {
  const World w = mixedWorld();
  const CollisionWorld cw(w);
  Rng rng(31);
  std::vector<Vec2> a, b;
  for (int i = 0; i < 20000; ++i) {
    a.emplace_back(rng.uniform(0, 1000), rng.uniform(0, 1000));
    b.emplace_back(a.back() + Vec2(rng.uniform(-100, 100), rng.uniform(-100, 100)));
  }
  auto run = [&](std::vector<double>& out) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      out.push_back(cw.discFree(a[i], 5) + 2.0 * cw.sweptDiscFree(a[i], b[i], 5) +
                    4.0 * cw.obstacleDistance(a[i]));
      const auto hit = cw.rayCast(a[i], b[i] - a[i], 300);
      out.push_back(hit ? hit->distance : -1.0);
    }
  };
  std::vector<double> sequential, first, second;
  run(sequential);
  std::thread t1([&] { run(first); });
  std::thread t2([&] { run(second); });
  t1.join();
  t2.join();
  EXPECT_EQ(first, sequential);
  EXPECT_EQ(second, sequential);
}

}  // namespace
}  // namespace rbso
