// The geodesic planner's early "blocked" raster: it may only say "blocked" for segments that pass
// through an obstacle (checked against the exact FCL world), and it must say so often enough to be
// worth having.
#include "obstacle_raster.hpp"

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

namespace rbso {
namespace {

World mixedWorld() {
  World w;
  w.bounds = Rect{{0.0, 0.0}, {100.0, 60.0}};
  w.obstacles.push_back(Rect{{10.0, 10.0}, {30.0, 20.0}});
  w.obstacles.push_back(Rect{{40.0, 0.0}, {41.0, 50.0}});  // a thin wall
  w.obstacles.push_back(Circle{{70.0, 30.0}, 8.0});
  w.obstacles.push_back(Polygon({{80.0, 45.0}, {95.0, 45.0}, {88.0, 58.0}}));  // not rasterised
  return w;
}

TEST(ObstacleRaster, SaysBlockedOnlyThroughObstaclesAndOftenEnough) {
  const World world = mixedWorld();
  const CollisionWorld exact(world);
  for (int cells : {64, 300, 2048}) {
    const ObstacleRaster raster(world, cells);
    EXPECT_GT(raster.marked(), 0u) << cells;
    Rng rng(17);
    int blocked = 0, trulyBlocked = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 a(rng.uniform(0.0, 100.0), rng.uniform(0.0, 60.0));
      const Vec2 b(rng.uniform(0.0, 100.0), rng.uniform(0.0, 60.0));
      // A point robot of radius 1e-6: blocked exactly when the segment meets an obstacle.
      const bool free = exact.sweptDiscFree(a, b, 1e-6);
      trulyBlocked += free ? 0 : 1;
      if (raster.blocks(a, b)) {
        ++blocked;
        EXPECT_FALSE(free) << "cells " << cells << ": (" << a.transpose() << ") - (" << b.transpose() << ")";
      }
    }
    // Most blocked segments cross the big rectangle, the wall or the disc, which the raster covers
    // (the 1-unit wall only once cells are narrower than it).
    EXPECT_GT(blocked, (cells >= 300 ? 0.9 : 0.4) * trulyBlocked)
        << cells << ": " << blocked << " of " << trulyBlocked;
  }
}

TEST(ObstacleRaster, EdgesAndTheUnrasterisedPolygon) {
  const World world = mixedWorld();
  const ObstacleRaster raster(world, 2048);
  EXPECT_TRUE(raster.blocks({5.0, 15.0}, {35.0, 15.0}));    // through the rectangle
  EXPECT_TRUE(raster.blocks({20.0, 15.0}, {20.0, 15.0}));   // a point inside it
  EXPECT_TRUE(raster.blocks({35.0, 5.0}, {45.0, 5.0}));     // through the thin wall
  EXPECT_TRUE(raster.blocks({60.0, 30.0}, {80.0, 30.0}));   // through the disc
  EXPECT_FALSE(raster.blocks({5.0, 25.0}, {35.0, 25.0}));   // above the rectangle
  EXPECT_FALSE(raster.blocks({5.0, 20.5}, {35.0, 20.5}));   // close above it
  EXPECT_FALSE(raster.blocks({5.0, 55.0}, {60.0, 55.0}));   // over the wall's end
  EXPECT_FALSE(raster.blocks({80.0, 50.0}, {95.0, 50.0}));  // through the polygon: not known here
  EXPECT_FALSE(raster.blocks({61.0, 39.0}, {61.0, 39.0}));  // a free point next to the disc
  World empty;
  EXPECT_FALSE(ObstacleRaster(empty).blocks({1.0, 1.0}, {900.0, 900.0}));
}

}  // namespace
}  // namespace rbso
