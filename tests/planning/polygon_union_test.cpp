// planning_detail::unite (planning/src/polygon_union.hpp): the shortcut for halves whose boxes
// are apart gives exactly what Boost's union gives, polygon for polygon and point for point, on
// random pieces (apart, overlapping, touching) and on the pieces of shipped maps.

#include "polygon_union.hpp"

#include "rbso/core/rng.hpp"
#include "rbso/formats/map_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

namespace rbso::planning_detail {
namespace {

namespace bg = boost::geometry;

BgPolygon polygonOf(const std::vector<Vec2>& ccw) {
  BgPolygon p;
  for (const Vec2& v : ccw) bg::append(p.outer(), BgPoint(v.x(), v.y()));
  bg::append(p.outer(), BgPoint(ccw.front().x(), ccw.front().y()));
  return p;
}

BgPolygon box(double x0, double y0, double x1, double y1) {
  return polygonOf({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

BgPolygon ngon(const Vec2& c, double radius, int n, double turn) {
  std::vector<Vec2> v;
  for (int k = 0; k < n; ++k) {
    const double a = turn + 2.0 * 3.14159265358979323846 * k / n;
    v.push_back(c + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return polygonOf(v);
}

::testing::AssertionResult sameRings(const BgMulti& a, const BgMulti& b) {
  if (a.size() != b.size())
    return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " polygons";
  const auto same = [](const auto& r, const auto& s) {
    if (r.size() != s.size()) return false;
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (bg::get<0>(r[k]) != bg::get<0>(s[k]) || bg::get<1>(r[k]) != bg::get<1>(s[k])) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same(a[i].outer(), b[i].outer()))
      return ::testing::AssertionFailure() << "outer ring of polygon " << i;
    if (a[i].inners().size() != b[i].inners().size())
      return ::testing::AssertionFailure() << "holes of polygon " << i;
    for (std::size_t h = 0; h < a[i].inners().size(); ++h) {
      if (!same(a[i].inners()[h], b[i].inners()[h]))
        return ::testing::AssertionFailure() << "hole " << h << " of " << i;
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(PolygonUnion, TheShortcutGivesBoostsUnionOnRandomPieces) {
  Rng rng(4242);
  for (int trial = 0; trial < 60; ++trial) {
    // Families: far apart (every merge a shortcut), crowded (overlaps), a grid of touching squares
    // with gaps (touching boxes go to Boost), and a mix.
    const int family = trial % 4;
    const int count = 2 + static_cast<int>(rng.index(120));
    std::vector<BgPolygon> pieces;
    for (int k = 0; k < count; ++k) {
      if (family == 2) {
        const int x = static_cast<int>(rng.index(12)), y = static_cast<int>(rng.index(12));
        pieces.push_back(box(x, y, x + 1, y + 1));
        continue;
      }
      const double extent = family == 0 ? 10000.0 : family == 1 ? 60.0 : 600.0;
      const Vec2 c(rng.uniform(0.0, extent), rng.uniform(0.0, extent));
      pieces.push_back(
          ngon(c, rng.uniform(1.0, 8.0), 3 + static_cast<int>(rng.index(9)), rng.uniform(0.0, 1.0)));
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(count) + " pieces");
    const BgMulti boost = unite(pieces, 1, /*shortcut=*/false);
    EXPECT_TRUE(sameRings(unite(pieces, 1), boost));
    EXPECT_TRUE(sameRings(unite(pieces, 2), boost));  // and whatever the threads
  }
}

TEST(PolygonUnion, TheShortcutGivesBoostsUnionOnShippedMaps) {
  // The maps' rectangles grown by the robot radius (as boxes) and their polygons.
  for (const std::string name :
       {"swarm-1000-map.yaml", "swarm-100-map.yaml", "paper-map.yaml", "office.yaml"}) {
    const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/" + name);
    std::vector<BgPolygon> pieces;
    for (const Shape& shape : world.obstacles) {
      if (const auto* r = std::get_if<Rect>(&shape)) {
        pieces.push_back(box(r->min.x() - 5.0, r->min.y() - 5.0, r->max.x() + 5.0, r->max.y() + 5.0));
      } else if (const auto* p = std::get_if<Polygon>(&shape)) {
        pieces.push_back(polygonOf(p->vertices()));
      } else if (const auto* c = std::get_if<Circle>(&shape)) {
        pieces.push_back(ngon(c->center, c->radius + 5.0, 32, 0.0));
      }
    }
    SCOPED_TRACE(name + ", " + std::to_string(pieces.size()) + " pieces");
    ASSERT_FALSE(pieces.empty());
    EXPECT_TRUE(sameRings(unite(pieces, 2), unite(pieces, 2, /*shortcut=*/false)));
  }
}

}  // namespace
}  // namespace rbso::planning_detail
