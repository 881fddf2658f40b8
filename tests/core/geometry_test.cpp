#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rbso {
namespace {

TEST(Polygon, NormalisesToCounterClockwise) {
  const Polygon cw({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  const auto& v = cw.vertices();
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    twice += v[i].x() * v[(i + 1) % v.size()].y() - v[i].y() * v[(i + 1) % v.size()].x();
  }
  EXPECT_GT(twice, 0.0);
  EXPECT_DOUBLE_EQ(area(Shape{cw}), 1.0);
}

TEST(Polygon, DropsAClosingDuplicateVertex) {
  const Polygon p({{0, 0}, {2, 0}, {0, 2}, {0, 0}});
  EXPECT_EQ(p.vertices().size(), 3u);
}

TEST(Polygon, RefusesInvalidRings) {
  EXPECT_THROW(Polygon({{0, 0}, {1, 1}}), GeometryError);                          // too few
  EXPECT_THROW(Polygon({{0, 0}, {1, 1}, {2, 2}}), GeometryError);                  // collinear
  EXPECT_THROW(Polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}), GeometryError);          // bow tie
  EXPECT_THROW(Polygon({{0, 0}, {NAN, 1}, {1, 0}}), GeometryError);                // not finite
  EXPECT_THROW(Polygon({{0, 0}, {1, 0}, {1, 1}, {1, 0}, {0, 1}}), GeometryError);  // spike
}

TEST(Shapes, RefuseEmptyOrInvertedBoxesAndBadCircles) {
  EXPECT_THROW(validate(Rect{{0, 0}, {0, 1}}), GeometryError);
  EXPECT_THROW(validate(Rect{{2, 0}, {1, 1}}), GeometryError);
  EXPECT_THROW(validate(Rect{{0, 0}, {INFINITY, 1}}), GeometryError);
  EXPECT_NO_THROW(validate(Rect{{0, 0}, {1, 1}}));
  EXPECT_THROW(validate(Circle{{0, 0}, 0.0}), GeometryError);
  EXPECT_THROW(validate(Circle{{0, 0}, -1.0}), GeometryError);
  EXPECT_NO_THROW(validate(Circle{{0, 0}, 0.5}));
}

TEST(Shapes, ContainmentIncludesTheBoundary) {
  const Shape rect = Rect{{0, 0}, {2, 1}};
  EXPECT_TRUE(contains(rect, {2, 1}));
  EXPECT_FALSE(contains(rect, {2.0000001, 1}));
  const Shape circle = Circle{{0, 0}, 1};
  EXPECT_TRUE(contains(circle, {1, 0}));
  EXPECT_FALSE(contains(circle, {0.8, 0.8}));
  const Shape l = Polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_TRUE(contains(l, {0.5, 1.5}));
  EXPECT_FALSE(contains(l, {1.5, 1.5}));  // the notch of the L
  EXPECT_TRUE(contains(l, {1, 1.5}));     // on its edge
}

TEST(Shapes, DistancesMatchHandComputedValues) {
  EXPECT_DOUBLE_EQ(distance(Rect{{0, 0}, {1, 1}}, {4, 5}), 5.0);
  EXPECT_DOUBLE_EQ(distance(Rect{{0, 0}, {1, 1}}, {0.5, 0.5}), 0.0);
  EXPECT_DOUBLE_EQ(distance(Circle{{0, 0}, 1}, {3, 4}), 4.0);
  const Shape l = Polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  EXPECT_NEAR(distance(l, {2, 2}), 1.0, 1e-12);             // nearest points (2, 1) and (1, 2)
  EXPECT_NEAR(distance(l, {3, 3}), std::sqrt(5.0), 1e-12);  // nearest is the corner (2, 1)
  EXPECT_DOUBLE_EQ(segmentDistance(Rect{{0, 0}, {1, 1}}, {-1, 2}, {2, 2}), 1.0);
  EXPECT_DOUBLE_EQ(segmentDistance(Rect{{0, 0}, {1, 1}}, {-1, 0.5}, {2, 0.5}), 0.0);  // crosses
  EXPECT_DOUBLE_EQ(segmentDistance(Circle{{0, 0}, 1}, {-5, 3}, {5, 3}), 2.0);
}

TEST(Shapes, RayHitsTheNearestBoundaryPoint) {
  const Vec2 east(1, 0);
  EXPECT_DOUBLE_EQ(*rayHit(Rect{{2, -1}, {3, 1}}, {0, 0}, east, 10), 2.0);
  EXPECT_FALSE(rayHit(Rect{{2, -1}, {3, 1}}, {0, 0}, east, 1.5).has_value());
  EXPECT_FALSE(rayHit(Rect{{2, -1}, {3, 1}}, {0, 0}, Vec2(-1, 0), 10).has_value());
  EXPECT_DOUBLE_EQ(*rayHit(Circle{{5, 0}, 1}, {0, 0}, east, 10), 4.0);
  EXPECT_DOUBLE_EQ(*rayHit(Circle{{5, 0}, 1}, {5, 0}, east, 10), 0.0);  // origin inside
}

// Property: the triangles of a polygon cover exactly its area, and a point is in the polygon iff
// it is in one of its triangles.
TEST(Triangulate, CoversThePolygonExactly) {
  const std::vector<Polygon> polygons = {
      Polygon({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {4, 3}, {4, 4}, {0, 4}}),        // C shape
      Polygon({{0, 0}, {10, 0}, {10, 10}, {8, 2}, {6, 10}, {4, 2}, {2, 10}, {0, 10}}),  // comb
      Polygon({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}),                                // collinear vertex
  };
  Rng rng(7);
  for (const Polygon& poly : polygons) {
    const auto triangles = triangulate(poly);
    double total = 0.0;
    for (const auto& t : triangles) total += area(Shape{Polygon({t[0], t[1], t[2]})});
    EXPECT_NEAR(total, area(Shape{poly}), 1e-9);
    const Rect box = boundingBox(Shape{poly});
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p(rng.uniform(box.min.x(), box.max.x()), rng.uniform(box.min.y(), box.max.y()));
      bool inTriangle = false;
      for (const auto& t : triangles)
        inTriangle = inTriangle || contains(Shape{Polygon({t[0], t[1], t[2]})}, p);
      EXPECT_EQ(inTriangle, contains(Shape{poly}, p)) << p.transpose();
    }
  }
}

// Property: distance() is 0 exactly on contained points and 1-Lipschitz.
TEST(Shapes, DistanceIsZeroInsideAndLipschitz) {
  const std::vector<Shape> shapes = {Rect{{0, 0}, {3, 1}}, Circle{{1, 1}, 2},
                                     Polygon({{0, 0}, {5, 0}, {5, 5}, {3, 1}, {0, 5}})};
  Rng rng(11);
  for (const Shape& s : shapes) {
    for (int i = 0; i < 5000; ++i) {
      const Vec2 p(rng.uniform(-3, 8), rng.uniform(-3, 8));
      const Vec2 q = p + Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
      EXPECT_EQ(distance(s, p) == 0.0, contains(s, p));
      EXPECT_LE(std::abs(distance(s, p) - distance(s, q)), (p - q).norm() + 1e-12);
    }
  }
}

TEST(Rng, IsDeterministicAndUniformEnough) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.uniform(), b.uniform());
  Rng r(1);
  double sum = 0.0, sumSq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sumSq += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sumSq / n, 1.0, 0.02);
  int counts[5] = {0, 0, 0, 0, 0};
  for (int i = 0; i < 50000; ++i) ++counts[r.index(5)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);
}

}  // namespace
}  // namespace rbso
