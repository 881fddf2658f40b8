// The RBSO strategy behind the Strategy interface: registry, parameters (YAML / --set), decisions.

#include "exact_checker.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/core/strategy.hpp"
#include "rbso/strategy/builtin_strategies.hpp"
#include "rbso/strategy/random_walk_strategy.hpp"
#include "rbso/strategy/rbso_strategy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace rbso {
namespace {

using test::ExactChecker;

World paperLikeWorld() {
  World w;
  w.name = "test";
  w.bounds = {{0, 0}, {1000, 1000}};
  w.obstacles.push_back(Rect{{120, 340}, {210, 410}});
  w.obstacles.push_back(Rect{{400, 100}, {700, 300}});
  w.obstacles.push_back(Circle{{800, 200}, 40});
  w.obstacles.push_back(Polygon({{500, 500}, {560, 520}, {540, 600}}));
  w.obstacles.push_back(Rect{{300, 650}, {900, 900}});
  return w;
}

ParamEntry set(const std::string& key, const std::string& value) { return {key, value, {"--set", 0}}; }

StrategyContext context(const CollisionChecker& checker, ParamEntries entries = {}) {
  StrategyContext c;
  c.collision = &checker;
  c.robotRadius = 5.0;
  c.params = std::move(entries);
  return c;
}

/// A swarm of n robots at free random pbest positions; fitness mostly 0 with a few readings.
SwarmView swarm(const World& w, int n, std::uint64_t seed, int iteration = 0) {
  Rng rng(seed);
  SwarmView v;
  while (static_cast<int>(v.pbestPositions.size()) < n) {
    const Vec2 p(rng.uniform(0, 1000), rng.uniform(0, 1000));
    if (!w.discFree(p, 5.0)) continue;
    v.pbestPositions.push_back(p);
    v.pbestFitness.push_back(rng.uniform() < 0.2 ? rng.uniform(0.0, 0.05) : 0.0);
    v.positions.push_back(p);
  }
  v.iteration = iteration;
  v.iterationBudget = 40;
  return v;
}

TEST(RbsoStrategy, IsRegisteredByName) {
  registerBuiltinStrategies();
  registerBuiltinStrategies();  // idempotent
  StrategyRegistry& registry = strategyRegistry();
  EXPECT_TRUE(registry.has("rbso"));
  EXPECT_TRUE(registry.has("random_walk"));
  const ExactChecker checker(paperLikeWorld());
  const auto s = registry.create("rbso", context(checker), {"scenario.yaml", 3}, "strategy.name");
  ASSERT_NE(s, nullptr);
  EXPECT_NE(dynamic_cast<RbsoStrategy*>(s.get()), nullptr);
  EXPECT_THROW(registry.create("bso", context(checker), {"scenario.yaml", 3}, "strategy.name"),
               UnknownNameError);
}

TEST(RbsoStrategy, BindsSetStyleEntries) {
  const ExactChecker checker(paperLikeWorld());
  const RbsoStrategy s(context(
      checker, {set("p_one", "0.3"), set("p_center", "0.6"), set("max_groups", "3"),
                set("group_distance", "100"), set("grouping", "farthest_pair"), set("stop_rule", "within"),
                set("step_scale", "250"), set("slope", "10"), set("redraws", "5")}));
  const RbsoParams& p = s.settings();
  EXPECT_EQ(p.pOne, 0.3);
  EXPECT_EQ(p.pCenter, 0.6);
  EXPECT_EQ(p.maxGroups, 3);
  EXPECT_EQ(p.groupDistance, 100.0);
  EXPECT_EQ(p.grouping, "farthest_pair");
  EXPECT_EQ(p.stopRule, "within");
  EXPECT_EQ(p.stepScale, 250.0);
  EXPECT_EQ(p.slope, 10.0);
  EXPECT_EQ(p.redraws, 5);
  EXPECT_EQ(s.generator().params().pOne, 0.3);
  EXPECT_EQ(s.generator().params().stepScale, 250.0);
  // A later entry overrides an earlier one (scenario value, then --set).
  const RbsoStrategy t(context(checker, {{"p_one", "0.5", {"scenario.yaml", 7}}, set("p_one", "0.3")}));
  EXPECT_EQ(t.settings().pOne, 0.3);
}

// From scenario YAML and a --set override through the registry, as apps/ builds it.
TEST(RbsoStrategy, TakesItsKeysFromTheScenarioAndSet) {
  registerBuiltinStrategies();
  const char* yaml = R"(map:
  bounds: {min: [0, 0], max: [500, 400]}
strategy: {name: rbso, p_one: 0.5, grouping: farthest_pair,
           step_scale: 120}
)";
  const Scenario sc = parseScenario(yaml, "s.yaml", {parseAssignment("strategy.p_one=0.3", {"--set", 0})});
  const ExactChecker checker(sc.world);
  StrategyContext c = context(checker, sc.strategy.params);
  const auto s = strategyRegistry().create(sc.strategy.name, c, sc.strategy.nameWhere, "strategy.name");
  const auto& rbso = dynamic_cast<const RbsoStrategy&>(*s);
  EXPECT_EQ(rbso.settings().pOne, 0.3);
  EXPECT_EQ(rbso.settings().grouping, "farthest_pair");
  EXPECT_EQ(rbso.generator().params().stepScale, 120.0);
  // A bad value in the file names the file and its line.
  const Scenario bad =
      parseScenario("map: {bounds: {min: [0, 0], max: [500, 400]}}\nstrategy:\n  p_one: 1.5\n", "bad.yaml");
  try {
    strategyRegistry().create(bad.strategy.name, context(checker, bad.strategy.params),
                              bad.strategy.nameWhere, "strategy.name");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.yaml:3: strategy.p_one: ", 0), 0u) << e.what();
  }
}

TEST(RbsoStrategy, RejectsBadParameters) {
  const ExactChecker checker(paperLikeWorld());
  auto message = [&](ParamEntries entries) {
    try {
      RbsoStrategy s(context(checker, std::move(entries)));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({set("p_one", "1.5")}).rfind("--set:0: strategy.p_one: ", 0), 0u)
      << message({set("p_one", "1.5")});
  EXPECT_NE(message({{"p_center", "-0.1", {"s.yaml", 12}}}).find("s.yaml:12: strategy.p_center"),
            std::string::npos);
  EXPECT_NE(message({set("p_two", "0.3")}).find("unknown key"), std::string::npos);
  EXPECT_NE(message({set("p_two", "0.3")}).find("p_one"), std::string::npos);  // lists the known keys
  EXPECT_NE(message({set("grouping", "kmeans")}).find("diana"), std::string::npos);
  EXPECT_NE(message({set("stop_rule", "never")}).find("between"), std::string::npos);
  EXPECT_NE(message({set("max_groups", "-1")}).find("strategy.max_groups"), std::string::npos);
  EXPECT_NE(message({set("max_groups", "2.5")}).find("strategy.max_groups"), std::string::npos);
  EXPECT_NE(message({set("slope", "0")}).find("strategy.slope"), std::string::npos);
  EXPECT_NE(message({set("step_scale", "abc")}).find("strategy.step_scale"), std::string::npos);
  EXPECT_NE(message({set("redraws", "-2")}).find("strategy.redraws"), std::string::npos);
  // The struct constructor checks the same ranges.
  RbsoParams bad;
  bad.pOne = 2.0;
  EXPECT_THROW(RbsoStrategy(checker, 5.0, bad), ConfigError);
  bad = RbsoParams{};
  bad.grouping = "kmeans";
  EXPECT_THROW(RbsoStrategy(checker, 5.0, bad), ConfigError);
  StrategyContext none;
  EXPECT_THROW(RbsoStrategy{none}, Error);
}

TEST(RbsoStrategy, DescribesItsParameters) {
  const ExactChecker checker(paperLikeWorld());
  const RbsoStrategy s(context(checker, {set("p_one", "0.3")}));
  std::vector<std::string> keys;
  for (const ParamInfo& info : s.params()) keys.push_back(info.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"p_one", "p_center", "max_groups", "group_distance", "grouping",
                                            "stop_rule", "step_scale", "slope", "redraws", "boundary"}));
  EXPECT_EQ(std::stod(s.params()[0].value), 0.3);
  EXPECT_EQ(s.params()[9].value, "clamp");
  EXPECT_EQ(s.params()[9].range, "clamp|reflect");
  EXPECT_EQ(s.params()[0].range, "[0, 1]");
  EXPECT_EQ(s.params()[4].range, "diana|farthest_pair");
}

TEST(RbsoStrategy, ResolvesDefaults) {
  World w = paperLikeWorld();
  w.bounds.max.y() = 600;
  const ExactChecker checker(w);
  const RbsoStrategy s(context(checker));
  EXPECT_DOUBLE_EQ(s.generator().params().stepScale, 700.0);  // 0.7 x the larger side (1000)
  EXPECT_EQ(s.settings().pOne, 0.4);
  EXPECT_EQ(s.settings().pCenter, 0.8);
  EXPECT_EQ(s.generator().params().boundary, BoundaryRule::Clamp);
  EXPECT_EQ(RbsoStrategy(context(checker, {set("boundary", "reflect")})).generator().params().boundary,
            BoundaryRule::Reflect);
  // m_g = N / 4, at least 2 (m_d large so that only m_g stops the split loop).
  const ExactChecker big(paperLikeWorld());
  const RbsoStrategy far(context(big, {set("group_distance", "1e9")}));
  EXPECT_EQ(far.group(swarm(big.world(), 20, 1).pbestPositions).groups.size(), 5u);
  EXPECT_EQ(far.group(swarm(big.world(), 7, 1).pbestPositions).groups.size(), 2u);
  EXPECT_EQ(far.group(swarm(big.world(), 1, 1).pbestPositions).groups.size(), 1u);
}

TEST(RbsoStrategy, DecidesGroupsCentresAndFreeGoals) {
  const ExactChecker checker(paperLikeWorld());
  for (const char* grouping : {"diana", "farthest_pair"}) {
    RbsoStrategy s(context(checker, {set("grouping", grouping)}));
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
      const SwarmView view = swarm(checker.world(), 20, seed, static_cast<int>(seed));
      Rng rng(seed);
      const RbsoDecision d = s.decideWithDetails(view, rng);
      const StrategyDecision& sd = d.decision;
      EXPECT_EQ(sd.groups, s.group(view.pbestPositions).groups);
      ASSERT_EQ(sd.centers.size(), sd.groups.size());
      std::vector<int> seen(20, 0);
      for (std::size_t g = 0; g < sd.groups.size(); ++g) {
        for (int i : sd.groups[g]) ++seen[i];
        ASSERT_NE(std::find(sd.groups[g].begin(), sd.groups[g].end(), sd.centers[g]), sd.groups[g].end());
        for (int i : sd.groups[g]) EXPECT_LE(view.pbestFitness[i], view.pbestFitness[sd.centers[g]]);
      }
      EXPECT_EQ(seen, std::vector<int>(20, 1));
      ASSERT_EQ(sd.goals.size(), 20u);
      ASSERT_EQ(d.draws.size(), 20u);
      for (std::size_t i = 0; i < sd.goals.size(); ++i) {
        EXPECT_TRUE(checker.world().discFree(sd.goals[i], 5.0)) << sd.goals[i].transpose();
        EXPECT_EQ(sd.goals[i], d.draws[i].goal);
      }
    }
  }
}

TEST(RbsoStrategy, SameSeedSameDecision) {
  const ExactChecker checker(paperLikeWorld());
  RbsoStrategy s(context(checker));
  const SwarmView view = swarm(checker.world(), 20, 3);
  Rng a(99), b(99), c(100);
  const StrategyDecision da = s.decide(view, a), db = s.decide(view, b), dc = s.decide(view, c);
  EXPECT_EQ(da.groups, db.groups);
  EXPECT_EQ(da.centers, db.centers);
  EXPECT_EQ(da.goals, db.goals);
  EXPECT_NE(da.goals, dc.goals);
  // decide() and decideWithDetails() use the Rng the same way.
  Rng d(99);
  EXPECT_EQ(s.decideWithDetails(view, d).decision.goals, da.goals);
}

TEST(RbsoStrategy, HandlesTinySwarmsAndMisuse) {
  const ExactChecker checker(paperLikeWorld());
  RbsoStrategy s(context(checker, {set("p_one", "0")}));
  Rng rng(1);
  EXPECT_TRUE(s.decide(SwarmView{}, rng).goals.empty());
  const SwarmView one = swarm(checker.world(), 1, 4);
  const RbsoDecision d = s.decideWithDetails(one, rng);
  EXPECT_EQ(d.decision.groups, (std::vector<std::vector<int>>{{0}}));
  EXPECT_EQ(d.decision.centers, (std::vector<int>{0}));
  ASSERT_EQ(d.draws.size(), 1u);
  EXPECT_TRUE(isOneGroupBase(d.draws[0].kind));  // p_one = 0, but one group: the fallback
  SwarmView broken = swarm(checker.world(), 4, 4);
  broken.pbestFitness.pop_back();
  EXPECT_THROW(s.decide(broken, rng), Error);
}

TEST(RbsoStrategy, RandomWalkBaselineGivesFreeUniformGoals) {
  registerBuiltinStrategies();
  const ExactChecker checker(paperLikeWorld());
  auto s = strategyRegistry().create("random_walk", context(checker), {"--set", 0}, "strategy.name");
  Rng rng(5);
  const SwarmView view = swarm(checker.world(), 20, 5);
  double sumX = 0.0;
  int count = 0;
  for (int i = 0; i < 200; ++i) {
    const StrategyDecision d = s->decide(view, rng);
    EXPECT_TRUE(d.groups.empty());
    ASSERT_EQ(d.goals.size(), 20u);
    for (const Vec2& g : d.goals) {
      ASSERT_TRUE(checker.world().discFree(g, 5.0));
      sumX += g.x();
      ++count;
    }
  }
  EXPECT_NEAR(sumX / count, 500.0, 30.0);  // loose: obstacles skew the free area a little
  EXPECT_THROW(strategyRegistry().create("random_walk", context(checker, {set("attempts", "0")}),
                                         {"--set", 0}, "strategy.name"),
               ConfigError);
}

}  // namespace
}  // namespace rbso
