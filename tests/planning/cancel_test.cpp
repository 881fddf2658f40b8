// StopCondition's cancel flag: a query watching a set flag stops at once, whatever its planner; a
// flag set by another thread during a long anytime query stops it (without the flag the query below
// would run for 600 s, and ctest's timeout would fail the test: the property is "never a hang").

#include "exact_checker.hpp"

#include "rbso/collision/collision_world.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/core/planner.hpp"
#include "rbso/planning/builtin_planners.hpp"

#include "make_planner.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace rbso {
namespace {

using test::makePlanner;

World paperMap() { return loadMap(std::string(RBSO_SOURCE_DIR) + "/maps/paper-map.yaml"); }

TEST(StopCondition, ACancelledConditionIsExpiredWithoutADeadline) {
  std::atomic<bool> flag{false};
  StopCondition stop;
  stop.cancel = &flag;
  EXPECT_FALSE(stop.expired());
  flag = true;
  EXPECT_TRUE(stop.cancelled());
  EXPECT_TRUE(stop.expired());
  EXPECT_FALSE(StopCondition{}.cancelled());
}

TEST(StopCondition, EveryKindOfPlannerStopsOnASetFlag) {
  const World world = paperMap();
  const CollisionWorld collision(world);
  std::atomic<bool> flag{true};
  StopCondition stop;
  stop.cancel = &flag;
  // Far apart, with rectangles between: no planner answers before its first poll.
  const PlanRequest request{{20.0, 20.0}, {980.0, 980.0}, 5.0};
  for (const char* name : {"bug", "geodesic", "prm", "rrtstar", "rrtconnect", "lazyprmstar"}) {
    const bool ompl = std::string(name) != "bug" && std::string(name) != "geodesic";
    auto planner =
        makePlanner(name, collision, ompl ? ParamEntries{{"time_limit", "600", {}}} : ParamEntries{});
    const PlanResult result = planner->plan(request, stop);
    EXPECT_FALSE(result.solved()) << name << ": " << toString(result.status);
    ASSERT_FALSE(result.path.empty()) << name;
    EXPECT_EQ(result.path.front(), request.start) << name;
  }
}

TEST(StopCondition, AFlagSetByAnotherThreadStopsALongAnytimeQuery) {
  const World world = paperMap();
  const CollisionWorld collision(world);
  // The whole 600 s limit would be used: no iteration cap.
  auto planner = makePlanner("rrtstar", collision, {{"time_limit", "600", {}}, {"iterations", "0", {}}});
  std::atomic<bool> flag{false};
  StopCondition stop;
  stop.cancel = &flag;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    flag = true;
  });
  const PlanResult result = planner->plan({{20.0, 20.0}, {980.0, 980.0}, 5.0}, stop);
  canceller.join();
  EXPECT_TRUE(flag.load());
  ASSERT_FALSE(result.path.empty());
  EXPECT_EQ(result.path.front(), Vec2(20.0, 20.0));
}

}  // namespace
}  // namespace rbso
