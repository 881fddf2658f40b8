#include "rbso/planning/ompl_planner.hpp"

#include "exact_checker.hpp"
#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace rbso {
namespace {

using test::pathClear;

constexpr double kRadius = 5.0;
// Per-query budget in these tests: small, so that the suite over ~50 planners stays fast.
constexpr const char* kTimeLimit = "0.1";

std::vector<std::string> registeredPlanners() {
  registerBuiltinPlanners();
  return plannerRegistry().names();
}

bool declares(const Planner& planner, const std::string& key) {
  const std::vector<ParamInfo> infos = planner.params();
  return std::any_of(infos.begin(), infos.end(), [&](const ParamInfo& i) { return i.key == key; });
}

const ParamInfo* findParam(const std::vector<ParamInfo>& infos, const std::string& key) {
  for (const ParamInfo& i : infos) {
    if (i.key == key) return &i;
  }
  return nullptr;
}

// A planner by registry name; OMPL planners get the test's small budgets (others take no such keys).
std::unique_ptr<Planner> makePlanner(const std::string& name, const CollisionChecker& checker,
                                     ParamEntries params = {}, std::uint64_t seed = 1) {
  registerBuiltinPlanners();
  PlannerContext context{&checker, {}, seed};
  const std::unique_ptr<Planner> probe = plannerRegistry().create(name, context, {"test", 0}, "planner.name");
  if (declares(*probe, "time_limit")) context.params.push_back({"time_limit", kTimeLimit, {"test", 0}});
  if (declares(*probe, "roadmap_vertices"))
    context.params.push_back({"roadmap_vertices", "400", {"test", 0}});
  for (ParamEntry& e : params) context.params.push_back(std::move(e));
  return plannerRegistry().create(name, context, {"test", 0}, "planner.name");
}

World emptyWorld() {
  World w;
  w.bounds = {{0.0, 0.0}, {200.0, 200.0}};
  return w;
}

// A box and a disc across the diagonal from (20, 20) to (180, 180), and a box off it.
World easyWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{60.0, 60.0}, {110.0, 100.0}});
  w.obstacles.push_back(Circle{{140.0, 140.0}, 15.0});
  w.obstacles.push_back(Rect{{30.0, 130.0}, {60.0, 160.0}});
  return w;
}

// The goal (180, 180) sits in a room closed by two walls and the map bounds.
World enclosedGoalWorld() {
  World w = emptyWorld();
  w.obstacles.push_back(Rect{{150.0, 150.0}, {200.0, 156.0}});
  w.obstacles.push_back(Rect{{150.0, 150.0}, {156.0, 200.0}});
  w.obstacles.push_back(Rect{{40.0, 0.0}, {60.0, 120.0}});
  return w;
}

// What every result must satisfy, by an independent exact check.
void expectHonest(const World& world, const PlanResult& result, const Vec2& start, const Vec2& goal,
                  const std::string& what) {
  SCOPED_TRACE(what + " (" + toString(result.status) + ")");
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.front(), start);
  if (result.status == PlanStatus::ExactSolution) {
    EXPECT_EQ(result.path.back(), goal);
    EXPECT_GE(result.length, (goal - start).norm() - 1e-9);
  }
  std::string why;
  EXPECT_TRUE(pathClear(world, result.path, kRadius, &why)) << why;
  EXPECT_NEAR(result.length, pathLength(result.path), 1e-9);
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, FindsAClearPathOnAnEasyMap) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner(GetParam(), collision);
  const Vec2 start(20.0, 20.0), goal(180.0, 180.0);
  const PlanResult result = planner->plan({start, goal, kRadius}, StopCondition{});
  ASSERT_EQ(result.status, PlanStatus::ExactSolution);
  expectHonest(world, result, start, goal, "plan");
}

// Already at the goal: a solved query of length 0, alone, in a batch and in a row (informed
// planners such as aitstar used to throw OMPL's "transformation is not up to date").
TEST_P(EveryPlanner, StartEqualToGoalIsSolvedWithLengthZero) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner(GetParam(), collision);
  const Vec2 at(20.0, 20.0), other(180.0, 180.0);
  const PlanResult single = planner->plan({at, at, kRadius}, StopCondition{});
  EXPECT_EQ(single.status, PlanStatus::ExactSolution);
  EXPECT_EQ(single.length, 0.0);
  ASSERT_FALSE(single.path.empty());
  EXPECT_EQ(single.path.front(), at);
  const std::vector<PlanResult> pairs = planner->planPairs({{at, at, kRadius}, {other, other, kRadius}}, {});
  for (const PlanResult& r : pairs) {
    EXPECT_EQ(r.status, PlanStatus::ExactSolution);
    EXPECT_EQ(r.length, 0.0);
  }
  const auto row = planner->planRows({{at}, {at, other}, kRadius}, StopCondition::after(5.0)).front();
  EXPECT_EQ(row[0].status, PlanStatus::ExactSolution);
  EXPECT_NEAR(row[0].length, 0.0, 1e-9);
}

TEST_P(EveryPlanner, EnclosedGoalIsNotSolved) {
  const World world = enclosedGoalWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner(GetParam(), collision);
  const Vec2 start(20.0, 20.0), goal(180.0, 180.0);
  ASSERT_TRUE(collision.discFree(goal, kRadius));
  const PlanResult result = planner->plan({start, goal, kRadius}, StopCondition::after(5.0));
  EXPECT_NE(result.status, PlanStatus::ExactSolution);
  expectHonest(world, result, start, goal, "plan");
}

TEST_P(EveryPlanner, StartOrGoalInCollisionIsRefused) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner(GetParam(), collision);
  const Vec2 start(80.0, 80.0), goal(180.0, 180.0);  // inside the first box
  const PlanResult result = planner->plan({start, goal, kRadius}, StopCondition{});
  EXPECT_EQ(result.status, PlanStatus::InvalidStart);
  ASSERT_EQ(result.path.size(), 1u);
  EXPECT_EQ(result.path.front(), start);
  const PlanResult touchingWall = planner->plan({{2.0, 100.0}, goal, kRadius}, StopCondition{});
  EXPECT_EQ(touchingWall.status, PlanStatus::InvalidStart);
  const PlanResult goalInBox = planner->plan({{20.0, 20.0}, start, kRadius}, StopCondition{});
  EXPECT_EQ(goalInBox.status, PlanStatus::InvalidGoal);
  EXPECT_EQ(goalInBox.path.size(), 1u);
}

TEST_P(EveryPlanner, UnknownParameterIsAnErrorListingTheValidOnes) {
  const CollisionWorld collision(easyWorld());
  auto planner = makePlanner(GetParam(), collision);
  ASSERT_FALSE(planner->params().empty());
  const std::string someValidKey = planner->params().front().key;
  try {
    makePlanner(GetParam(), collision, {{"no_such_key", "1", {"scenario.yaml", 7}}});
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scenario.yaml:7"), std::string::npos) << what;
    EXPECT_NE(what.find("planner.no_such_key"), std::string::npos) << what;
    EXPECT_NE(what.find(someValidKey), std::string::npos) << what;
  }
}

TEST_P(EveryPlanner, PlanManyAnswersARowHonestly) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner(GetParam(), collision);
  const Vec2 start(20.0, 20.0);
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}, {80.0, 80.0}, {185.0, 30.0}, {25.0, 25.0}};
  const std::vector<PlanResult> row = planner->planRows({{start}, goals, kRadius}, StopCondition{}).front();
  ASSERT_EQ(row.size(), goals.size());
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (g == 2) {  // inside a box
      EXPECT_EQ(row[g].status, PlanStatus::InvalidGoal);
      continue;
    }
    expectHonest(world, row[g], start, goals[g], "goal " + std::to_string(g));
  }
  EXPECT_EQ(row[4].status, PlanStatus::ExactSolution);  // in sight of the start
  int solved = 0;
  for (const PlanResult& r : row) solved += r.solved() ? 1 : 0;
  EXPECT_GE(solved, 3);
}

// Leaves the heap's free lists holding `blocks` small chunks of `value`, freed in a scrambled order,
// so that what a planner allocates next starts from other bytes and other addresses.
void scrambleHeap(int blocks, double value) {
  std::vector<double*> chunks;
  for (int i = 0; i < blocks; ++i) {
    const std::size_t n = 4 + static_cast<std::size_t>(i % 13);
    double* chunk = new double[n];
    std::fill(chunk, chunk + n, value);
    chunks.push_back(chunk);
  }
  for (int i = 0; i < blocks; ++i) delete[] chunks[static_cast<std::size_t>((i * 7919) % blocks)];
}

// A planner that calls itself deterministic gives the same rows every time, from fresh objects on
// differently used heaps, with clocks out of reach. Before InitialisedLbtRrt (ompl_catalog.cpp) it
// failed for lbtrrt in about half the runs (OMPL 1.5.2 reads an uninitialised cost). RRT*'s ties
// by pointer address (RowGoal, ompl_space.hpp) showed only in missions: EveryStrategyEveryPlanner.
TEST_P(EveryPlanner, DeterministicPlannersRepeatTheirRows) {
  const World world = loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/paper-map.yaml");
  const CollisionWorld collision(world);
  ParamEntries unclocked;
  {
    const auto probe = makePlanner(GetParam(), collision);
    if (!probe->caps().deterministic) GTEST_SKIP() << "not deterministic by its own account";
    for (const char* key : {"time_limit", "roadmap_time"}) {
      if (declares(*probe, key)) unclocked.push_back({key, "60", {"test", 0}});
    }
  }
  // Robots and goals of a short paper mission's first iteration (one goal on the map's edge).
  const std::vector<Vec2> starts{{693.0, 18.8}, {33.8, 104.5}, {41.5, 308.8}, {646.4, 962.0}};
  const std::vector<Vec2> goals{{183.2, 29.5}, {469.8, 234.9}, {5.0, 113.3}, {264.7, 410.6}};
  std::vector<std::vector<PlanResult>> first;
  for (int round = 0; round < 4; ++round) {
    scrambleHeap(997 * round + 101, 1e3 * round - 7.0);
    const auto rows =
        makePlanner(GetParam(), collision, unclocked)->planRows({starts, goals, kRadius}, StopCondition{});
    if (round == 0) {
      first = rows;
      continue;
    }
    for (std::size_t r = 0; r < starts.size(); ++r) {
      for (std::size_t g = 0; g < goals.size(); ++g) {
        EXPECT_EQ(rows[r][g].path, first[r][g].path) << "round " << round << " row " << r << " goal " << g;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryPlanner, ::testing::ValuesIn(registeredPlanners()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---- OMPL specifics ----

TEST(OmplPlanner, RegistersEveryPlannerTheIssueNames) {
  registerBuiltinPlanners();
  for (const char* name :
       {"rrt",     "rrtconnect",  "rrtstar", "informedrrtstar", "sorrtstar", "rrtsharp", "rrtxstatic",
        "lbtrrt",  "trrt",        "bitstar", "abitstar",        "aitstar",   "prm",      "prmstar",
        "lazyprm", "lazyprmstar", "spars",   "spars2",          "fmt",       "bfmt",     "est",
        "biest",   "sbl",         "kpiece1", "bkpiece1",        "lbkpiece1", "stride",   "pdst",
        "sst"}) {
    EXPECT_TRUE(plannerRegistry().has(name)) << name;
    EXPECT_FALSE(plannerRegistry().summary(name).empty()) << name;
  }
}

TEST(OmplPlanner, CapsAndRowStrategies) {
  const CollisionWorld collision(easyWorld());
  PlannerContext context{&collision, {}, 1};
  const OmplPlanner prm(context, "prm");
  EXPECT_EQ(prm.rowStrategy(), "roadmap");
  EXPECT_TRUE(prm.caps().multiQuery);
  EXPECT_TRUE(prm.caps().deterministic);
  EXPECT_FALSE(prm.caps().reactive);
  const OmplPlanner rrtstar(context, "rrtstar");
  EXPECT_EQ(rrtstar.rowStrategy(), "tree");
  EXPECT_TRUE(rrtstar.caps().optimizing);
  EXPECT_FALSE(rrtstar.caps().multiQuery);
  EXPECT_TRUE(rrtstar.caps().deterministic);  // default: 500 iterations per tree
  EXPECT_EQ(rrtstar.settings().iterations, 500);
  context.params = {{"iterations", "0", {}}};
  EXPECT_FALSE(OmplPlanner(context, "rrtstar").caps().deterministic);  // time-limited
  context.params = {};
  const OmplPlanner rrtconnect(context, "rrtconnect");
  EXPECT_EQ(rrtconnect.rowStrategy(), "pairs");
  EXPECT_FALSE(rrtconnect.caps().optimizing);
  context.params = {{"iterations", "500", {}}, {"row_strategy", "tree", {}}};
  const OmplPlanner rrt(context, "rrt");
  EXPECT_EQ(rrt.rowStrategy(), "tree");
  EXPECT_TRUE(rrt.caps().deterministic);
  EXPECT_THROW(OmplPlanner(context, "rrtconnect"), ConfigError);  // row_strategy: not tree-capable
  EXPECT_THROW(OmplPlanner(context, "no_such_planner"), UnknownNameError);
}

TEST(OmplPlanner, OmplParameterSetByNameTakesEffectAndIsListed) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  PlannerContext context{
      &collision, {{"range", "15", {}}, {"simplify", "false", {}}, {"goal_bias", "0.2", {}}}, 3};
  OmplPlanner rrt(context, "rrt");
  const std::vector<ParamInfo> infos = rrt.params();
  const ParamInfo* range = findParam(infos, "range");
  ASSERT_NE(range, nullptr);
  EXPECT_EQ(std::stod(range->value), 15.0);
  EXPECT_EQ(range->type, "real");
  ASSERT_NE(findParam(infos, "goal_bias"), nullptr);
  EXPECT_EQ(std::stod(findParam(infos, "goal_bias")->value), 0.2);
  ASSERT_NE(findParam(infos, "time_limit"), nullptr);
  const Vec2 start(20.0, 20.0), goal(180.0, 180.0);
  const PlanResult result = rrt.plan({start, goal, kRadius}, StopCondition{});
  ASSERT_EQ(result.status, PlanStatus::ExactSolution);
  expectHonest(world, result, start, goal, "rrt");
  for (std::size_t i = 1; i < result.path.size(); ++i) {
    EXPECT_LE((result.path[i] - result.path[i - 1]).norm(), 15.0 + 1e-9) << "segment " << i;
  }
}

TEST(OmplPlanner, BadOmplValuesAreConfigErrors) {
  const CollisionWorld collision(easyWorld());
  const auto make = [&](const std::string& name, const std::string& key, const std::string& value) {
    PlannerContext context{&collision, {{key, value, {"s.yaml", 3}}}, 1};
    OmplPlanner planner(context, name);
  };
  EXPECT_THROW(make("rrt", "range", "-1"), ConfigError);
  EXPECT_THROW(make("rrt", "range", "far"), ConfigError);
  EXPECT_THROW(make("rrt", "range", "5m"), ConfigError);
  EXPECT_THROW(make("prm", "max_nearest_neighbors", "2.5"), ConfigError);
  EXPECT_THROW(make("rrtstar", "delay_collision_checking", "maybe"), ConfigError);
  EXPECT_THROW(make("rrt", "time_limit", "0"), ConfigError);
  EXPECT_THROW(make("rrt", "objective", "clearance"), ConfigError);
  EXPECT_NO_THROW(make("rrtstar", "delay_collision_checking", "false"));
  EXPECT_NO_THROW(make("prm", "max_nearest_neighbors", "15"));
  try {
    make("prmstar", "max_nearest_neighbors", "15");  // PRM* chooses k itself: not one of its keys
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3"), std::string::npos) << e.what();
  }
}

TEST(OmplPlanner, SameSeedSameRoadmapAndPaths) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  const Vec2 start(20.0, 20.0);
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}, {185.0, 30.0}};
  for (const char* name : {"prm", "lazyprmstar"}) {
    auto a = makePlanner(name, collision, {}, 11);
    auto b = makePlanner(name, collision, {}, 11);
    const auto rowA = a->planRows({{start}, goals, kRadius}, StopCondition{}).front();
    const auto rowB = b->planRows({{start}, goals, kRadius}, StopCondition{}).front();
    for (std::size_t g = 0; g < goals.size(); ++g) {
      EXPECT_EQ(rowA[g].path, rowB[g].path) << name << " goal " << g;
      // A single query is the same graph search as the row's entry.
      const PlanResult single = a->plan({start, goals[g], kRadius}, StopCondition{});
      EXPECT_EQ(single.path, rowA[g].path) << name << " goal " << g;
    }
  }
}

TEST(OmplPlanner, PairsDoNotDependOnTheThreadCount) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  const Vec2 start(20.0, 20.0);
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}, {185.0, 30.0}, {100.0, 20.0}};
  auto one = makePlanner("rrtconnect", collision, {{"threads", "1", {}}}, 5);
  auto two = makePlanner("rrtconnect", collision, {{"threads", "2", {}}}, 5);
  const auto rowOne = one->planRows({{start}, goals, kRadius}, StopCondition{}).front();
  const auto rowTwo = two->planRows({{start}, goals, kRadius}, StopCondition{}).front();
  for (std::size_t g = 0; g < goals.size(); ++g) {
    ASSERT_TRUE(rowOne[g].solved());
    EXPECT_EQ(rowOne[g].path, rowTwo[g].path) << "goal " << g;
    const PlanResult single = one->plan({start, goals[g], kRadius}, StopCondition{});
    EXPECT_EQ(single.path, rowOne[g].path) << "goal " << g;
  }
}

TEST(OmplPlanner, MatrixRowsEqualRowByRowAnswersWhateverTheThreadCount) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  const std::vector<Vec2> starts{{20.0, 20.0}, {180.0, 20.0}, {30.0, 170.0}};
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}, {185.0, 30.0}, {100.0, 20.0}};
  for (const char* name : {"rrtstar", "rrtconnect", "prm"}) {
    const bool roadmap = std::string(name) == "prm";
    // The clock out of reach (a sanitizer build runs ~10x slower): the search alone ends a query.
    auto tree = [](const char* threads) {
      return ParamEntries{{"threads", threads, {}}, {"time_limit", "600", {}}};
    };
    auto one = makePlanner(name, collision, roadmap ? ParamEntries{} : tree("1"), 4);
    auto two = makePlanner(name, collision, roadmap ? ParamEntries{} : tree("2"), 4);
    const auto matrix = two->planRows({starts, goals, kRadius}, StopCondition{});
    ASSERT_EQ(matrix.size(), starts.size()) << name;
    for (std::size_t r = 0; r < starts.size(); ++r) {
      const auto row = one->planRows({{starts[r]}, goals, kRadius}, StopCondition{}).front();
      ASSERT_EQ(matrix[r].size(), goals.size()) << name;
      for (std::size_t g = 0; g < goals.size(); ++g) {
        EXPECT_TRUE(matrix[r][g].solved()) << name << " row " << r << " goal " << g;
        EXPECT_EQ(matrix[r][g].path, row[g].path) << name << " row " << r << " goal " << g;
      }
    }
  }
}

TEST(OmplPlanner, IterationLimitedTreeRowsRepeat) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  const Vec2 start(20.0, 20.0);
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}};
  const ParamEntries params{{"iterations", "1500", {}}, {"time_limit", "5", {}}};
  auto a = makePlanner("rrtstar", collision, params, 8);
  auto b = makePlanner("rrtstar", collision, params, 8);
  const auto rowA = a->planRows({{start}, goals, kRadius}, StopCondition{}).front();
  const auto rowB = b->planRows({{start}, goals, kRadius}, StopCondition{}).front();
  for (std::size_t g = 0; g < goals.size(); ++g) {
    ASSERT_TRUE(rowA[g].solved());
    EXPECT_EQ(rowA[g].path, rowB[g].path) << "goal " << g;
  }
}

TEST(OmplPlanner, RoadmapRowsAreNoShorterThanTheGeodesicOptimum) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  registerBuiltinPlanners();
  if (!plannerRegistry().has("geodesic")) GTEST_SKIP() << "no geodesic planner registered";
  auto geodesic = plannerRegistry().create("geodesic", {&collision, {}, 1}, {"test", 0}, "planner.name");
  const std::vector<Vec2> starts{{20.0, 20.0}, {180.0, 180.0}, {90.0, 40.0}};
  const std::vector<Vec2> goals{{180.0, 180.0}, {20.0, 180.0}, {185.0, 30.0}, {150.0, 100.0}, {45.0, 170.0}};
  for (const char* name : {"prm", "prmstar"}) {
    auto planner = makePlanner(name, collision);
    for (const Vec2& s : starts) {
      const auto row = planner->planRows({{s}, goals, kRadius}, StopCondition{}).front();
      const auto best = geodesic->planRows({{s}, goals, kRadius}, StopCondition{}).front();
      for (std::size_t g = 0; g < goals.size(); ++g) {
        expectHonest(world, row[g], s, goals[g], name);
        ASSERT_TRUE(row[g].solved()) << name << " goal " << g;
        ASSERT_TRUE(best[g].solved());
        EXPECT_GE(row[g].length, best[g].length * (1.0 - 1e-3)) << name << " goal " << g;
        EXPECT_LE(row[g].length, best[g].length * 1.5) << name << " goal " << g;
      }
    }
  }
}

TEST(OmplPlanner, EachRadiusHasItsOwnRoadmap) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner("prm", collision);
  const Vec2 start(20.0, 20.0), goal(180.0, 180.0);
  for (double r : {5.0, 2.0, 8.0}) {
    const PlanResult result = planner->plan({start, goal, r}, StopCondition{});
    ASSERT_EQ(result.status, PlanStatus::ExactSolution) << r;
    std::string why;
    EXPECT_TRUE(pathClear(world, result.path, r, &why)) << why;
  }
  EXPECT_THROW(planner->plan({start, goal, -1.0}, StopCondition{}), GeometryError);
}

TEST(OmplPlanner, InvalidGoalsInARowAreMarked) {
  const World world = easyWorld();
  const CollisionWorld collision(world);
  auto planner = makePlanner("rrtstar", collision);
  const Vec2 start(20.0, 20.0);
  const auto row =
      planner->planRows({{start}, {{80.0, 80.0}, {180.0, 180.0}}, kRadius}, StopCondition{}).front();
  EXPECT_EQ(row[0].status, PlanStatus::InvalidGoal);
  EXPECT_EQ(row[1].status, PlanStatus::ExactSolution);
  const auto refused =
      planner->planRows({{{80.0, 80.0}}, {{180.0, 180.0}}, kRadius}, StopCondition{}).front();
  EXPECT_EQ(refused[0].status, PlanStatus::InvalidStart);
}

}  // namespace
}  // namespace rbso

namespace rbso {
namespace {

// A single query across a MovingAI room map, where PRM's fixed roadmap (2,000 milestones, the
// default) does not join the corners: with grow_until_solved (what `rbso plan` sets) PRM keeps
// growing until the query is solved, as OMPL's PRM::solve does; without it (missions) the answer
// stays approximate. Either way the path is clear by the exact check.
TEST(OmplPlanner, PrmGrowsItsRoadmapUntilASingleQueryIsSolved) {
  const World world = loadMap(std::string(RBSO_REAL_MAPS_DIR) + "/movingai/room-64-64-8.map");
  CollisionWorld collision(world);
  registerBuiltinPlanners();
  const Vec2 start{1.5, 1.5}, goal{62.5, 62.5};
  const double r = 0.3;
  for (std::uint64_t seed : {1u, 2u}) {
    auto make = [&](const char* grow) {
      PlannerContext context{&collision, {{"time_limit", "30", {}}, {"grow_until_solved", grow, {}}}, seed};
      return plannerRegistry().create("prm", context, {"test", 0}, "planner.name");
    };
    const PlanResult fixed = make("false")->plan({start, goal, r}, {});
    EXPECT_FALSE(fixed.solved()) << "seed " << seed
                                 << ": the fixed roadmap joins the corners; pick a harder query";
    const PlanResult grown = make("true")->plan({start, goal, r}, {});
    EXPECT_TRUE(grown.solved()) << "seed " << seed << ": " << toString(grown.status);
    EXPECT_GE(grown.length, (goal - start).norm());
    EXPECT_TRUE(pathClear(world, grown.path, r));
    EXPECT_TRUE(pathClear(world, fixed.path, r));
  }
}

}  // namespace
}  // namespace rbso
