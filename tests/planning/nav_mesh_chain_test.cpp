// The chains of the navigation mesh (NavMesh::chainRun and friends, private to planning/), which
// Polyanya's chain roots walk: checked against the FreeSpace rings they come from, computed here
// from the ring points alone.
#include "nav_mesh.hpp"
#include "polyanya.hpp"

#include "rbso/core/geometry.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/world.hpp"
#include "rbso/formats/map_generator.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/planning/free_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rbso {
namespace {

constexpr double kChainTurning = planning_detail::NavMesh::kChainTurning;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

World chainWorld() {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {400.0, 300.0}};
  w.obstacles.push_back(Rect{{40.0, 40.0}, {120.0, 90.0}});
  w.obstacles.push_back(Rect{{100.0, 70.0}, {150.0, 160.0}});  // overlaps the first
  w.obstacles.push_back(Circle{{250.0, 80.0}, 30.0});
  w.obstacles.push_back(Polygon({{300.0, 150.0}, {360.0, 170.0}, {330.0, 230.0}}));
  return w;
}

TEST(NavMeshChains, RunsWalkTheRingsWithTheirLengthsAndStopWhereTheyMust) {
  const World world = chainWorld();
  const FreeSpace space(world, 5.0, 32);
  const planning_detail::NavMesh mesh(space);
  std::map<std::pair<double, double>, int> idOf;
  std::map<std::pair<double, double>, int> occurrences;
  for (std::size_t v = 0; v < mesh.points().size(); ++v)
    idOf[{mesh.points()[v].x(), mesh.points()[v].y()}] = int(v);
  for (const auto& ring : space.rings()) {
    for (const Vec2& p : ring) ++occurrences[{p.x(), p.y()}];
  }
  int chains = 0, longest = 0;
  for (const auto& ring : space.rings()) {
    const int n = static_cast<int>(ring.size());
    if (n < 3) continue;
    auto at = [&](int i) -> const Vec2& { return ring[static_cast<std::size_t>(((i % n) + n) % n)]; };
    auto turning = [&](int i) {  // exterior angle at ring position i, > 0 for a right turn
      const Vec2 in = at(i) - at(i - 1), out = at(i + 1) - at(i);
      return std::atan2(-cross(in, out), in.dot(out));
    };
    auto bend = [&](int i) {
      const Vec2 in = at(i) - at(i - 1), out = at(i + 1) - at(i);
      return cross(in, out) <= 1e-9 * in.norm() * out.norm();
    };
    auto shared = [&](int i) { return occurrences[{at(i).x(), at(i).y()}] > 1; };
    for (int i = 0; i < n; ++i) {
      const int v = idOf.at({at(i).x(), at(i).y()});
      for (const int dir : {1, -1}) {
        const int run = mesh.chainRun(v, dir);
        if (shared(i)) {
          EXPECT_EQ(run, 0) << "a vertex on two rings has no chain";
          continue;
        }
        ASSERT_LE(run, n - 2);
        double length = 0.0, turned = 0.0;
        for (int k = 0; k <= run + 1; ++k) {
          const int w = mesh.chainVertex(v, dir, k);
          EXPECT_EQ(mesh.points()[static_cast<std::size_t>(w)], at(i + dir * k)) << "offset " << k;
          EXPECT_NEAR(mesh.chainLength(v, dir, k), length, 1e-9 * (1.0 + length));
          EXPECT_EQ(mesh.chainOffset(v, dir, w), k <= run ? k : -1);
          length += (at(i + dir * (k + 1)) - at(i + dir * k)).norm();
          if (k >= 1 && k <= run) {
            EXPECT_TRUE(bend(i + dir * k)) << "a run holds bend vertices only";
            turned += turning(i + dir * k);
          }
        }
        EXPECT_LE(turned, kChainTurning + 1e-9);
        // Maximal: the next vertex is not a bend, is shared, would pass the cap (up to rounding: the
        // mesh sums the turning in a sliding window), or the ring ends.
        const int next = i + dir * (run + 1);
        EXPECT_TRUE(run == n - 2 || !bend(next) || shared(next) ||
                    turned + turning(next) > kChainTurning - 1e-9)
            << "ring vertex " << i << " dir " << dir << " run " << run;
        if (run > 0) ++chains;
        longest = std::max(longest, run);
      }
    }
  }
  EXPECT_GT(chains, 0);
  // A polygonised quarter circle (32 segments per circle: 8 per quarter) is one run at least.
  EXPECT_GE(longest, 8);
}

// Point location and band entries read the triangles through a grid of their boxes: the same
// answers as the predicates applied to every triangle.
TEST(NavMeshIndex, LocateAndEntriesEqualEveryTriangleTested) {
  const World world = chainWorld();
  const FreeSpace space(world, 5.0, 32);
  const planning_detail::NavMesh mesh(space);
  const double tol = space.tolerance();
  const auto& pts = mesh.points();
  auto corner = [&](const planning_detail::NavMesh::Triangle& t, int i) -> const Vec2& {
    return pts[static_cast<std::size_t>(t.v[static_cast<std::size_t>(i % 3)])];
  };
  auto inBox = [&](const planning_detail::NavMesh::Triangle& t, const Vec2& lo, const Vec2& hi) {
    const Vec2 a = corner(t, 0).cwiseMin(corner(t, 1)).cwiseMin(corner(t, 2)) - Vec2(tol, tol);
    const Vec2 b = corner(t, 0).cwiseMax(corner(t, 1)).cwiseMax(corner(t, 2)) + Vec2(tol, tol);
    return a.x() <= hi.x() && lo.x() <= b.x() && a.y() <= hi.y() && lo.y() <= b.y();
  };
  Rng rng(7);
  int located = 0, entered = 0;
  std::vector<int> where;
  std::vector<std::pair<int, int>> entries;
  for (int i = 0; i < 3000; ++i) {
    // A third of the points a little off a boundary vertex (band points), the rest anywhere.
    Vec2 p(rng.uniform(-20.0, 420.0), rng.uniform(-20.0, 320.0));
    if (i % 3 == 0) {
      p = pts[static_cast<std::size_t>(rng.index(pts.size()))] +
          Vec2(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    }
    const double reach = rng.uniform(0.0, 3.0);
    std::vector<int> expectedWhere;
    std::vector<std::pair<int, int>> expectedEntries;
    for (std::size_t id = 0; id < mesh.triangles().size(); ++id) {
      const auto& t = mesh.triangles()[id];
      bool inside = inBox(t, p, p);
      for (int k = 0; k < 3 && inside; ++k) {
        const Vec2 e = corner(t, k + 1) - corner(t, k);
        inside = cross(e, p - corner(t, k)) >= -tol * e.norm();
      }
      if (inside) expectedWhere.push_back(static_cast<int>(id));
      if (!inBox(t, p - Vec2(reach, reach), p + Vec2(reach, reach))) continue;
      for (int k = 0; k < 3; ++k) {
        if (t.next[static_cast<std::size_t>(k)] >= 0) continue;
        const Vec2& a = corner(t, k);
        const Vec2 ab = corner(t, k + 1) - a;
        if (ab.squaredNorm() == 0.0 || cross(ab, p - a) >= 0.0) continue;
        const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
        if ((a + u * ab - p).norm() <= reach) expectedEntries.emplace_back(static_cast<int>(id), k);
      }
    }
    mesh.locate(p, where);
    ASSERT_EQ(where, expectedWhere) << "point " << i;
    mesh.entries(p, reach, entries);
    ASSERT_EQ(entries, expectedEntries) << "point " << i;
    located += !where.empty();
    entered += !entries.empty();
  }
  EXPECT_GT(located, 1000);
  EXPECT_GT(entered, 100);
}

// Large meshes build their independent parts on two threads; with one, the mesh is the same.
TEST(NavMeshIndex, MeshDoesNotDependOnTheThreads) {
  RectMapSpec spec;
  spec.bounds = {{0.0, 0.0}, {2000.0, 2000.0}};
  spec.count = 120;
  Rng mapRng(43);
  const FreeSpace space(generateRectMap(spec, mapRng), 5.0, 128);
  setThreadBudget(1);
  const planning_detail::NavMesh one(space);
  setThreadBudget(2);
  const planning_detail::NavMesh two(space);
  setThreadBudget(0);
  ASSERT_GT(one.points().size(), 8192u);  // twice the points from which the build goes parallel
  ASSERT_EQ(one.points(), two.points());
  ASSERT_EQ(one.triangles().size(), two.triangles().size());
  for (std::size_t t = 0; t < one.triangles().size(); ++t) {
    ASSERT_EQ(one.triangles()[t].v, two.triangles()[t].v) << t;
    ASSERT_EQ(one.triangles()[t].next, two.triangles()[t].next) << t;
  }
  for (int v = 0; v < static_cast<int>(one.points().size()); ++v) {
    ASSERT_EQ(one.corner(v), two.corner(v)) << v;
    for (const int dir : {1, -1}) {
      ASSERT_EQ(one.chainRun(v, dir), two.chainRun(v, dir)) << v;
      ASSERT_EQ(one.chainLength(v, dir, one.chainRun(v, dir)), two.chainLength(v, dir, two.chainRun(v, dir)));
    }
  }
}

// A chain's ray along a ring edge that starts at an end of the entry edge leaves the triangle at
// once; a side test against its line put a triangle vertex lying on that line behind the start on
// the wrong side, and the search lost the rest of the cone. The walls here have the same x extent,
// and a constrained triangulation without the Delaunay flips makes such triangles at the
// corridor's mouths: the search must find the lengths it finds on the planner's Delaunay mesh.
// (On other maps such a triangulation still gives longer paths at times: docs/geodesic.md.)
TEST(MeshSearch, ChainRaysStartingAtTheEntryEdgeKeepTheirCone) {
  World corridor;
  corridor.bounds = Rect{{0.0, 0.0}, {200.0, 200.0}};
  corridor.obstacles.push_back(Rect{{90.0, 0.0}, {110.0, 90.0}});
  corridor.obstacles.push_back(Rect{{90.0, 110.0}, {110.0, 200.0}});
  const FreeSpace space(corridor, 5.0, 32);
  const planning_detail::NavMesh delaunay(space);
  const planning_detail::NavMesh plain(space, planning_detail::NavMesh::Triangulation::Constrained);
  planning_detail::MeshSearch onDelaunay(delaunay), onPlain(plain);
  Rng rng(45);
  std::vector<Vec2> points;
  std::vector<int> where;
  while (points.size() < 80) {
    const Vec2 p(rng.uniform(0.0, 200.0), rng.uniform(0.0, 200.0));
    delaunay.locate(p, where);
    if (!where.empty()) points.push_back(p);
  }
  int compared = 0, through = 0;
  for (std::size_t i = 0; i + 1 < points.size(); i += 2) {
    // One goal, then a row of every point.
    for (const std::vector<Vec2>& goals : {std::vector<Vec2>{points[i + 1]}, points}) {
      std::vector<planning_detail::MeshRoute> a, b;
      onDelaunay.run(points[i], goals, StopCondition{}, a);
      onPlain.run(points[i], goals, StopCondition{}, b);
      for (std::size_t k = 0; k < goals.size(); ++k) {
        ASSERT_TRUE(a[k].reached && b[k].reached) << "from " << i << " to " << k;
        ASSERT_NEAR(a[k].length, b[k].length, 1e-9 * (1.0 + a[k].length)) << "from " << i << " to " << k;
        ++compared;
        through += (points[i].x() - 100.0) * (goals[k].x() - 100.0) < 0.0;  // across the walls
      }
    }
  }
  EXPECT_GT(compared, 3000);
  EXPECT_GT(through, 1000);
}

// The many-goal search's minimum of the heuristic over the goals not yet settled: equal to the
// minimum over all of them, value and goal, while goals are removed (clustered points with
// duplicates, values at the straight-line distance or above it, ties).
TEST(UnsettledGoals, MinimumEqualsTheMinimumOverEveryGoalLeft) {
  Rng rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform(0.0, 300.0));
    std::vector<Vec2> points;
    for (int k = 0; k < n; ++k) {
      if (k > 0 && rng.uniform(0.0, 1.0) < 0.1) {
        points.push_back(points[static_cast<std::size_t>(rng.uniform(0.0, k))]);  // a duplicate
      } else if (rng.uniform(0.0, 1.0) < 0.5) {
        points.emplace_back(rng.uniform(4000.0, 4100.0), rng.uniform(0.0, 10000.0));  // a strip
      } else {
        points.emplace_back(rng.uniform(0.0, 10000.0), rng.uniform(0.0, 10000.0));
      }
    }
    // A goal's value: its distance plus an extra of 0 (a third of the goals) or up to 3000,
    // rounded so that values tie.
    std::vector<double> extra(static_cast<std::size_t>(n));
    for (double& e : extra) e = rng.uniform(0.0, 1.0) < 0.33 ? 0.0 : std::round(rng.uniform(0.0, 3000.0));
    std::vector<int> members;
    for (int k = 0; k < n; ++k) {
      if (rng.uniform(0.0, 1.0) < 0.9) members.push_back(k);
    }
    planning_detail::UnsettledGoals goals;
    goals.reset(points, members);
    std::vector<char> live(static_cast<std::size_t>(n), 0);
    for (const int k : members) live[static_cast<std::size_t>(k)] = 1;
    while (true) {
      ASSERT_EQ(goals.size(), static_cast<std::size_t>(std::count(live.begin(), live.end(), 1)));
      for (int q = 0; q < 5; ++q) {
        const Vec2 from(rng.uniform(-2000.0, 12000.0), rng.uniform(-2000.0, 12000.0));
        const auto value = [&](int g) {
          return std::round((points[static_cast<std::size_t>(g)] - from).norm()) +
                 extra[static_cast<std::size_t>(g)];
        };
        double expected = std::numeric_limits<double>::infinity();
        int expectedGoal = -1;
        for (int g = 0; g < n; ++g) {
          if (live[static_cast<std::size_t>(g)] && value(g) < expected) {
            expected = value(g);
            expectedGoal = g;
          }
        }
        // Rounded values may fall below the distance by up to 0.5: the contract wants them no
        // lower, so the test's values are raised by that much.
        const auto admissible = [&](int g) { return value(g) + 0.5; };
        int argmin = -2;
        const double got = goals.minimum(from, admissible, argmin);
        if (expectedGoal < 0) {
          EXPECT_EQ(argmin, -1);
          EXPECT_EQ(got, std::numeric_limits<double>::infinity());
        } else {
          EXPECT_EQ(got, expected + 0.5);
          EXPECT_EQ(argmin, expectedGoal);
        }
      }
      if (goals.size() == 0) break;
      // Remove a live goal (and once in a while one already gone: a no-op).
      int g = static_cast<int>(rng.uniform(0.0, n));
      while (!live[static_cast<std::size_t>(g)] && rng.uniform(0.0, 1.0) < 0.9) g = (g + 1) % n;
      goals.remove(g);
      live[static_cast<std::size_t>(g)] = 0;
    }
  }
}

}  // namespace
}  // namespace rbso
