// The MovingAI scenarios of maps/real solved by the `geodesic` planner (radius 0.1): every
// path runs through free cells only, is never longer than the scenario's octile optimum (+0.5 for its
// rounding and the disc's clearance round corners), and never shorter than the Euclidean optimum of a
// point robot among the blocked cells, computed here independently (a visibility graph on the
// cells' corners).
//
// Why not "at least 0.90 of the octile optimum": the scenarios' `optimal_length` is the 8-connected
// shortest path between cell centres WITHOUT corner cutting (a diagonal step needs both side cells
// free; this test recomputes it and checks it equals the file's). A disc of radius 0.1 rounds the
// corner of a single blocked cell, which that rule forbids, and need not pass through cell centres,
// so its true shortest path is often much shorter: down to 0.68 of the file's optimum on
// random-32-32-20 (and 0.87 even against an octile optimum that allows rounding one corner). The
// number of entries below 0.90 is printed, not asserted.

#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/setup/mission_setup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <queue>

namespace rbso {
namespace {

namespace fs = std::filesystem;

const fs::path kMovingAi = fs::path(RBSO_REAL_MAPS_DIR) / "movingai";

// Every point of the polyline, sampled at most 0.01 cells apart, lies over a free cell.
bool throughFreeCells(const GridMap& g, const std::vector<Vec2>& path, std::string& where) {
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i], b = path[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.01)));
    for (int s = 0; s <= steps; ++s) {
      const Vec2 p = a + (b - a) * (static_cast<double>(s) / steps);
      const auto cell = g.cellAt(p);
      if (!cell || g.blocked(cell->first, cell->second)) {
        where = "segment " + std::to_string(i) + " at (" + std::to_string(p.x()) + ", " +
                std::to_string(p.y()) + ")";
        return false;
      }
    }
  }
  return true;
}

// 8-connected shortest path between cell centres; a diagonal step needs both side cells free
// (MovingAI's rule: no corner cutting).
double octile(const GridMap& g, int sx, int sy, int gx, int gy) {
  const int w = g.width(), h = g.height();
  std::vector<double> dist(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(sy) * w + sx] = 0.0;
  open.push({0.0, sy * w + sx});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(i)]) continue;
    const int x = i % w, y = i / w;
    if (x == gx && y == gy) return d;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h || g.blocked(nx, ny)) continue;
        if (dx != 0 && dy != 0) {
          if (g.blocked(nx, y) || g.blocked(x, ny)) continue;
        }
        const double nd = d + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
        if (nd < dist[static_cast<std::size_t>(ny) * w + nx]) {
          dist[static_cast<std::size_t>(ny) * w + nx] = nd;
          open.push({nd, ny * w + nx});
        }
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

// The Euclidean shortest path of a point among the blocked cells (closed squares; touching allowed,
// but not slipping between two cells that touch at one corner or share a side) between cell centres: Dijkstra
// on the visibility graph of the convex corners of the blocked region (grid points with exactly one of their
// four cells blocked, outside the map counting as blocked). Every path of the disc is such a path of
// the point, so this is a lower bound of the disc's optimum.
class PointOptimum {
 public:
  explicit PointOptimum(const GridMap& g) : g_(g) {
    for (int y = 1; y < g.height(); ++y) {  // grid point (x, y): x the column edge, y the row edge (top 0)
      for (int x = 1; x < g.width(); ++x) {
        const int n =
            blockedCell(x - 1, y - 1) + blockedCell(x, y - 1) + blockedCell(x - 1, y) + blockedCell(x, y);
        if (n == 1) corners_.emplace_back(x, g.height() - y);  // world coordinates (resolution 1, origin 0)
        // Two blocked cells touching at one corner: a point could slip through, a disc cannot.
        if (n == 2 && blockedCell(x - 1, y - 1) == blockedCell(x, y))
          pinches_.emplace_back(x, g.height() - y);
      }
    }
    const std::size_t n = corners_.size();
    adjacency_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (visible(corners_[i], corners_[j])) {
          const double d = (corners_[i] - corners_[j]).norm();
          adjacency_[i].push_back({j, d});
          adjacency_[j].push_back({i, d});
        }
      }
    }
  }

  double between(const Vec2& a, const Vec2& b) const {
    if (visible(a, b)) return (a - b).norm();
    const std::size_t n = corners_.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (std::size_t i = 0; i < n; ++i) {
      if (visible(a, corners_[i])) {
        dist[i] = (a - corners_[i]).norm();
        open.push({dist[i], i});
      }
    }
    std::vector<double> toGoal(n, -1.0);
    for (std::size_t i = 0; i < n; ++i) {
      if (visible(corners_[i], b)) toGoal[i] = (corners_[i] - b).norm();
    }
    double best = std::numeric_limits<double>::infinity();
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (d > dist[i] || d >= best) continue;
      if (toGoal[i] >= 0.0) best = std::min(best, d + toGoal[i]);
      for (const auto& [j, w] : adjacency_[i]) {
        if (d + w < dist[j]) {
          dist[j] = d + w;
          open.push({dist[j], j});
        }
      }
    }
    return best;
  }

 private:
  int blockedCell(int col, int row) const {
    return col < 0 || row < 0 || col >= g_.width() || row >= g_.height() || g_.blocked(col, row) ? 1 : 0;
  }
  bool blockedInside(int col, int row) const {
    return col >= 0 && row >= 0 && col < g_.width() && row < g_.height() && g_.blocked(col, row);
  }
  // The segment meets the open interior of no blocked cell: clip it to each cell it may cross and
  // test the clipped part's midpoint against the open square.
  bool visible(const Vec2& a, const Vec2& b) const {
    const Vec2 d = b - a;
    for (const Vec2& p : pinches_) {  // exact: small integers and halves
      const Vec2 ap = p - a;
      const double cross = d.x() * ap.y() - d.y() * ap.x(), along = d.dot(ap);
      if (cross == 0.0 && along > 0.0 && along < d.squaredNorm()) return false;
    }
    const double x0 = std::min(a.x(), b.x()), x1 = std::max(a.x(), b.x());
    const double y0 = std::min(a.y(), b.y()), y1 = std::max(a.y(), b.y());
    for (int cx = std::max(0, static_cast<int>(std::floor(x0)) - 1);
         cx <= std::min(g_.width() - 1, static_cast<int>(x1)); ++cx) {
      for (int cy = std::max(0, static_cast<int>(std::floor(y0)) - 1);
           cy <= std::min(g_.height() - 1, static_cast<int>(y1)); ++cy) {
        const int row = g_.height() - 1 - cy;
        if (!g_.blocked(cx, row)) continue;
        double t0 = 0.0, t1 = 1.0;  // Liang-Barsky against [cx, cx+1] x [cy, cy+1]
        bool inside = true;
        for (const auto& [p, q] : {std::pair{-d.x(), a.x() - cx}, std::pair{d.x(), cx + 1 - a.x()},
                                   std::pair{-d.y(), a.y() - cy}, std::pair{d.y(), cy + 1 - a.y()}}) {
          if (p == 0.0) {
            if (q < 0.0) inside = false;
          } else {
            const double t = q / p;
            if (p < 0.0)
              t0 = std::max(t0, t);
            else
              t1 = std::min(t1, t);
          }
        }
        if (!inside || t0 > t1) continue;
        const Vec2 m = a + d * (0.5 * (t0 + t1));
        const double e = 1e-12;
        const bool inX = m.x() > cx + e && m.x()<cx + 1 - e, inY = m.y()> cy + e && m.y() < cy + 1 - e;
        if (inX && inY) return false;
        // Along a side shared with another blocked cell: inside the blocked region too.
        if (t1 - t0 > e && inY && blockedInside(m.x() <= cx + e ? cx - 1 : cx + 1, row)) return false;
        if (t1 - t0 > e && inX && blockedInside(cx, m.y() <= cy + e ? row + 1 : row - 1)) return false;
      }
    }
    return true;
  }

  const GridMap& g_;
  std::vector<Vec2> corners_;
  std::vector<Vec2> pinches_;
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacency_;
};

TEST(RealMapScenarios, GeodesicPathsStayInFreeCellsAndMatchTheOctileOptimum) {
  if (!fs::is_directory(kMovingAi))
    FAIL() << "real maps (shipped in maps/real) not found at " << kMovingAi.string();
  registerBuiltins();
  const double radius = 0.1;
  int files = 0, queries = 0;
  for (const auto& e : fs::directory_iterator(kMovingAi)) {
    if (e.path().extension() != ".scen") continue;
    ++files;
    const std::vector<MovingAiScenEntry> entries = loadMovingAiScen(e.path().string());
    ASSERT_FALSE(entries.empty());
    const GridFile map = loadGridFile((kMovingAi / entries.front().map).string());
    const CollisionWorld collision(map.grid.toWorld(map.name));
    PlannerContext context;
    context.collision = &collision;
    const std::unique_ptr<Planner> planner =
        plannerRegistry().create("geodesic", context, {"test", 0}, "planner.name");
    const PointOptimum point(map.grid);
    double worst = 1.0, best = 1.0, overPoint = 1.0;
    int belowFileBound = 0;
    for (const MovingAiScenEntry& q : entries) {
      SCOPED_TRACE(e.path().filename().string() + ":" + std::to_string(q.line));
      const Vec2 start = map.grid.cellCentre(q.startX, q.startY),
                 goal = map.grid.cellCentre(q.goalX, q.goalY);
      const PlanResult r = planner->plan({start, goal, radius}, StopCondition::after(60.0));
      ASSERT_EQ(r.status, PlanStatus::ExactSolution) << toString(r.status);
      ASSERT_FALSE(r.path.empty());
      EXPECT_EQ(r.path.front(), start);
      EXPECT_EQ(r.path.back(), goal);
      std::string where;
      EXPECT_TRUE(throughFreeCells(map.grid, r.path, where)) << where;
      const double noCut = octile(map.grid, q.startX, q.startY, q.goalX, q.goalY);
      EXPECT_NEAR(noCut, q.optimalLength, 1e-6 * (1.0 + q.optimalLength))
          << "the file's optimum is not octile";
      EXPECT_LE(r.length, 1.00 * q.optimalLength + 0.5) << "optimal " << q.optimalLength;
      const double lower = point.between(start, goal);
      EXPECT_GE(r.length, lower - 1e-9) << "shorter than the point robot's optimum";
      if (r.length < 0.90 * q.optimalLength) ++belowFileBound;
      if (q.optimalLength > 0) {
        worst = std::max(worst, r.length / q.optimalLength);
        best = std::min(best, r.length / q.optimalLength);
        overPoint = std::max(overPoint, r.length / lower);
      }
      ++queries;
    }
    std::printf(
        "%-30s %3zu queries: length / file's optimum in [%.4f, %.4f] (%d below 0.90); "
        "length / point optimum <= %.4f\n",
        e.path().filename().string().c_str(), entries.size(), best, worst, belowFileBound, overPoint);
  }
  EXPECT_EQ(files, 3);
  EXPECT_GE(queries, 990);
}

}  // namespace
}  // namespace rbso
