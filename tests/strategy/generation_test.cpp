// New-position generation (docs/algorithm.md §5): draw statistics against p_one / p_center / group sizes, the
// step-size schedule, the documented draw order, clamping, redraws and the nearest-free repair.

#include "exact_checker.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/strategy/generation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rbso {
namespace {

using test::ExactChecker;
using test::openWorld;
using Groups = std::vector<std::vector<int>>;

/// A fixed grouping of 10 robots into groups of 5, 3 and 2 near the middle of a huge open map.
struct Fixture {
  ExactChecker checker{openWorld(1e6)};
  Groups groups{{0, 1, 2, 3, 4}, {5, 6, 7}, {8, 9}};
  std::vector<int> centers{2, 6, 9};
  std::vector<Vec2> points;
  Fixture() {
    for (int i = 0; i < 10; ++i) points.emplace_back(500000.0 + 100.0 * i, 500000.0 - 37.0 * i);
  }
};

GenerationParams genParams(double pOne, double pCenter, double stepScale = 100.0) {
  GenerationParams p;
  p.pOne = pOne;
  p.pCenter = pCenter;
  p.stepScale = stepScale;
  return p;
}

/// |observed - n p| within 4 binomial sigmas.
void expectShare(long observed, long n, double p, const char* what) {
  const double sigma = std::sqrt(n * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(observed), n * p, 4.0 * sigma + 1e-9) << what;
}

TEST(Generation, SharesMatchPOneAndPCenter) {
  const Fixture f;
  for (const auto& [pOne, pCenter] : {std::pair{0.4, 0.8}, std::pair{0.3, 0.5}, std::pair{0.9, 0.1}}) {
    const GoalGenerator gen(f.checker, 5.0, genParams(pOne, pCenter));
    Rng rng(42);
    const long draws = 30000;
    long one = 0, center = 0;
    for (long i = 0; i < draws; ++i) {
      const GoalDraw d = gen.draw(f.groups, f.centers, f.points, 0, 40, rng);
      one += isOneGroupBase(d.kind) ? 1 : 0;
      center += isCenterBase(d.kind) ? 1 : 0;
    }
    expectShare(one, draws, pOne, "one-group share");
    expectShare(center, draws, pCenter, "centre share");
  }
}

TEST(Generation, ChoosesGroupsInProportionToTheirSize) {
  const Fixture f;
  const GoalGenerator gen(f.checker, 5.0, genParams(0.5, 0.5));
  Rng rng(7);
  const long draws = 40000;
  const double sizes[3] = {5, 3, 2};
  long oneCount = 0, twoCount = 0;
  long oneGroup[3] = {0, 0, 0}, twoFirst[3] = {0, 0, 0}, twoSecond[3] = {0, 0, 0};
  long memberHits[10] = {0};
  long memberDraws[3] = {0, 0, 0};
  for (long i = 0; i < draws; ++i) {
    const GoalDraw d = gen.draw(f.groups, f.centers, f.points, 0, 40, rng);
    if (isOneGroupBase(d.kind)) {
      ++oneCount;
      ++oneGroup[d.firstGroup];
      EXPECT_EQ(d.secondGroup, -1);
      EXPECT_EQ(d.secondRobot, -1);
      EXPECT_EQ(d.weight, 1.0);
    } else {
      ++twoCount;
      ++twoFirst[d.firstGroup];
      ++twoSecond[d.secondGroup];
      ASSERT_NE(d.firstGroup, d.secondGroup);
    }
    // The robots belong to their groups; centres are the centres.
    for (int k = 0; k < 2; ++k) {
      const int g = k == 0 ? d.firstGroup : d.secondGroup;
      const int r = k == 0 ? d.firstRobot : d.secondRobot;
      if (g < 0) continue;
      const auto& members = f.groups[g];
      ASSERT_NE(std::find(members.begin(), members.end(), r), members.end());
      if (isCenterBase(d.kind)) {
        EXPECT_EQ(r, f.centers[g]);
      } else {
        ++memberHits[r];
        ++memberDraws[g];
      }
    }
  }
  for (int g = 0; g < 3; ++g) {
    expectShare(oneGroup[g], oneCount, sizes[g] / 10.0, "one-group choice");
    expectShare(twoFirst[g], twoCount, sizes[g] / 10.0, "first of two");
    // Second group: drawn among the others in proportion to size.
    double p = 0.0;
    for (int h = 0; h < 3; ++h) {
      if (h != g) p += sizes[h] / 10.0 * sizes[g] / (10.0 - sizes[h]);
    }
    expectShare(twoSecond[g], twoCount, p, "second of two");
  }
  // Random members are uniform within their group.
  for (int g = 0; g < 3; ++g) {
    for (int r : f.groups[g]) expectShare(memberHits[r], memberDraws[g], 1.0 / sizes[g], "member");
  }
}

TEST(Generation, TwoGroupBaseIsAConvexCombination) {
  const Fixture f;
  const GoalGenerator gen(f.checker, 5.0, genParams(0.0, 0.5));
  Rng rng(3);
  double sumW = 0.0;
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) {
    const GoalDraw d = gen.draw(f.groups, f.centers, f.points, 0, 40, rng);
    ASSERT_FALSE(isOneGroupBase(d.kind));
    ASSERT_GE(d.weight, 0.0);
    ASSERT_LT(d.weight, 1.0);
    const Vec2 expected = d.weight * f.points[d.firstRobot] + (1.0 - d.weight) * f.points[d.secondRobot];
    ASSERT_NEAR((d.base - expected).norm(), 0.0, 1e-6);
    sumW += d.weight;
  }
  EXPECT_NEAR(sumW / draws, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / draws));
}

TEST(Generation, ExtremeProbabilitiesAndASingleGroup) {
  const Fixture f;
  Rng rng(11);
  const GoalGenerator allOne(f.checker, 5.0, genParams(1.0, 1.0));
  const GoalGenerator allTwo(f.checker, 5.0, genParams(0.0, 0.0));
  for (int i = 0; i < 2000; ++i) {
    EXPECT_EQ(allOne.draw(f.groups, f.centers, f.points, 0, 40, rng).kind, BaseKind::OneCenter);
    EXPECT_EQ(allTwo.draw(f.groups, f.centers, f.points, 0, 40, rng).kind, BaseKind::TwoMembers);
    // One group: the two-group branch falls back to one group.
    const BaseKind k = allTwo.draw({{0, 1, 2}}, {1}, f.points, 0, 40, rng).kind;
    EXPECT_EQ(k, BaseKind::OneMember);
  }
}

TEST(Generation, StepStdMatchesTheLogsigSchedule) {
  const Fixture f;
  const double stepScale = 100.0;
  const int budget = 40;
  const GoalGenerator gen(f.checker, 5.0, genParams(0.4, 0.8, stepScale));
  double previousStd = 1e300;
  for (int k : {0, 20, 40, 80}) {
    const double factor = stepFactor(k, budget, 20.0);
    EXPECT_NEAR(factor, 1.0 / (1.0 + std::exp(-(0.5 * budget - k) / 20.0)), 1e-15);
    Rng rng(100 + k);
    const int draws = 20000;
    double sumSq = 0.0;
    for (int i = 0; i < draws; ++i) {
      const GoalDraw d = gen.draw(f.groups, f.centers, f.points, k, budget, rng);
      ASSERT_GE(d.xi, 0.0);
      ASSERT_LT(d.xi, factor);
      ASSERT_EQ(d.redraws, 0);
      ASSERT_FALSE(d.repaired);
      const Vec2 delta = d.goal - d.base;  // the open map never clamps here
      ASSERT_NEAR((delta - d.step).norm(), 0.0, 1e-6);
      sumSq += delta.squaredNorm();
    }
    // Per axis: X = factor U step_scale Z, E[X^2] = c^2 / 3 with c = factor step_scale;
    // Var[X^2] = c^4 (E[U^4] E[Z^4] - 1/9) = c^4 (3/5 - 1/9). 2 * draws samples.
    const double c = factor * stepScale;
    const double m = 2.0 * draws;
    const double meanSq = sumSq / m;
    EXPECT_NEAR(meanSq, c * c / 3.0, 4.0 * c * c * std::sqrt((0.6 - 1.0 / 9.0) / m)) << "k = " << k;
    const double std = std::sqrt(meanSq);
    EXPECT_NEAR(std, c / std::sqrt(3.0), 0.02 * c) << "k = " << k;
    EXPECT_LT(std, previousStd) << "xi shrinks with k";
    previousStd = std;
  }
  EXPECT_NEAR(stepFactor(20, 40, 20.0), 0.5, 1e-15);
  EXPECT_GT(stepFactor(0, 40, 20.0), stepFactor(1, 40, 20.0));
  EXPECT_GT(stepFactor(0, 40, 5.0), stepFactor(0, 40, 20.0));  // a smaller slope is steeper
}

// The draw order of the file comment, replayed by hand with a second generator of the same seed.
TEST(Generation, FollowsTheDocumentedDrawOrder) {
  const Fixture f;
  const GenerationParams p = genParams(0.4, 0.8, 100.0);
  const GoalGenerator gen(f.checker, 5.0, p);
  Rng rng(2024), replay(2024);
  const double factor = stepFactor(3, 40, p.slope);
  auto groupAt = [&](std::uint64_t t, int skip) {
    for (int g = 0; g < 3; ++g) {
      if (g == skip) continue;
      if (t < f.groups[g].size()) return g;
      t -= f.groups[g].size();
    }
    return -1;
  };
  for (int i = 0; i < 500; ++i) {
    const GoalDraw d = gen.draw(f.groups, f.centers, f.points, 3, 40, rng);
    const bool one = replay.uniform() < p.pOne;
    const int g1 = groupAt(replay.index(10), -1);
    const int g2 = one ? -1 : groupAt(replay.index(10 - f.groups[g1].size()), g1);
    const bool center = replay.uniform() < p.pCenter;
    const int r1 = center ? f.centers[g1] : f.groups[g1][replay.index(f.groups[g1].size())];
    int r2 = -1;
    Vec2 base = f.points[r1];
    if (!one) {
      r2 = center ? f.centers[g2] : f.groups[g2][replay.index(f.groups[g2].size())];
      const double w = replay.uniform();
      base = w * f.points[r1] + (1.0 - w) * f.points[r2];
    }
    const double xi = factor * replay.uniform();
    const double nx = replay.normal();
    const double ny = replay.normal();
    const Vec2 goal = base + xi * p.stepScale * Vec2(nx, ny);
    ASSERT_EQ(d.firstGroup, g1);
    ASSERT_EQ(d.secondGroup, g2);
    ASSERT_EQ(d.firstRobot, r1);
    ASSERT_EQ(d.secondRobot, r2);
    ASSERT_EQ(d.base, base);
    ASSERT_EQ(d.xi, xi);
    ASSERT_EQ(d.goal, goal);
  }
}

World obstacleWorld() {
  World w = openWorld(1000.0);
  w.obstacles.push_back(Rect{{100, 100}, {300, 400}});
  w.obstacles.push_back(Rect{{600, 0}, {650, 700}});
  w.obstacles.push_back(Circle{{800, 800}, 120});
  w.obstacles.push_back(Polygon({{350, 600}, {550, 650}, {450, 900}}));
  return w;
}

TEST(Generation, GoalsAreAlwaysInsideTheBoundsAndFree) {
  const ExactChecker checker(obstacleWorld());
  const double r = 5.0;
  GenerationParams p = genParams(0.4, 0.8, 500.0);
  const GoalGenerator gen(checker, r, p);
  Rng rng(9);
  // Points in free space, a few of them at the map's edge so that clamping matters.
  std::vector<Vec2> points;
  while (points.size() < 20) {
    const Vec2 q(rng.uniform(0, 1000), rng.uniform(0, 1000));
    if (checker.world().discFree(q, r)) points.push_back(q);
  }
  points[0] = {5, 5};
  points[1] = {995, 500};
  const Groups groups = {{0, 1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11}, {12, 13, 14, 15, 16, 17, 18, 19}};
  const std::vector<int> centers = {0, 7, 12};
  int redrawn = 0;
  for (int i = 0; i < 5000; ++i) {
    const GoalDraw d = gen.draw(groups, centers, points, i % 50, 40, rng);
    ASSERT_TRUE(checker.world().discFree(d.goal, r)) << d.goal.transpose();
    ASSERT_GE(d.goal.x(), r);
    ASSERT_LE(d.goal.x(), 1000 - r);
    ASSERT_GE(d.goal.y(), r);
    ASSERT_LE(d.goal.y(), 1000 - r);
    redrawn += d.redraws > 0 ? 1 : 0;
  }
  EXPECT_GT(redrawn, 0);  // the obstacles were hit and redrawn around
}

TEST(Generation, ClampsToTheBoundsShrunkByTheRadius) {
  const ExactChecker checker(openWorld(100.0));
  const GoalGenerator gen(checker, 5.0, genParams(1.0, 1.0, 1e6));
  Rng rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 g = gen.draw({{0}}, {0}, {Vec2(50, 50)}, 0, 40, rng).goal;
    ASSERT_TRUE(g.x() == 5.0 || g.x() == 95.0 || g.y() == 5.0 || g.y() == 95.0) << g.transpose();
    ASSERT_TRUE(checker.world().discFree(g, 5.0));
  }
  EXPECT_EQ(gen.clamp({-10, 200}), Vec2(5, 95));
  EXPECT_EQ(gen.clamp({50, 50}), Vec2(50, 50));
  // An axis narrower than the robot: the middle.
  World narrow = openWorld(100.0);
  narrow.bounds.max.y() = 8.0;
  const ExactChecker narrowChecker(narrow);
  EXPECT_EQ(GoalGenerator(narrowChecker, 5.0, {}).clamp({-3, 7}), Vec2(5, 4));
}

TEST(Generation, ReflectsOffTheBoundsShrunkByTheRadius) {
  const ExactChecker checker(openWorld(100.0));
  GenerationParams p = genParams(1.0, 1.0, 1e6);
  p.boundary = BoundaryRule::Reflect;
  const GoalGenerator gen(checker, 5.0, p);
  // [lo, hi] = [5, 95], w = 90, by hand: inside unchanged; 2 below lo -> 2 above it; 10 past hi ->
  // 10 below it; w + 10 past hi (two bounces) -> 10 above lo; 100 below lo -> 105 -> 85; 2w past
  // lo, either way -> lo.
  EXPECT_EQ(gen.intoBounds({50, 50}), Vec2(50, 50));
  EXPECT_EQ(gen.intoBounds({3, 105}), Vec2(7, 85));
  EXPECT_EQ(gen.intoBounds({195, -95}), Vec2(15, 85));
  EXPECT_EQ(gen.intoBounds({185, -175}), Vec2(5, 5));
  EXPECT_EQ(gen.intoBounds({5, 95}), Vec2(5, 95));
  // The clamp rule is the default and unchanged.
  EXPECT_EQ(GoalGenerator(checker, 5.0, genParams(1.0, 1.0, 1e6)).intoBounds({3, 105}), Vec2(5, 95));
  // With huge steps clamping puts goals on the edge; reflection spreads them over the inside.
  Rng rng(1);
  int onEdge = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 g = gen.draw({{0}}, {0}, {Vec2(50, 50)}, 0, 40, rng).goal;
    ASSERT_TRUE(g.x() >= 5.0 && g.x() <= 95.0 && g.y() >= 5.0 && g.y() <= 95.0) << g.transpose();
    onEdge += (g.x() == 5.0 || g.x() == 95.0 || g.y() == 5.0 || g.y() == 95.0) ? 1 : 0;
  }
  EXPECT_LE(onEdge, 5);
  // An axis narrower than the robot: the middle, as clamp(); the other axis reflects (-3 -> 13).
  World narrow = openWorld(100.0);
  narrow.bounds.max.y() = 8.0;
  const ExactChecker narrowChecker(narrow);
  EXPECT_EQ(GoalGenerator(narrowChecker, 5.0, p).intoBounds({-3, 7}), Vec2(13, 4));
}

TEST(Generation, RepairMovesAGoalOutOfALargeObstacle) {
  World w = openWorld(1000.0);
  w.obstacles.push_back(Rect{{100, 100}, {900, 900}});
  const ExactChecker checker(w);
  const double r = 5.0, h = r / 4.0;
  GenerationParams p = genParams(1.0, 1.0, 0.0);  // no step: the base itself is the candidate
  p.redraws = 0;
  const GoalGenerator gen(checker, r, p);
  // Nearest free point of (500, 480): straight down to y = 100 - r = 95, 385 away.
  const auto q = gen.nearestFreePoint({500, 480});
  ASSERT_TRUE(q.has_value());
  EXPECT_TRUE(w.discFree(*q, r));
  const double dist = (*q - Vec2(500, 480)).norm();
  EXPECT_GE(dist, 385.0 - 1e-9);
  EXPECT_LE(dist, 385.0 + 2 * h);  // the ring lattice: within about 2 h of the nearest
  EXPECT_NEAR(q->x(), 500.0, 30.0);
  EXPECT_LE(q->y(), 95.0 + 1e-9);
  // Free points come back unchanged.
  EXPECT_EQ(*gen.nearestFreePoint({50, 50}), Vec2(50, 50));
  // Through draw(): a base inside the obstacle, no redraws left.
  Rng rng(5);
  const GoalDraw d = gen.draw({{0}}, {0}, {Vec2(500, 620)}, 0, 40, rng);
  EXPECT_TRUE(d.repaired);
  EXPECT_TRUE(w.discFree(d.goal, r));
  EXPECT_GE((d.goal - Vec2(500, 620)).norm(), 285.0 - 1e-9);  // nearest edge: up to y = 905
  EXPECT_LE((d.goal - Vec2(500, 620)).norm(), 285.0 + 2 * h);
}

TEST(Generation, RepairTerminatesWithoutFreeSpace) {
  World w = openWorld(100.0);
  w.obstacles.push_back(Rect{{-10, -10}, {110, 110}});
  const ExactChecker checker(w);
  GenerationParams p = genParams(1.0, 1.0, 10.0);
  p.redraws = 3;
  const GoalGenerator gen(checker, 5.0, p);
  EXPECT_FALSE(gen.nearestFreePoint({50, 50}).has_value());
  // Bounded: rings up to the farthest corner of the shrunk bounds (~64 / 1.25 = 51 rings).
  EXPECT_LT(checker.discQueries, 20000);
  Rng rng(1);
  EXPECT_THROW(gen.draw({{0}}, {0}, {Vec2(50, 50)}, 0, 40, rng), Error);
  // A map narrower than the robot has no free point at all.
  World tiny = openWorld(8.0);
  const ExactChecker tinyChecker(tiny);
  EXPECT_FALSE(GoalGenerator(tinyChecker, 5.0, {}).nearestFreePoint({4, 4}).has_value());
}

TEST(Generation, SameSeedSameDraws) {
  const Fixture f;
  const GoalGenerator gen(f.checker, 5.0, {});
  Rng a(77), b(77), c(78);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const GoalDraw da = gen.draw(f.groups, f.centers, f.points, 2, 40, a);
    const GoalDraw db = gen.draw(f.groups, f.centers, f.points, 2, 40, b);
    const GoalDraw dc = gen.draw(f.groups, f.centers, f.points, 2, 40, c);
    EXPECT_EQ(da.goal, db.goal);
    differs = differs || da.goal != dc.goal;
  }
  EXPECT_TRUE(differs);
}

TEST(Generation, RejectsMalformedInput) {
  const Fixture f;
  EXPECT_THROW(GoalGenerator(f.checker, -1.0, {}), Error);
  EXPECT_THROW(GoalGenerator(f.checker, 5.0, genParams(1.5, 0.5)), Error);
  EXPECT_THROW(GoalGenerator(f.checker, 5.0, genParams(0.5, -0.1)), Error);
  GenerationParams p;
  p.slope = 0.0;
  EXPECT_THROW(GoalGenerator(f.checker, 5.0, p), Error);
  const GoalGenerator gen(f.checker, 5.0, {});
  Rng rng(1);
  EXPECT_THROW(gen.draw({}, {}, f.points, 0, 40, rng), Error);
  EXPECT_THROW(gen.draw({{}}, {0}, f.points, 0, 40, rng), Error);
  EXPECT_THROW(gen.draw({{0, 1}}, {}, f.points, 0, 40, rng), Error);
  EXPECT_THROW(gen.draw({{0, 12}}, {0}, f.points, 0, 40, rng), Error);
}

}  // namespace
}  // namespace rbso
