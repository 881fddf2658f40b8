// Grouping: DIANA and farthest-pair splits on hand-checked sets, their properties over random
// sets, the stop rules, and group centres.

#include "rbso/strategy/grouping.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace rbso {
namespace {

using Groups = std::vector<std::vector<int>>;

GroupingParams params(int maxGroups, double groupDistance, StopRule rule = StopRule::Between) {
  GroupingParams p;
  p.maxGroups = maxGroups;
  p.groupDistance = groupDistance;
  p.rule = rule;
  return p;
}

std::vector<Vec2> onLine(const std::vector<double>& xs) {
  std::vector<Vec2> out;
  for (double x : xs) out.emplace_back(x, 0.0);
  return out;
}

// ---------------------------------------------------------------------------------------------
// DIANA, hand-checked

TEST(Diana, SplitsTwoClearClusters) {
  const std::vector<Vec2> pts = {{0, 0}, {100, 0}, {1, 0}, {101, 0}, {0, 1}, {100, 1}};
  const Grouping g = groupDiana(pts, params(2, 250));
  EXPECT_EQ(g.groups, (Groups{{0, 2, 4}, {1, 3, 5}}));
  ASSERT_EQ(g.splits.size(), 1u);
  EXPECT_EQ(g.stop, GroupingStop::MaxGroups);
  // D > m_d = 50 stops the between rule after the first split even with room for 5 groups.
  const Grouping h = groupDiana(pts, params(5, 50));
  EXPECT_EQ(h.groups, (Groups{{0, 2, 4}, {1, 3, 5}}));
  EXPECT_EQ(h.stop, GroupingStop::GroupDistance);
  EXPECT_GT(h.splits[0].betweenDistance, 50.0);
}

// Hand computation on the line 0:0, 1:1, 2:3, 3:10, 4:11.
//   d01=1 d02=3 d03=10 d04=11 d12=2 d13=9 d14=10 d23=7 d24=8 d34=1
//   mean distance to the others: p0 25/4, p1 22/4, p2 20/4, p3 27/4, p4 30/4 -> splinter {4}
//   rest {0,1,2,3}: (mean to rest) - (mean to splinter):
//     p0 14/3 - 11 < 0, p1 12/3 - 10 < 0, p2 12/3 - 8 < 0, p3 26/3 - 1 = 7.67 > 0 -> move 3
//   rest {0,1,2}: p0 2 - 10.5, p1 1.5 - 9.5, p2 2.5 - 7.5: all negative -> stop
//   split 1: {0,1,2} | {3,4}, D = (10+11+9+10+7+8)/6 = 55/6
//   split 2 (largest diameter: {0,1,2} with 3 > 1): means p0 2, p1 1.5, p2 2.5 -> splinter {2};
//     rest {0,1}: p0 1 - 3 < 0, p1 1 - 2 < 0 -> {0,1} | {2}, D = (3+2)/2 = 2.5
//   split order: [{0,1,2},{3,4}] -> remove {0,1,2}, append {0,1}, {2} -> [{3,4},{0,1},{2}]
TEST(Diana, MatchesHandComputationOnALine) {
  const std::vector<Vec2> pts = onLine({0, 1, 3, 10, 11});
  const Grouping g = groupDiana(pts, params(3, 1000));
  EXPECT_EQ(g.groups, (Groups{{3, 4}, {0, 1}, {2}}));
  ASSERT_EQ(g.splits.size(), 2u);
  EXPECT_EQ(g.splits[0].first, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(g.splits[0].second, (std::vector<int>{3, 4}));
  EXPECT_NEAR(g.splits[0].betweenDistance, 55.0 / 6.0, 1e-12);
  EXPECT_NEAR(g.splits[0].parentDiameter, 11.0, 1e-12);
  EXPECT_NEAR(g.splits[0].parentMeanDistance, 62.0 / 10.0, 1e-12);
  EXPECT_EQ(g.splits[1].first, (std::vector<int>{0, 1}));
  EXPECT_EQ(g.splits[1].second, (std::vector<int>{2}));
  EXPECT_NEAR(g.splits[1].betweenDistance, 2.5, 1e-12);
  EXPECT_EQ(g.stop, GroupingStop::MaxGroups);

  // Between rule: D1 = 9.1667 > 5 stops after one split; with m_d = 9.2 the loop goes on to m_g.
  EXPECT_EQ(groupDiana(pts, params(3, 5)).groups, (Groups{{0, 1, 2}, {3, 4}}));
  EXPECT_EQ(groupDiana(pts, params(3, 9.2)).groups, (Groups{{3, 4}, {0, 1}, {2}}));
  // Group ties: after split 2, {3,4} and {0,1} both have diameter 1: {0,1} holds the lower index
  // and splits first (splinter seed 0 by the lowest-index tie), then {3,4}.
  EXPECT_EQ(groupDiana(pts, params(4, 9.2)).groups, (Groups{{3, 4}, {2}, {0}, {1}}));
  EXPECT_EQ(groupDiana(pts, params(5, 9.2)).groups, (Groups{{2}, {0}, {1}, {3}, {4}}));
}

// Three clusters A = 0..2 near (0,0), B = 3..5 near (100,0), C = 6..8 near (50,400).
// C has the largest mean distances, so the first split is AB | C; then AB (diameter ~100) splits.
// Split order: [AB, C] -> [C, A, B].
TEST(Diana, SplitsThreeClustersInSplitOrder) {
  const std::vector<Vec2> pts = {{0, 0},  {2, 1},    {1, 3},    {100, 0}, {102, 2},
                                 {99, 3}, {50, 400}, {52, 401}, {49, 398}};
  const Grouping g = groupDiana(pts, params(3, 1000));
  EXPECT_EQ(g.groups, (Groups{{6, 7, 8}, {0, 1, 2}, {3, 4, 5}}));
  ASSERT_EQ(g.splits.size(), 2u);
  EXPECT_EQ(g.splits[0].first, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(g.splits[0].second, (std::vector<int>{6, 7, 8}));
}

// A unit square's corners 0:(0,0), 1:(1,0), 2:(1,1), 3:(0,1); sides 1, diagonals sqrt2.
//   All mean distances are (2 + sqrt2)/3: splinter seed 0 (lowest index).
//   rest {1,2,3}: p1 (1+sqrt2)/2 - 1 = 0.207, p2 1 - sqrt2 < 0, p3 (sqrt2+1)/2 - 1 = 0.207:
//     tie of 1 and 3 -> move 1 (lowest index).
//   rest {2,3}: p2 1 - (sqrt2+1)/2 < 0, p3 the same -> stop: {0,1} | {2,3}, D = (1+sqrt2)/2.
//   Next (m_g = 4): both groups have diameter 1 -> {0,1} (lowest index) -> {0} | {1};
//   then {2,3} -> {2} | {3}. Split order: [{0,1},{2,3}] -> [{2,3},{0},{1}] -> [{0},{1},{2},{3}].
TEST(Diana, BreaksTiesOnASquareByLowestIndex) {
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Grouping two = groupDiana(pts, params(2, 250));
  EXPECT_EQ(two.groups, (Groups{{0, 1}, {2, 3}}));
  EXPECT_NEAR(two.splits[0].betweenDistance, (1.0 + std::sqrt(2.0)) / 2.0, 1e-12);
  EXPECT_EQ(groupDiana(pts, params(3, 250)).groups, (Groups{{2, 3}, {0}, {1}}));
  EXPECT_EQ(groupDiana(pts, params(4, 250)).groups, (Groups{{0}, {1}, {2}, {3}}));
  // The same square scaled and shifted far from the origin (rounding differs, the ties do not).
  std::vector<Vec2> far;
  for (const Vec2& p : pts) far.push_back(Vec2(12345.678, -9876.5) + 3.7 * p);
  EXPECT_EQ(groupDiana(far, params(2, 250)).groups, (Groups{{0, 1}, {2, 3}}));
}

// Coincident points: all distances 0, so every mean ties: the splinter is the lowest index and
// nothing moves (gains are 0, not positive). Pairs of coincident points: 0,1 at (0,0), 2,3 at (10,0):
//   seed 0 (all means 20/3); rest {1,2,3}: p1 10 - 0 = 10, p2 5 - 10, p3 5 - 10 -> move 1;
//   rest {2,3}: p2 0 - 10 < 0 -> {0,1} | {2,3}.
TEST(Diana, HandlesCoincidentPoints) {
  const std::vector<Vec2> same(4, Vec2(5, 5));
  EXPECT_EQ(groupDiana(same, params(2, 250)).groups, (Groups{{0}, {1, 2, 3}}));
  EXPECT_EQ(groupDiana(same, params(3, 250)).groups, (Groups{{0}, {1}, {2, 3}}));
  EXPECT_EQ(groupDiana(same, params(3, 250, StopRule::Within)).groups, (Groups{{0}, {1, 2, 3}}));
  const std::vector<Vec2> pairs = {{0, 0}, {0, 0}, {10, 0}, {10, 0}};
  EXPECT_EQ(groupDiana(pairs, params(2, 250)).groups, (Groups{{0, 1}, {2, 3}}));
  // m_g = 4: {0,1} and {2,3} both have diameter 0; {0,1} first, then {2,3}.
  EXPECT_EQ(groupDiana(pairs, params(4, 250)).groups, (Groups{{0}, {1}, {2}, {3}}));
}

TEST(Diana, HandlesOneAndTwoPoints) {
  EXPECT_TRUE(groupDiana({}, params(2, 250)).groups.empty());
  const Grouping one = groupDiana({{3, 4}}, params(5, 250));
  EXPECT_EQ(one.groups, (Groups{{0}}));
  EXPECT_TRUE(one.splits.empty());
  EXPECT_EQ(one.stop, GroupingStop::TooFewPoints);
  // N = 2 always gives two groups, whatever m_g (below 2 acts as 2) and m_d.
  for (int mg : {0, 1, 2, 7}) {
    for (double md : {0.0, 1e9}) {
      for (StopRule rule : {StopRule::Between, StopRule::Within}) {
        EXPECT_EQ(groupDiana({{3, 4}, {3, 4}}, params(mg, md, rule)).groups, (Groups{{0}, {1}}));
        EXPECT_EQ(groupDiana({{0, 0}, {9, 9}}, params(mg, md, rule)).groups, (Groups{{0}, {1}}));
      }
    }
  }
}

TEST(Diana, WithinRuleSplitsOnlySpreadGroups) {
  // Line 0,1,3,10,11: mean internal distances {0,1,2}: 2, {3,4}: 1.
  const std::vector<Vec2> pts = onLine({0, 1, 3, 10, 11});
  // m_d = 1.5: the first split always happens; {0,1,2} (largest diameter) has mean 2 > 1.5 -> split;
  // then {3,4} and {0,1} (diameter 1, {0,1} selected by lowest index) have mean 1 <= 1.5 -> stop.
  const Grouping g = groupDiana(pts, params(5, 1.5, StopRule::Within));
  EXPECT_EQ(g.groups, (Groups{{3, 4}, {0, 1}, {2}}));
  EXPECT_EQ(g.stop, GroupingStop::GroupDistance);
  // m_d = 2: {0,1,2} no longer qualifies.
  EXPECT_EQ(groupDiana(pts, params(5, 2.0, StopRule::Within)).groups, (Groups{{0, 1, 2}, {3, 4}}));
  // m_d = 0: splits down to m_g.
  EXPECT_EQ(groupDiana(pts, params(4, 0.0, StopRule::Within)).groups.size(), 4u);
}

TEST(Diana, RejectsNonFinitePoints) {
  EXPECT_THROW(groupDiana({{0, 0}, {NAN, 1}}, params(2, 250)), Error);
  EXPECT_THROW(groupFarthestPair({{0, 0}, {INFINITY, 1}}, params(2, 250)), Error);
}

// ---------------------------------------------------------------------------------------------
// farthest_pair, hand-checked

// Line 0:0, 1:1, 2:3, 3:10, 4:11. Farthest pair (0,4), d = 11: p1 (1 vs 10) and p2 (3 vs 8) join 0,
// p3 (10 vs 1) joins 4 -> {0,1,2} | {3,4}. Mean internal distances: {0,1,2} (1+3+2)/3 = 2, {3,4} 1:
// next {0,1,2}: farthest (0,2), p1 (1 vs 2) joins 0 -> {0,1} | {2}.
TEST(FarthestPair, MatchesHandComputationOnALine) {
  const std::vector<Vec2> pts = onLine({0, 1, 3, 10, 11});
  const Grouping g = groupFarthestPair(pts, params(3, 1000));
  EXPECT_EQ(g.groups, (Groups{{3, 4}, {0, 1}, {2}}));
  EXPECT_NEAR(g.splits[0].betweenDistance, 55.0 / 6.0, 1e-12);
}

// Line 0:0, 1:10, 2:5. Farthest pair (0,1); 2 is equidistant and joins 0 -> {0,2} | {1}.
// DIANA differs: means p0 7.5, p1 7.5, p2 5 -> seed 0; rest {1,2}: p1 5 - 10 < 0, p2 5 - 5 = 0 is not
// positive -> {0} | {1,2}.
TEST(FarthestPair, DiffersFromDianaOnAnEquidistantMember) {
  const std::vector<Vec2> pts = onLine({0, 10, 5});
  EXPECT_EQ(groupFarthestPair(pts, params(2, 250)).groups, (Groups{{0, 2}, {1}}));
  EXPECT_EQ(groupDiana(pts, params(2, 250)).groups, (Groups{{0}, {1, 2}}));
}

// Selection by mean internal distance, not diameter. X = {0,1} at distance 10 (mean 10);
// Y = {2..6}: four points at (1000,0) and one at (1012,0) (diameter 12, mean 4.8).
// First split separates X from Y (the farthest pair is 0 and 6). Then farthest_pair splits X
// (mean 10 > 4.8) while DIANA splits Y (diameter 12 > 10).
TEST(FarthestPair, SelectsTheGroupOfLargestMeanDistance) {
  const std::vector<Vec2> pts = {{0, 0}, {0, 10}, {1000, 0}, {1000, 0}, {1000, 0}, {1000, 0}, {1012, 0}};
  EXPECT_EQ(groupFarthestPair(pts, params(3, 1e9)).groups, (Groups{{2, 3, 4, 5, 6}, {0}, {1}}));
  EXPECT_EQ(groupDiana(pts, params(3, 1e9)).groups, (Groups{{0, 1}, {2, 3, 4, 5}, {6}}));
}

TEST(FarthestPair, HandlesCoincidentPointsAndSmallSets) {
  EXPECT_EQ(groupFarthestPair(std::vector<Vec2>(4, Vec2(1, 1)), params(2, 250)).groups,
            (Groups{{0, 2, 3}, {1}}));
  EXPECT_EQ(groupFarthestPair({{1, 1}}, params(2, 250)).groups, (Groups{{0}}));
  EXPECT_EQ(groupFarthestPair({{1, 1}, {1, 1}}, params(2, 250)).groups, (Groups{{0}, {1}}));
}

// ---------------------------------------------------------------------------------------------
// Properties over random point sets

/// Random point sets of several kinds: uniform, clustered, with duplicates, on a coarse lattice.
std::vector<Vec2> randomPoints(Rng& rng, int n, int kind) {
  std::vector<Vec2> pts;
  std::vector<Vec2> centres;
  for (int c = 0; c < 4; ++c) centres.emplace_back(rng.uniform(0, 1000), rng.uniform(0, 1000));
  for (int i = 0; i < n; ++i) {
    switch (kind) {
      case 0:
        pts.emplace_back(rng.uniform(0, 1000), rng.uniform(0, 1000));
        break;
      case 1: {
        const Vec2& c = centres[rng.index(centres.size())];
        pts.push_back(c + 30.0 * Vec2(rng.normal(), rng.normal()));
        break;
      }
      case 2:
        if (i > 0 && rng.uniform() < 0.4)
          pts.push_back(pts[rng.index(pts.size())]);
        else
          pts.emplace_back(rng.uniform(0, 1000), rng.uniform(0, 1000));
        break;
      default:
        pts.emplace_back(100.0 * rng.index(4), 100.0 * rng.index(4));
        break;
    }
  }
  return pts;
}

double largestDiameter(const std::vector<Vec2>& pts, const Groups& groups) {
  double best = 0.0;
  for (const auto& g : groups) best = std::max(best, groupDiameter(pts, g));
  return best;
}

/// Replays the recorded splits from the whole swarm, checking each against independent
/// computations, and that the replay ends in the reported groups (split order included).
void checkReplay(const std::vector<Vec2>& pts, const Grouping& g, bool diana, const std::string& where) {
  const int n = static_cast<int>(pts.size());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  Groups current{all};
  for (std::size_t s = 0; s < g.splits.size(); ++s) {
    const GroupSplit& split = g.splits[s];
    ASSERT_FALSE(split.first.empty()) << where;
    ASSERT_FALSE(split.second.empty()) << where;
    EXPECT_LT(split.first.front(), split.second.front()) << where;
    std::vector<int> merged = split.first;
    merged.insert(merged.end(), split.second.begin(), split.second.end());
    std::sort(merged.begin(), merged.end());
    const auto parent = std::find(current.begin(), current.end(), merged);
    ASSERT_NE(parent, current.end()) << where << " split " << s;
    const double before = largestDiameter(pts, current);
    const double parentDiameter = groupDiameter(pts, *parent);
    EXPECT_NEAR(split.parentDiameter, parentDiameter, 1e-9) << where;
    EXPECT_NEAR(split.parentMeanDistance, meanInternalDistance(pts, *parent), 1e-9) << where;
    EXPECT_NEAR(split.betweenDistance, meanBetweenDistance(pts, split.first, split.second), 1e-9) << where;
    if (diana) {
      // DIANA splits the group of largest diameter (among those that can split).
      double splittable = 0.0;
      for (const auto& c : current) {
        if (c.size() >= 2) splittable = std::max(splittable, groupDiameter(pts, c));
      }
      EXPECT_NEAR(parentDiameter, splittable, 1e-9) << where << " split " << s;
    } else {
      double best = 0.0;
      for (const auto& c : current) {
        if (c.size() >= 2) best = std::max(best, meanInternalDistance(pts, c));
      }
      EXPECT_NEAR(split.parentMeanDistance, best, 1e-9) << where << " split " << s;
    }
    current.erase(parent);
    current.push_back(split.first);
    current.push_back(split.second);
    // Every split lowers the largest diameter, or keeps it on ties (another group as wide).
    const double after = largestDiameter(pts, current);
    EXPECT_LE(after, before + 1e-9) << where << " split " << s;
    EXPECT_LE(groupDiameter(pts, split.first), parentDiameter + 1e-9) << where;
    EXPECT_LE(groupDiameter(pts, split.second), parentDiameter + 1e-9) << where;
  }
  EXPECT_EQ(current, g.groups) << where;
}

void checkPartition(int n, const Groups& groups, const std::string& where) {
  std::vector<int> seen(n, 0);
  for (const auto& g : groups) {
    ASSERT_FALSE(g.empty()) << where;
    EXPECT_TRUE(std::is_sorted(g.begin(), g.end())) << where;
    for (int i : g) {
      ASSERT_GE(i, 0) << where;
      ASSERT_LT(i, n) << where;
      ++seen[i];
    }
  }
  for (int i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << where << " robot " << i;
}

void checkStopRule(const std::vector<Vec2>& pts, const Grouping& g, const GroupingParams& p, bool diana,
                   const std::string& where) {
  const int n = static_cast<int>(pts.size());
  const int cap = std::clamp(p.maxGroups, 2, n);
  const int groups = static_cast<int>(g.groups.size());
  EXPECT_GE(groups, 2) << where;
  EXPECT_LE(groups, cap) << where;
  EXPECT_EQ(g.splits.size(), g.groups.size() - 1) << where;
  if (p.rule == StopRule::Between) {
    for (std::size_t s = 0; s + 1 < g.splits.size(); ++s) {
      EXPECT_LE(g.splits[s].betweenDistance, p.groupDistance) << where << " split " << s;
    }
    EXPECT_TRUE(g.splits.back().betweenDistance > p.groupDistance || groups == cap) << where;
    EXPECT_EQ(g.stop, groups < cap ? GroupingStop::GroupDistance : g.stop) << where;
  } else {
    for (std::size_t s = 1; s < g.splits.size(); ++s) {
      EXPECT_GT(g.splits[s].parentMeanDistance, p.groupDistance) << where << " split " << s;
    }
    if (groups < cap) {
      EXPECT_EQ(g.stop, GroupingStop::GroupDistance) << where;
      // The group that would be selected next does not qualify.
      const std::vector<int>* next = nullptr;
      double key = -1.0;
      for (const auto& c : g.groups) {
        if (c.size() < 2) continue;
        const double k = diana ? groupDiameter(pts, c) : meanInternalDistance(pts, c);
        if (k > key + 1e-7 || (std::abs(k - key) <= 1e-7 && c.front() < next->front())) {
          key = k;
          next = &c;
        }
      }
      ASSERT_NE(next, nullptr) << where;
      EXPECT_LE(meanInternalDistance(pts, *next), p.groupDistance + 1e-9) << where;
    }
  }
}

TEST(Grouping, PropertiesHoldOnRandomSets) {
  const double distances[] = {0.0, 100.0, 250.0, 500.0, 2000.0};
  int cases = 0;
  int stops[2][2] = {{0, 0}, {0, 0}};  // [rule][stopped by distance?], so both outcomes are exercised
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    Rng rng(seed);
    const int n = 2 + static_cast<int>(rng.index(39));
    const int kind = static_cast<int>(seed % 4);
    const std::vector<Vec2> pts = randomPoints(rng, n, kind);
    GroupingParams p;
    p.maxGroups = 2 + static_cast<int>(rng.index(n));  // up to n + 1: capped at n
    p.groupDistance = distances[rng.index(5)];
    p.rule = rng.uniform() < 0.5 ? StopRule::Between : StopRule::Within;
    for (bool diana : {true, false}) {
      const std::string where = std::string(diana ? "diana" : "farthest_pair") + " seed " +
                                std::to_string(seed) + " n " + std::to_string(n);
      const Grouping g = diana ? groupDiana(pts, p) : groupFarthestPair(pts, p);
      checkPartition(n, g.groups, where);
      checkReplay(pts, g, diana, where);
      checkStopRule(pts, g, p, diana, where);
      ++stops[p.rule == StopRule::Within][g.stop == GroupingStop::GroupDistance];
      // Deterministic.
      EXPECT_EQ((diana ? groupDiana(pts, p) : groupFarthestPair(pts, p)).groups, g.groups) << where;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 800);
  for (auto& rule : stops) {
    EXPECT_GT(rule[0], 20);
    EXPECT_GT(rule[1], 20);
  }
}

/// DIANA's split recomputing every mean from scratch (no incremental sums), for comparison.
std::pair<std::vector<int>, std::vector<int>> naiveDianaSplit(const std::vector<Vec2>& pts,
                                                              const std::vector<int>& group, double tol) {
  auto d = [&](int a, int b) { return (pts[a] - pts[b]).norm(); };
  auto mean = [&](int i, const std::vector<int>& set) {
    double sum = 0.0;
    int count = 0;
    for (int j : set) {
      if (j == i) continue;
      sum += d(i, j);
      ++count;
    }
    return sum / count;
  };
  std::vector<int> rest = group, splinter;
  int seed = rest[0];
  for (int i : rest) {
    if (mean(i, rest) > mean(seed, rest) + tol) seed = i;
  }
  splinter.push_back(seed);
  rest.erase(std::find(rest.begin(), rest.end(), seed));
  while (rest.size() >= 2) {
    int best = -1;
    double bestGain = 0.0;
    for (int i : rest) {
      const double gain = mean(i, rest) - mean(i, splinter);
      if (gain > tol && (best < 0 || gain > bestGain + tol)) {
        best = i;
        bestGain = gain;
      }
    }
    if (best < 0) break;
    splinter.push_back(best);
    rest.erase(std::find(rest.begin(), rest.end(), best));
  }
  std::sort(splinter.begin(), splinter.end());
  return {rest, splinter};
}

// Every recorded DIANA split equals the naive split of its parent.
TEST(Diana, SplitsMatchANaiveReferenceOnRandomSets) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const int n = 2 + static_cast<int>(rng.index(30));
    const std::vector<Vec2> pts = randomPoints(rng, n, static_cast<int>(seed % 4));
    const Grouping g = groupDiana(pts, params(n, 1e300));
    double scale = 0.0;
    for (const Vec2& a : pts) {
      for (const Vec2& b : pts) scale = std::max(scale, (a - b).norm());
    }
    for (const GroupSplit& split : g.splits) {
      std::vector<int> parent = split.first;
      parent.insert(parent.end(), split.second.begin(), split.second.end());
      std::sort(parent.begin(), parent.end());
      auto expected = naiveDianaSplit(pts, parent, 1e-9 * scale);
      if (expected.second.front() < expected.first.front()) std::swap(expected.first, expected.second);
      EXPECT_EQ(split.first, expected.first) << "seed " << seed;
      EXPECT_EQ(split.second, expected.second) << "seed " << seed;
    }
  }
}

// Split all the way down: N - 1 splits, N singletons, the largest diameter never grows.
TEST(Grouping, SplitsDownToSingletonsInNMinusOneSplits) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const int n = 2 + static_cast<int>(rng.index(25));
    const std::vector<Vec2> pts = randomPoints(rng, n, static_cast<int>(seed % 4));
    for (bool diana : {true, false}) {
      const GroupingParams never = params(n + 5, 1e300);  // D never exceeds m_d: only m_g (capped at N) stops
      const Grouping g = diana ? groupDiana(pts, never) : groupFarthestPair(pts, never);
      EXPECT_EQ(g.groups.size(), static_cast<std::size_t>(n));
      EXPECT_EQ(g.splits.size(), static_cast<std::size_t>(n - 1));
      checkPartition(n, g.groups, "seed " + std::to_string(seed));
      checkReplay(pts, g, diana, "seed " + std::to_string(seed));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Centres

TEST(GroupingCenters, PicksTheHighestFitness) {
  Rng rng(1);
  const std::vector<double> fitness = {0.1, 0.5, 0.3, 0.0, 0.9, 0.2};
  EXPECT_EQ(groupCenters({{0, 1, 2}, {3, 4, 5}}, fitness, rng), (std::vector<int>{1, 4}));
  EXPECT_EQ(groupCenters({{5}}, fitness, rng), (std::vector<int>{5}));
  EXPECT_THROW(groupCenters({{}}, fitness, rng), Error);
  EXPECT_THROW(groupCenters({{6}}, fitness, rng), Error);
}

TEST(GroupingCenters, BreaksTiesUniformlyAtRandom) {
  // Group {0,1,2,3,4}: 1, 2 and 4 share the maximum 0.7; group {5,6}: all zero.
  const std::vector<double> fitness = {0.1, 0.7, 0.7, 0.2, 0.7, 0.0, 0.0};
  const Groups groups = {{0, 1, 2, 3, 4}, {5, 6}};
  std::map<int, int> first, second;
  const int draws = 30000;
  for (int s = 0; s < draws; ++s) {
    Rng rng(static_cast<std::uint64_t>(s) + 1000);
    const std::vector<int> c = groupCenters(groups, fitness, rng);
    ++first[c[0]];
    ++second[c[1]];
  }
  ASSERT_EQ(first.size(), 3u);
  for (int i : {1, 2, 4}) {
    const double p = 1.0 / 3.0, sigma = std::sqrt(draws * p * (1 - p));
    EXPECT_NEAR(first[i], draws * p, 4 * sigma) << i;
  }
  ASSERT_EQ(second.size(), 2u);
  for (int i : {5, 6}) EXPECT_NEAR(second[i], draws * 0.5, 4 * std::sqrt(draws * 0.25)) << i;
  // Same seed, same centres.
  Rng a(7), b(7);
  EXPECT_EQ(groupCenters(groups, fitness, a), groupCenters(groups, fitness, b));
}

}  // namespace
}  // namespace rbso
