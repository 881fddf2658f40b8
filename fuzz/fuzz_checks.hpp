#pragma once
// Invariants every fuzz target checks on what a reader accepted: a violation aborts (a finding).

#include "rbso/formats/grid_formats.hpp"

#include <cstdio>
#include <cstdlib>

namespace rbso::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "invariant violated: %s\n", what);
  std::abort();
}

/// The merged rectangles cover every blocked cell exactly once and no free cell; the world's
/// bounds are the grid's; the writers' output reads back to the same cells.
inline void checkGrid(const GridMap& g) {
  const std::size_t cells = static_cast<std::size_t>(g.width()) * static_cast<std::size_t>(g.height());
  if (g.cells().size() != cells) fail("cell count");
  const World w = g.toWorld("fuzz");  // what loadMap() does with every grid
  if (!(w.bounds == g.bounds())) fail("bounds");
  if (cells > 40000) return;  // the cell-by-cell checks on small grids only: fast executions
  std::vector<int> cover(cells, 0);
  const double half = 0.5 * g.resolution();
  for (const Shape& s : w.obstacles) {
    const Rect& r = std::get<Rect>(s);
    const auto lo = g.cellAt({r.min.x() + half, r.max.y() - half});  // top-left cell
    const auto hi = g.cellAt({r.max.x() - half, r.min.y() + half});  // bottom-right cell
    if (!lo || !hi) fail("rectangle outside the grid");
    for (int row = lo->second; row <= hi->second; ++row) {
      for (int col = lo->first; col <= hi->first; ++col) {
        if (!g.blocked(col, row)) fail("rectangle covers a free cell");
        ++cover[static_cast<std::size_t>(row) * g.width() + col];
      }
    }
    const Rect a = g.cellBox(lo->first, lo->second), b = g.cellBox(hi->first, hi->second);
    if (!(r.min.x() == a.min.x() && r.max.y() == a.max.y() && r.max.x() == b.max.x() &&
          r.min.y() == b.min.y())) {
      fail("rectangle edges are not cell edges");
    }
  }
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      const int n = cover[static_cast<std::size_t>(row) * g.width() + col];
      if (n != (g.blocked(col, row) ? 1 : 0)) fail("blocked cell not covered exactly once");
    }
  }
  const GridMap mai = parseMovingAiMap(movingAiMapText(g), "rt.map");
  const GridMap ppm = parseOmplPpm(omplPpmBytes(g), "rt.ppm");
  for (int row = 0; row < g.height(); ++row) {
    for (int col = 0; col < g.width(); ++col) {
      if (mai.blocked(col, row) != g.blocked(col, row)) fail("MovingAI round trip");
      if (ppm.blocked(col, row) != g.blocked(col, row)) fail("PPM round trip");
    }
  }
}

}  // namespace rbso::fuzz
