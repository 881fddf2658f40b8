#include "rbso/planning/geodesic_planner.hpp"

#include "exact_checker.hpp"
#include "visibility_graph_planner.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace rbso {
namespace {

using test::ExactChecker;
using test::pathClear;

constexpr double kRadius = 5.0;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::unique_ptr<GeodesicPlanner> makeGeodesic(const CollisionChecker& checker, int circleSegments = 0) {
  PlannerContext context;
  context.collision = &checker;
  if (circleSegments > 0) context.params = {{"circle_segments", std::to_string(circleSegments), {}}};
  return std::make_unique<GeodesicPlanner>(context);
}

// What every result must satisfy: starts at the start, ends at the goal when exact, a single point
// when invalid, otherwise clear for the disc by the exact independent check; length == pathLength.
void expectWellFormed(const World& world, const PlanResult& result, const Vec2& start, const Vec2& goal,
                      double r = kRadius) {
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.front(), start);
  if (result.status == PlanStatus::ExactSolution) {
    EXPECT_EQ(result.path.back(), goal);
  }
  if (result.status == PlanStatus::InvalidStart || result.status == PlanStatus::InvalidGoal ||
      result.status == PlanStatus::Timeout) {
    EXPECT_EQ(result.path.size(), 1u);
  }
  std::string why;
  EXPECT_TRUE(pathClear(world, result.path, r, &why)) << why << " (" << toString(result.status) << ")";
  EXPECT_DOUBLE_EQ(result.length, pathLength(result.path));
  EXPECT_GE(result.planningTime, 0.0);
}

World emptyWorld() {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  return w;
}

// ---- independent geometry for the hand-computed optima ----

// Convex hull, counter-clockwise, without collinear points (Andrew's monotone chain).
std::vector<Vec2> hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Vec2> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], pts[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(h[k - 1] - h[k - 2], pts[i - 1] - h[k - 2]) <= 0.0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The C-obstacle FreeSpace builds for a rectangle: the rectangle plus the regular n-gon of
// circumradius inflation / cos(pi / n), vertices at angles (j + 1/2) 2 pi / n (free_space.hpp).
std::vector<Vec2> grownRect(const Rect& rect, const FreeSpace& space) {
  const int n = space.circleSegments();
  const double rho = space.inflation() / std::cos(kPi / n);
  std::vector<Vec2> sums;
  for (const Vec2& c :
       {rect.min, Vec2(rect.max.x(), rect.min.y()), rect.max, Vec2(rect.min.x(), rect.max.y())}) {
    for (int j = 0; j < n; ++j) {
      const double a = (j + 0.5) * 2.0 * kPi / n;
      sums.push_back(c + rho * Vec2(std::cos(a), std::sin(a)));
    }
  }
  return hull(sums);
}

// Brute-force shortest paths among disjoint convex C-obstacles inside a box: the FULL visibility graph
// over every polygon vertex (no convexity or tangency pruning), exact segment-polygon tests, dense
// Dijkstra. Independent of FreeSpace, the R-tree and Boost.Graph.
class BruteForce {
 public:
  BruteForce(std::vector<std::vector<Vec2>> polygons, Rect box) : polygons_(std::move(polygons)), box_(box) {}

  // Shortest distance from s to g (inf when not connected).
  double shortest(const Vec2& s, const Vec2& g) const {
    std::vector<Vec2> nodes{s, g};
    for (const auto& poly : polygons_) {
      for (const Vec2& v : poly) {
        if (inBox(v) && !insideAny(v)) nodes.push_back(v);
      }
    }
    std::vector<double> dist(nodes.size(), kInf);
    std::vector<bool> done(nodes.size(), false);
    dist[0] = 0.0;
    for (;;) {
      std::size_t u = nodes.size();
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!done[i] && dist[i] < kInf && (u == nodes.size() || dist[i] < dist[u])) u = i;
      }
      if (u == nodes.size()) return kInf;
      if (u == 1) return dist[1];
      done[u] = true;
      for (std::size_t v = 0; v < nodes.size(); ++v) {
        if (done[v]) continue;
        const double d = dist[u] + (nodes[v] - nodes[u]).norm();
        if (d < dist[v] && visible(nodes[u], nodes[v])) dist[v] = d;
      }
    }
  }

  bool visible(const Vec2& a, const Vec2& b) const {
    if (!inBox(a) || !inBox(b)) return false;
    for (const auto& poly : polygons_) {
      if (crossesInterior(poly, a, b)) return false;
    }
    return true;
  }

 private:
  static constexpr double kEps = 1e-9;

  bool inBox(const Vec2& p) const {
    return p.x() >= box_.min.x() - kEps && p.x() <= box_.max.x() + kEps && p.y() >= box_.min.y() - kEps &&
           p.y() <= box_.max.y() + kEps;
  }
  bool insideAny(const Vec2& p) const {
    for (const auto& poly : polygons_) {
      if (crossesInterior(poly, p, p)) return true;
    }
    return false;
  }
  // True when [a, b] meets the interior of the convex counter-clockwise polygon deeper than kEps
  // (Cyrus-Beck clipping against the half-planes shrunk by kEps).
  static bool crossesInterior(const std::vector<Vec2>& poly, const Vec2& a, const Vec2& b) {
    double lo = 0.0, hi = 1.0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& p = poly[i];
      const Vec2 e = poly[(i + 1) % poly.size()] - p;
      const Vec2 outward = Vec2(e.y(), -e.x()).normalized();
      const double f0 = outward.dot(a - p) + kEps;  // < 0: strictly inside this half-plane
      const double df = outward.dot(b - a);
      if (std::abs(df) < 1e-15) {
        if (f0 >= 0.0) return false;
        continue;
      }
      const double t = -f0 / df;
      if (df > 0.0) {
        hi = std::min(hi, t);
      } else {
        lo = std::max(lo, t);
      }
      if (lo >= hi) return false;
    }
    return lo < hi;
  }

  std::vector<std::vector<Vec2>> polygons_;
  Rect box_;
};

// ---- hand-computed optima ----

TEST(GeodesicPlanner, EmptyMapGivesTheStraightSegment) {
  const World w = emptyWorld();
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  for (const Vec2& goal : {Vec2(20.0, 30.0), Vec2(180.0, 170.0), Vec2(5.0, 195.0)}) {
    const Vec2 start(30.0, 20.0);
    const PlanResult r = planner->plan({start, goal, kRadius}, StopCondition{});
    expectWellFormed(w, r, start, goal);
    ASSERT_EQ(r.status, PlanStatus::ExactSolution);
    ASSERT_EQ(r.path.size(), 2u);
    EXPECT_NEAR(r.length, (goal - start).norm(), 1e-12);
  }
  EXPECT_EQ(planner->meshStats(kRadius).corners, 0);  // the four corners of the bounds are reflex
}

TEST(GeodesicPlanner, DirectlyVisibleGoalIsTheStraightSegment) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 120.0}});
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  // Both below the box, and one pair grazing it: the disc touches the box's bottom side.
  for (const auto& [s, g] :
       {std::pair<Vec2, Vec2>{{20.0, 40.0}, {180.0, 60.0}}, {{20.0, 75.0}, {180.0, 75.0}}}) {
    const PlanResult r = planner->plan({s, g, kRadius}, StopCondition{});
    expectWellFormed(w, r, s, g);
    ASSERT_EQ(r.status, PlanStatus::ExactSolution);
    EXPECT_EQ(r.path.size(), 2u);
    EXPECT_NEAR(r.length, (g - s).norm(), 1e-12);
  }
}

// One square [80, 120]^2 between s = (40, 100) and g = (160, 100), r = 5, n = 32 segments.
//
// The C-obstacle P is convex (square + regular 32-gon of circumradius R = inflation / cos(pi / 32)).
// The shortest path from s to g round a convex P that blocks [s, g] is the shorter of the two chains
// of the convex hull of P and {s, g} between s and g (any shorter curve would have to cut the hull,
// and a convex region's boundary is the shortest curve enclosing it). By symmetry both chains are
// equally long; the test computes the upper one from its own hull. Tolerance 1e-9.
//
// Bracket against the true round corners (hand formula): the path that leaves s on the tangent to
// the circle of radius rho round the corner c = (80, 120), follows that circle to the top side, runs
// along y = 120 + rho and mirrors down to g has length
//   L(rho) = 2 (sqrt(D^2 - rho^2) + rho * alpha(rho)) + 40,  D = |c - s| = sqrt(2000),
//   alpha(rho) = atan2(20, 40) + asin(rho / D)   (the heading at s, turned back to 0 at the corner).
// L(r) is the true optimum of the disc (a lower bound: every geodesic path is valid for the disc);
// L(R) is a path outside P (P lies inside the circles of radius R and below y = 120 + R), hence an
// upper bound. With r = 5: L(r) = 134.639...
TEST(GeodesicPlanner, GoesRoundASquareAsTheHandComputedHullChain) {
  World w = emptyWorld();
  const Rect square{{80.0, 80.0}, {120.0, 120.0}};
  w.obstacles.push_back(square);
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker, 32);
  const Vec2 s(40.0, 100.0), g(160.0, 100.0);
  const PlanResult r = planner->plan({s, g, kRadius}, StopCondition{});
  expectWellFormed(w, r, s, g);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution);

  const FreeSpace& space = planner->freeSpace(kRadius);
  std::vector<Vec2> pts = grownRect(square, space);
  pts.push_back(s);
  pts.push_back(g);
  const std::vector<Vec2> h = hull(pts);  // counter-clockwise from the lowest-leftmost point, s
  const auto is = std::find(h.begin(), h.end(), s) - h.begin();
  const auto ig = std::find(h.begin(), h.end(), g) - h.begin();
  ASSERT_LT(is, ig);
  double lower = 0.0, upper = 0.0;
  for (auto i = is; i < ig; ++i) lower += (h[i + 1] - h[i]).norm();
  for (auto i = ig; i < static_cast<long>(h.size()); ++i) upper += (h[(i + 1) % h.size()] - h[i]).norm();
  EXPECT_NEAR(lower, upper, 1e-9);
  EXPECT_NEAR(r.length, upper, 1e-9);

  const double d = std::sqrt(2000.0);
  auto bracket = [&](double rho) {
    return 2.0 * (std::sqrt(d * d - rho * rho) + rho * (std::atan2(20.0, 40.0) + std::asin(rho / d))) + 40.0;
  };
  const double bigR = space.inflation() / std::cos(kPi / 32);
  EXPECT_NEAR(bracket(kRadius), 134.639, 1e-3);
  EXPECT_GE(r.length, bracket(kRadius) - 1e-9);
  EXPECT_LE(r.length, bracket(bigR) + 1e-9);
  EXPECT_NEAR(bigR - kRadius, planner->cornerExcess(kRadius), 1e-12);
}

// Two walls leave a corridor y in [90, 110] at x in [90, 110]; s = (40, 60), g = (160, 140), r = 5.
// The walls reach the map's edges, so every path goes through the corridor: round the corner
// c1 = (90, 90) of the lower wall (on the path's right), across along the inner tangent, round the
// corner c2 = (110, 110) of the upper wall (on its left), to g; symmetric under the half turn about
// (100, 100). With circles of radius rho round the corners (hand formula):
//   heading at s:      theta_s = atan2(c1 - s) + asin(rho / D1),  D1 = |c1 - s|
//   inner tangent:     theta_m = atan2(c2 - c1) - asin(2 rho / D),  D = |c2 - c1|, length sqrt(D^2 - 4 rho^2)
//   L(rho) = 2 (sqrt(D1^2 - rho^2) + rho (theta_s - theta_m)) + sqrt(D^2 - 4 rho^2).
// As for the square, L(r) <= geodesic <= L(R). The exact polygonal optimum comes from the brute-force
// visibility graph.
TEST(GeodesicPlanner, CrossesACorridorAlongTheHandComputedInnerTangent) {
  World w = emptyWorld();
  const Rect lowerWall{{90.0, 0.0}, {110.0, 90.0}}, upperWall{{90.0, 110.0}, {110.0, 200.0}};
  w.obstacles.push_back(lowerWall);
  w.obstacles.push_back(upperWall);
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker, 32);
  const Vec2 s(40.0, 60.0), g(160.0, 140.0);
  const PlanResult r = planner->plan({s, g, kRadius}, StopCondition{});
  expectWellFormed(w, r, s, g);
  ASSERT_EQ(r.status, PlanStatus::ExactSolution);

  const Vec2 c1(90.0, 90.0), c2(110.0, 110.0);
  auto hand = [&](double rho) {
    const double d1 = (c1 - s).norm(), d = (c2 - c1).norm();
    const double thetaS = std::atan2(c1.y() - s.y(), c1.x() - s.x()) + std::asin(rho / d1);
    const double thetaM = std::atan2(c2.y() - c1.y(), c2.x() - c1.x()) - std::asin(2.0 * rho / d);
    EXPECT_GT(thetaS, thetaM);  // the path turns right round c1
    return 2.0 * (std::sqrt(d1 * d1 - rho * rho) + rho * (thetaS - thetaM)) +
           std::sqrt(d * d - 4.0 * rho * rho);
  };
  const FreeSpace& space = planner->freeSpace(kRadius);
  const double bigR = space.inflation() / std::cos(kPi / 32);
  EXPECT_GE(r.length, hand(kRadius) - 1e-9);
  EXPECT_LE(r.length, hand(bigR) + 1e-9);

  // The walls' C-obstacles merge with the map's edge; the brute force clips them to the box itself.
  const Rect box = space.bounds();
  const BruteForce brute({grownRect(lowerWall, space), grownRect(upperWall, space)}, box);
  EXPECT_NEAR(r.length, brute.shortest(s, g), 1e-9);
}

// The geodesic length equals the brute-force optimum over the full visibility graph of the exact
// C-obstacles, on small random maps whose C-obstacles are disjoint and convex (gaps 15 > 2 r).
TEST(GeodesicPlanner, MatchesABruteForceVisibilityGraphOnSmallMaps) {
  int compared = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    Rng rng(seed);
    RectMapSpec spec;
    spec.bounds = {{0.0, 0.0}, {300.0, 300.0}};
    spec.count = 6;
    spec.minSize = 15.0;
    spec.maxSize = 70.0;
    spec.minGap = 15.0;
    const World w = generateRectMap(spec, rng);
    const std::vector<Vec2> points = sampleFreePoints(w, 12, kRadius, 0.0, rng);
    const ExactChecker checker(w);
    auto planner = makeGeodesic(checker, 16);
    const FreeSpace& space = planner->freeSpace(kRadius);
    std::vector<std::vector<Vec2>> polygons;
    for (const Shape& shape : w.obstacles) polygons.push_back(grownRect(std::get<Rect>(shape), space));
    const BruteForce brute(polygons, space.bounds());
    for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
      const Vec2 &s = points[i], &g = points[i + 1];
      if (space.blocked(s) || space.blocked(g)) continue;  // band points: the brute force has no answer
      const PlanResult r = planner->plan({s, g, kRadius}, StopCondition{});
      expectWellFormed(w, r, s, g);
      ASSERT_EQ(r.status, PlanStatus::ExactSolution) << "seed " << seed;
      const double expected = brute.shortest(s, g);
      if (r.path.size() == 2 && !brute.visible(s, g)) {
        // The direct segment is judged by the disc alone and may cut a corner's band: never longer.
        EXPECT_LE(r.length, expected + 1e-9) << "seed " << seed;
      } else {
        EXPECT_NEAR(r.length, expected, 1e-9) << "seed " << seed << " query " << i;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 30);
}

// ---- properties on paper-style maps (FCL collision world, exact independent path check) ----

struct PaperMap {
  World world;
  std::vector<Vec2> points;
};

PaperMap paperMap(std::uint64_t seed, int points) {
  Rng rng(seed);
  PaperMap m;
  m.world = generateRectMap(RectMapSpec{}, rng);
  m.points = sampleFreePoints(m.world, points, kRadius, 0.0, rng);
  return m;
}

TEST(GeodesicPlanner, PaperMapPathsAreValidShortestAndSymmetric) {
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    const PaperMap m = paperMap(seed, 24);
    const CollisionWorld collision(m.world);
    auto planner = makeGeodesic(collision);
    const auto n = m.points.size();
    std::vector<std::vector<double>> d(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& s = m.points[i];
      const std::vector<PlanResult> row =
          planner->planRows({{s}, m.points, kRadius}, StopCondition{}).front();
      ASSERT_EQ(row.size(), n);
      for (std::size_t j = 0; j < n; ++j) {
        const Vec2& g = m.points[j];
        const PlanResult& r = row[j];
        SCOPED_TRACE("seed " + std::to_string(seed) + ", " + std::to_string(i) + " -> " + std::to_string(j));
        expectWellFormed(m.world, r, s, g);
        ASSERT_EQ(r.status, PlanStatus::ExactSolution);  // gaps >= 30 > 2 r: the free space is connected
        for (std::size_t k = 1; k < r.path.size(); ++k) {
          ASSERT_TRUE(collision.sweptDiscFree(r.path[k - 1], r.path[k], kRadius)) << "segment " << k - 1;
        }
        EXPECT_GE(r.length, (g - s).norm() - 1e-9);
        d[i][j] = r.length;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(d[i][i], 0.0);
      for (std::size_t j = 0; j < n; ++j) {
        EXPECT_NEAR(d[i][j], d[j][i], 1e-6) << "seed " << seed << ": " << i << ", " << j;
        for (std::size_t k = 0; k < n; k += 5) {
          EXPECT_LE(d[i][j], d[i][k] + d[k][j] + 1e-6)
              << "seed " << seed << ": " << i << ", " << k << ", " << j;
        }
      }
    }
  }
}

TEST(GeodesicPlanner, PlanManyRowEqualsPlanPerGoal) {
  const PaperMap m = paperMap(21, 30);
  const CollisionWorld collision(m.world);
  auto many = makeGeodesic(collision);
  auto single = makeGeodesic(collision);  // a fresh instance: no shared caches
  std::vector<Vec2> goals(m.points.begin() + 1, m.points.end());
  goals.push_back(Vec2(-50.0, 10.0));  // invalid goals in the row stay per-goal statuses
  for (std::size_t i = 0; i < 5; ++i) {
    const Vec2& s = m.points[i * 6];
    const std::vector<PlanResult> row = many->planRows({{s}, goals, kRadius}, StopCondition{}).front();
    ASSERT_EQ(row.size(), goals.size());
    for (std::size_t j = 0; j < goals.size(); ++j) {
      const PlanResult one = single->plan({s, goals[j], kRadius}, StopCondition{});
      EXPECT_EQ(row[j].status, one.status) << i << " -> " << j;
      EXPECT_EQ(row[j].path, one.path) << i << " -> " << j;
      EXPECT_EQ(row[j].length, one.length) << i << " -> " << j;
    }
    EXPECT_EQ(row.back().status, PlanStatus::InvalidGoal);
  }
}

// Every other registered planner's exact solutions are never shorter than the geodesic, up to the
// documented corner bound: the geodesic is optimal among the conservative polygons, while the other
// planners may cut the thin band round the corners that only the exact disc test allows. Geodesic
// <= true optimum + d * Theta (geodesic_planner.hpp), so any valid path has length >= geodesic -
// d * Theta; Theta, the turning of the true optimum, is taken as that of the geodesic path plus pi
// (a generous margin for the difference). The smallest margins seen are recorded.
// OMPL 1.5 planners that take the whole test binary down when run here (reported to their owner):
// lazylbtrrt fails an assertion in LPAstarOnGraph::removeEdge during its first query, qrrt segfaults
// in MultiQuotient::setProblemDefinition when constructed.
bool isKnownToCrash(const std::string& name) { return name == "lazylbtrrt" || name == "qrrt"; }

TEST(GeodesicPlanner, NoRegisteredPlannerIsShorter) {
  registerBuiltinPlanners();
  double smallestMargin = kInf;  // over every compared query
  double smallestDetour = kInf;  // over the queries whose geodesic is not the straight segment
  int compared = 0;
  for (std::uint64_t seed : {11u, 12u}) {
    const PaperMap m = paperMap(seed, 40);
    const CollisionWorld collision(m.world);
    auto geodesic = makeGeodesic(collision);
    const double excess = geodesic->cornerExcess(kRadius);
    for (const std::string& name : plannerRegistry().names()) {
      if (name == "geodesic" || isKnownToCrash(name)) continue;
      PlannerContext context;
      context.collision = &collision;
      context.seed = seed;
      auto other = plannerRegistry().create(name, context, {"test", 0}, "planner.name");
      // Reactive planners are fast: 20 queries per map. The others (sampling-based, each query
      // bounded by its own time_limit and 0.2 s) get 3 queries on the first map only.
      const std::size_t queries = other->caps().reactive ? 20 : seed == 11u ? 3 : 0;
      for (std::size_t q = 0; q < queries; ++q) {
        const Vec2 &s = m.points[2 * q], &g = m.points[2 * q + 1];
        const PlanResult mine = geodesic->plan({s, g, kRadius}, StopCondition{});
        ASSERT_TRUE(mine.solved());
        const PlanResult theirs = other->plan({s, g, kRadius}, StopCondition::after(0.2));
        if (!theirs.solved()) continue;
        double turning = 0.0;
        for (std::size_t k = 1; k + 1 < mine.path.size(); ++k) {
          const Vec2 a = mine.path[k] - mine.path[k - 1], b = mine.path[k + 1] - mine.path[k];
          turning += std::abs(std::atan2(cross(a, b), a.dot(b)));
        }
        const double slack = excess * (turning + kPi) + 1e-6;
        EXPECT_GE(theirs.length, mine.length - slack)
            << name << ", seed " << seed << ", query " << q << ": " << theirs.length << " < " << mine.length;
        smallestMargin = std::min(smallestMargin, theirs.length - mine.length);
        if (mine.path.size() > 2) smallestDetour = std::min(smallestDetour, theirs.length - mine.length);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 150);  // the five Bug planners alone make 200 queries
  RecordProperty("smallest_margin", std::to_string(smallestMargin));
  RecordProperty("smallest_margin_round_obstacles", std::to_string(smallestDetour));
}

// ---- statuses, band points, parameters ----

TEST(GeodesicPlanner, InvalidStartAndGoal) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 120.0}});
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  const Vec2 free(20.0, 20.0), inside(100.0, 100.0), touching(100.0, 77.0), outside(-10.0, 50.0);
  for (const Vec2& bad : {inside, touching, outside, Vec2(kInf, 1.0)}) {
    const PlanResult a = planner->plan({bad, free, kRadius}, StopCondition{});
    EXPECT_EQ(a.status, PlanStatus::InvalidStart);
    ASSERT_EQ(a.path.size(), 1u);
    const PlanResult b = planner->plan({free, bad, kRadius}, StopCondition{});
    EXPECT_EQ(b.status, PlanStatus::InvalidGoal);
    EXPECT_EQ(b.path, std::vector<Vec2>{free});
  }
  const std::vector<PlanResult> row =
      planner->planRows({{inside}, {free, free}, kRadius}, StopCondition{}).front();
  ASSERT_EQ(row.size(), 2u);
  for (const PlanResult& r : row) EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  // Touching the obstacle is free: the disc centred 5 below the box's bottom side.
  const Vec2 contact(100.0, 75.0);
  const PlanResult c = planner->plan({free, contact, kRadius}, StopCondition{});
  expectWellFormed(w, c, free, contact);
  EXPECT_EQ(c.status, PlanStatus::ExactSolution);
}

// The goal's room (70..130)^2 is closed: no path; the approximate path ends at the reached vertex
// nearest to the goal and is clear.
TEST(GeodesicPlanner, UnreachableGoalIsApproximateAndEndsNearest) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{60.0, 60.0}, {140.0, 70.0}});
  w.obstacles.push_back(Rect{{60.0, 130.0}, {140.0, 140.0}});
  w.obstacles.push_back(Rect{{60.0, 60.0}, {70.0, 140.0}});
  w.obstacles.push_back(Rect{{130.0, 60.0}, {140.0, 140.0}});
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  const Vec2 start(20.0, 20.0), goal(100.0, 100.0);
  const PlanResult r = planner->plan({start, goal, kRadius}, StopCondition{});
  expectWellFormed(w, r, start, goal);
  EXPECT_EQ(r.status, PlanStatus::ApproximateSolution);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LT((r.path.back() - goal).norm(), (start - goal).norm());
  // The nearest vertices: the ends of the outline's corner arcs, about sqrt(45^2 + 40^2) = 60.2 away.
  EXPECT_LT((r.path.back() - goal).norm(), 61.0);
  // From inside the room, the outside is unreachable too, and the room's own goals are reachable.
  const PlanResult back = planner->plan({goal, start, kRadius}, StopCondition{});
  EXPECT_EQ(back.status, PlanStatus::ApproximateSolution);
  EXPECT_TRUE(planner->plan({goal, {120.0, 120.0}, kRadius}, StopCondition{}).solved());
}

TEST(GeodesicPlanner, ExpiredStopConditionTimesOut) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 120.0}});
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  StopCondition expired;
  expired.deadline = std::chrono::steady_clock::now();
  const PlanResult r = planner->plan({{20.0, 100.0}, {180.0, 100.0}, kRadius}, expired);
  EXPECT_EQ(r.status, PlanStatus::Timeout);
  EXPECT_EQ(r.path.size(), 1u);
  // The next query, without a limit, succeeds.
  EXPECT_TRUE(planner->plan({{20.0, 100.0}, {180.0, 100.0}, kRadius}, StopCondition{}).solved());
}

// A start or goal inside the thin band FreeSpace blocks round a corner (free for the disc) joins the
// mesh through the disc test and reaches everything, within the documented 2 w (w the band width) of
// the visibility graph, which linked such a point to every vertex the disc sees (seen both shorter
// and longer: the mesh also lets the point see past vertices through the band). Every path is
// checked by the exact independent test.
TEST(GeodesicPlanner, ReachesAndLeavesPointsInTheCornerBand) {
  World w = emptyWorld();
  const Rect box{{70.0, 80.0}, {130.0, 120.0}};
  w.obstacles.push_back(box);
  const ExactChecker checker(w);
  for (int n : {32, 128}) {
    auto planner = makeGeodesic(checker, n);
    const FreeSpace& space = planner->freeSpace(kRadius);
    // Halfway into the band at a corner-polygon vertex of the top-right corner, where it is widest.
    const double a = (n / 8 + 0.5) * 2.0 * kPi / n;
    const Vec2 band =
        box.max + (kRadius + 0.5 * planner->cornerExcess(kRadius)) * Vec2(std::cos(a), std::sin(a));
    ASSERT_TRUE(space.blocked(band));
    ASSERT_TRUE(checker.discFree(band, kRadius));
    reference::VisibilityGraphPlanner graph(checker, n);
    const double bound = 2.0 * space.maxBandWidth() + 1e-9;
    for (const Vec2& other : {Vec2(20.0, 100.0), Vec2(100.0, 190.0), Vec2(180.0, 20.0)}) {
      const PlanResult to = planner->plan({other, band, kRadius}, StopCondition{});
      expectWellFormed(w, to, other, band);
      EXPECT_EQ(to.status, PlanStatus::ExactSolution) << "n " << n;
      const PlanResult from = planner->plan({band, other, kRadius}, StopCondition{});
      expectWellFormed(w, from, band, other);
      EXPECT_EQ(from.status, PlanStatus::ExactSolution) << "n " << n;
      const double old = graph.plan({other, band, kRadius}, StopCondition{}).length;
      for (const double length : {to.length, from.length}) {
        EXPECT_NEAR(length, old, bound) << "n " << n;
      }
      EXPECT_GE(to.length, (other - band).norm() - 1e-9);
    }
  }
}

TEST(GeodesicPlanner, SameQueryGivesTheSamePath) {
  const PaperMap m = paperMap(5, 10);
  const CollisionWorld collision(m.world);
  auto a = makeGeodesic(collision);
  auto b = makeGeodesic(collision);
  for (std::size_t i = 0; i + 1 < m.points.size(); ++i) {
    const PlanRequest q{m.points[i], m.points[i + 1], kRadius};
    const PlanResult first = a->plan(q, StopCondition{});
    EXPECT_EQ(first.path, a->plan(q, StopCondition{}).path);
    EXPECT_EQ(first.path, b->plan(q, StopCondition{}).path);
  }
  EXPECT_EQ(a->meshStats(kRadius).triangles, b->meshStats(kRadius).triangles);
}

TEST(GeodesicPlanner, KeepsOneGraphPerRadius) {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{70.0, 80.0}, {130.0, 120.0}});
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker, 32);
  const NavMeshStats five = planner->meshStats(5.0);
  EXPECT_EQ(five.corners, 32);   // four corners of 8 polygon vertices each
  EXPECT_EQ(five.vertices, 36);  // and the four corners of the shrunk bounds
  // A ring with a hole, V = 36 vertices: a triangulation has V + 2 * (holes) - 2 = 36 triangles.
  EXPECT_EQ(five.triangles, 36);
  EXPECT_DOUBLE_EQ(planner->freeSpace(8.0).robotRadius(), 8.0);
  EXPECT_DOUBLE_EQ(planner->freeSpace(5.0).robotRadius(), 5.0);
  // The bigger disc goes round farther.
  const Vec2 s(20.0, 100.0), g(180.0, 100.0);
  EXPECT_LT(planner->plan({s, g, 5.0}, StopCondition{}).length,
            planner->plan({s, g, 8.0}, StopCondition{}).length);
}

TEST(GeodesicPlanner, RejectsBadRadius) {
  const World w = emptyWorld();
  const ExactChecker checker(w);
  auto planner = makeGeodesic(checker);
  for (double r : {-1.0, std::nan(""), kInf}) {
    EXPECT_THROW(planner->plan({{20.0, 20.0}, {50.0, 50.0}, r}, StopCondition{}), GeometryError);
    EXPECT_THROW((void)planner->planRows({{{20.0, 20.0}}, {{1.0, 1.0}}, r}, StopCondition{}).front(),
                 GeometryError);
  }
}

TEST(GeodesicPlanner, IsRegisteredWithItsCapsAndParameters) {
  registerBuiltinPlanners();
  const World w = emptyWorld();
  const ExactChecker checker(w);
  PlannerContext context;
  context.collision = &checker;
  context.params = {{"circle_segments", "48", {"scenario.yaml", 3}}};
  auto planner = plannerRegistry().create("geodesic", context, {"test", 0}, "planner.name");
  EXPECT_FALSE(plannerRegistry().summary("geodesic").empty());
  const PlannerCaps caps = planner->caps();
  EXPECT_TRUE(caps.multiQuery);
  EXPECT_TRUE(caps.deterministic);
  EXPECT_FALSE(caps.optimizing);
  EXPECT_FALSE(caps.reactive);
  const std::vector<ParamInfo> params = planner->params();
  ASSERT_EQ(params.size(), 2u);
  EXPECT_EQ(params[0].key, "circle_segments");
  EXPECT_EQ(params[0].value, "48");
  EXPECT_EQ(params[0].type, "integer");
  EXPECT_EQ(params[1].key, "threads");
  EXPECT_TRUE(caps.rowSearch);

  context.params = {{"circle_segments", "4", {"scenario.yaml", 3}}};
  EXPECT_THROW(std::make_unique<GeodesicPlanner>(context), ConfigError);
  context.params = {{"sensor_range", "10", {"scenario.yaml", 4}}};
  EXPECT_THROW(std::make_unique<GeodesicPlanner>(context), ConfigError);
  context.params = {};
  context.collision = nullptr;
  EXPECT_THROW(std::make_unique<GeodesicPlanner>(context), Error);
}

}  // namespace
}  // namespace rbso
