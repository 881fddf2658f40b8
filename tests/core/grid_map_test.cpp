#include "rbso/formats/grid_map.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

namespace rbso {
namespace {

using C = CellState;

GridMap randomGrid(int w, int h, double density, std::uint64_t seed, double res = 1.0,
                   Vec2 origin = Vec2::Zero()) {
  Rng rng(seed);
  std::vector<CellState> cells(static_cast<std::size_t>(w) * h);
  for (CellState& c : cells) {
    const double u = rng.uniform();
    c = u < density ? C::Occupied : u < density * 1.2 ? C::Unknown : C::Free;
  }
  return GridMap(w, h, std::move(cells), res, origin);
}

// The exact claim of docs/algorithm.md §1, checked with World::pointFree: at every cell centre and just
// inside each edge and corner of every cell, the point is free iff the cell is not blocked.
void expectCellExact(const GridMap& g, const World& w) {
  const double in = 1e-7 * g.resolution();
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const Rect b = g.cellBox(col, row);
      const std::vector<Vec2> probes = {g.cellCentre(col, row),
                                        {b.min.x() + in, b.min.y() + in},
                                        {b.max.x() - in, b.min.y() + in},
                                        {b.min.x() + in, b.max.y() - in},
                                        {b.max.x() - in, b.max.y() - in},
                                        {g.cellCentre(col, row).x(), b.max.y() - in},
                                        {b.max.x() - in, g.cellCentre(col, row).y()}};
      for (const Vec2& p : probes) {
        ASSERT_EQ(w.pointFree(p), !g.blocked(col, row))
            << "cell (" << col << ", " << row << ") at " << p.transpose();
        const auto cell = g.cellAt(p);
        ASSERT_TRUE(cell.has_value());
        ASSERT_EQ(*cell, std::make_pair(col, row)) << p.transpose();
      }
    }
  }
}

TEST(GridMap, MovingAiFrameCellXYCoversXToXPlusOneAndHMinusOneMinusYToHMinusY) {
  // 3 columns, 2 rows; row 0 is the top.
  const GridMap g(3, 2, {C::Free, C::Occupied, C::Free, C::Free, C::Free, C::Occupied});
  EXPECT_EQ(g.bounds(), (Rect{{0, 0}, {3, 2}}));
  EXPECT_EQ(g.cellBox(1, 0), (Rect{{1, 1}, {2, 2}}));  // top row: y in [H-1-0, H-0]
  EXPECT_EQ(g.cellBox(2, 1), (Rect{{2, 0}, {3, 1}}));
  EXPECT_EQ(g.cellCentre(0, 0), Vec2(0.5, 1.5));
  EXPECT_EQ(g.freeCells(), 4);
  const World w = g.toWorld("t");
  EXPECT_FALSE(w.pointFree({1.5, 1.5}));
  EXPECT_TRUE(w.pointFree({1.5, 0.5}));
  EXPECT_FALSE(w.pointFree({2.5, 0.5}));
  EXPECT_FALSE(w.pointFree({3.5, 0.5}));  // outside the grid
}

TEST(GridMap, RosFrameOriginIsTheLowerLeftCornerAndTheFirstRowTheTop) {
  const GridMap g(2, 3, std::vector<CellState>(6, C::Free), 0.05, {-10.0, -10.0});
  EXPECT_DOUBLE_EQ(g.bounds().max.x(), -9.9);
  EXPECT_DOUBLE_EQ(g.bounds().max.y(), -9.85);
  EXPECT_DOUBLE_EQ(g.cellBox(0, 2).min.y(), -10.0);  // the last row is the bottom
  EXPECT_DOUBLE_EQ(g.cellBox(0, 0).max.y(), -9.85);
}

TEST(GridMap, UnknownCellsAreBlockedUnlessSaidFree) {
  const GridMap blocked(2, 1, {C::Unknown, C::Free});
  const GridMap freed(2, 1, {C::Unknown, C::Free}, 1.0, Vec2::Zero(), true);
  EXPECT_EQ(blocked.freeCells(), 1);
  EXPECT_EQ(freed.freeCells(), 2);
  EXPECT_EQ(blocked.toWorld("b").obstacles.size(), 1u);
  EXPECT_TRUE(freed.toWorld("f").obstacles.empty());
}

TEST(GridMap, MergedRectanglesCoverExactlyTheBlockedCells) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const double density = 0.05 * static_cast<double>(seed);
    const GridMap g =
        randomGrid(23, 17, density, seed, seed % 2 ? 1.0 : 0.05, seed % 3 ? Vec2(0, 0) : Vec2(-10, 3.3));
    const World w = g.toWorld("r");
    // Disjoint: their areas add up to the blocked cells' area.
    double area = 0.0;
    for (const Shape& s : w.obstacles) area += rbso::area(s);
    const double blocked = static_cast<double>(g.width() * g.height() - g.freeCells());
    EXPECT_NEAR(area, blocked * g.resolution() * g.resolution(), 1e-9 * (1 + blocked)) << seed;
    EXPECT_LT(static_cast<double>(w.obstacles.size()), blocked + 1) << seed;
    expectCellExact(g, w);
  }
}

TEST(GridMap, MergingFindsBigBlocksAndPicksTheBetterDirection) {
  // A full block becomes one rectangle; vertical bars become one rectangle each (column merge).
  EXPECT_EQ(GridMap(40, 30, std::vector<CellState>(1200, C::Occupied)).blockedRectangles().size(), 1u);
  std::vector<CellState> bars(40 * 30, C::Free);
  for (int row = 0; row < 30; ++row) {
    for (int col = 0; col < 40; col += 4) bars[static_cast<std::size_t>(row) * 40 + col] = C::Occupied;
  }
  EXPECT_EQ(GridMap(40, 30, bars).blockedRectangles().size(), 10u);
  EXPECT_TRUE(GridMap(3, 3, std::vector<CellState>(9, C::Free)).blockedRectangles().empty());
}

TEST(GridMap, CellAtFindsTheCellUnderAPoint) {
  const GridMap g(4, 3, std::vector<CellState>(12, C::Free), 0.1, {1.0, 2.0});
  EXPECT_EQ(*g.cellAt({1.0, 2.0}), std::make_pair(0, 2));      // lower-left corner: the bottom-left cell
  EXPECT_EQ(*g.cellAt(g.bounds().max), std::make_pair(3, 0));  // upper-right corner: the top-right cell
  EXPECT_EQ(*g.cellAt({1.15, 2.25}), std::make_pair(1, 0));
  EXPECT_FALSE(g.cellAt({0.99, 2.1}).has_value());
  EXPECT_FALSE(g.cellAt({1.1, std::nan("")}).has_value());
}

TEST(GridMap, ConstructorRefusesBadSizesAndFrames) {
  EXPECT_THROW(GridMap(0, 3, {}), GeometryError);
  EXPECT_THROW(GridMap(2, 2, std::vector<CellState>(3)), GeometryError);
  EXPECT_THROW(GridMap(100000, 100000, {}), GeometryError);  // refused before looking at cells
  EXPECT_THROW(GridMap(1, 1, {C::Free}, 0.0), GeometryError);
  EXPECT_THROW(GridMap(1, 1, {C::Free}, -1.0), GeometryError);
  EXPECT_THROW(GridMap(1, 1, {C::Free}, std::nan("")), GeometryError);
  EXPECT_THROW(GridMap(2, 1, {C::Free, C::Free}, 1e-12, {1e9, 0.0}), GeometryError);  // cells collapse
}

TEST(GridMap, RasterizeGivesBackEveryCellOfAConvertedGrid) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const double res = seed % 2 ? 1.0 : 0.05;
    const GridMap g = randomGrid(31, 19, 0.1 * static_cast<double>(seed), seed, res, {-10.0, -10.0});
    const GridMap back = rasterize(g.toWorld("g"), res);
    ASSERT_EQ(back.width(), g.width());
    ASSERT_EQ(back.height(), g.height());
    for (int row = 0; row < g.height(); ++row) {
      for (int col = 0; col < g.width(); ++col)
        ASSERT_EQ(back.blocked(col, row), g.blocked(col, row)) << col << "," << row;
    }
  }
}

TEST(GridMap, RasterizeCentreMarksCellsWhoseCentreIsInAnObstacle) {
  World w;
  w.bounds = {{0, 0}, {10, 10}};
  w.obstacles = {Circle{{5, 5}, 1.0}, Rect{{0, 0}, {2, 1}}};
  const GridMap g = rasterize(w, 1.0, RasterRule::Centre);
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) EXPECT_EQ(g.blocked(col, row), !w.pointFree(g.cellCentre(col, row)));
  }
  EXPECT_EQ(g.width() * g.height() - g.freeCells(), 2 + 4);  // 2 under the rectangle, 4 round (5, 5)
  EXPECT_THROW(rasterize(w, 3.0), GeometryError);            // 10 is not a whole number of cells of 3
  EXPECT_THROW(rasterize(w, 0.0), GeometryError);
}

// The default rule is conservative: a wall thinner than a cell, between cell centres, still blocks
// every cell it overlaps (the centre rule drops it, and geodesic then crossed it); an obstacle
// that only touches a cell does not block it.
TEST(GridMap, RasterizeOverlapKeepsObstaclesThinnerThanACell) {
  World w;
  w.bounds = {{0, 0}, {10, 10}};
  w.obstacles = {Rect{{4.1, 0.0}, {4.4, 10.0}},                              // 0.3 wide, no centre inside
                 Polygon({{1.0, 1.0}, {1.2, 1.0}, {9.0, 8.8}, {8.8, 8.8}}),  // thin diagonal
                 Circle{{7.5, 2.0}, 0.2},                                    // inside one cell, off centre
                 Rect{{2.0, 9.0}, {3.0, 10.0}}};                             // exactly one cell
  const GridMap centre = rasterize(w, 1.0, RasterRule::Centre);
  const GridMap overlap = rasterize(w, 1.0);
  World wallOnly = w;
  wallOnly.obstacles.resize(1);
  const GridMap centreWall = rasterize(wallOnly, 1.0, RasterRule::Centre);
  EXPECT_EQ(centreWall.freeCells(), 100);  // the centre rule loses the wall
  for (int row = 0; row < 10; ++row) {
    for (int col = 0; col < 10; ++col) {
      const Vec2 c = overlap.cellCentre(col, row);
      // Independent check: points strictly inside the cell (a 40 x 40 lattice) that an obstacle holds.
      bool sampled = false;
      for (int a = 1; a < 40 && !sampled; ++a) {
        for (int b = 1; b < 40 && !sampled; ++b) {
          const Vec2 p = c + Vec2(a / 40.0 - 0.5, b / 40.0 - 0.5);
          for (const Shape& s : w.obstacles) sampled = sampled || contains(s, p);
        }
      }
      if (sampled) {
        EXPECT_TRUE(overlap.blocked(col, row)) << col << "," << row;
      }
      if (overlap.blocked(col, row)) {
        double nearest = 1e9;
        for (const Shape& s : w.obstacles) nearest = std::min(nearest, distance(s, c));
        EXPECT_LT(nearest, std::sqrt(0.5)) << col << "," << row;  // the obstacle reaches the cell
      }
      if (centre.blocked(col, row)) {
        EXPECT_TRUE(overlap.blocked(col, row));  // the overlap rule contains the centre rule
      }
    }
  }
  for (int row = 0; row < 10; ++row) EXPECT_TRUE(overlap.blocked(4, row)) << row;
  EXPECT_FALSE(overlap.blocked(1, 0));  // (1..2, 9..10) is the one cell of the last rectangle ...
  EXPECT_TRUE(overlap.blocked(2, 0));
  EXPECT_FALSE(overlap.blocked(3, 0));  // ... its neighbours only touch it
}

}  // namespace
}  // namespace rbso
