// Registers a planner of our own under a new name and runs a paper mission with it.
//
// "straight_or_bug": drive the straight segment when the swept disc is free (one exact FCL query),
// otherwise ask the built-in Bug2 planner. A toy, but it shows the whole extension point: a class
// with solve() / caps() / params(), a factory in the registry, and a scenario that names it.

#include <rbso/rbso.hpp>

#include <iostream>
#include <memory>

namespace {

class StraightOrBug : public rbso::Planner {
 public:
  explicit StraightOrBug(const rbso::PlannerContext& context)
      : rbso::Planner(context.collision, "straight_or_bug planner"),
        collision_(*context.collision),
        bug_(rbso::plannerRegistry().create("bug2", {context.collision, {}, context.seed}, {}, "planner")) {
    for (const rbso::ParamEntry& e : context.params) {
      throw rbso::ConfigError(e.where, "planner." + e.key, "straight_or_bug takes no parameters");
    }
  }

  rbso::PlannerCaps caps() const override { return bug_->caps(); }
  std::vector<rbso::ParamInfo> params() const override { return {}; }

  static inline int straight_ = 0;
  static inline int delegated_ = 0;

 protected:
  // Called for valid queries only: the base class (rbso::Planner::plan) has checked the radius,
  // start and goal, and re-checks the path this returns; it also sets the length and the time.
  rbso::PlanResult solve(const rbso::PlanRequest& request, const rbso::StopCondition& stop) override {
    if (collision_.sweptDiscFree(request.start, request.goal, request.robotRadius)) {
      ++straight_;
      rbso::PlanResult result;
      result.status = rbso::PlanStatus::ExactSolution;
      result.path = {request.start, request.goal};
      return result;
    }
    ++delegated_;
    return bug_->plan(request, stop);
  }

 private:
  const rbso::CollisionChecker& collision_;
  std::unique_ptr<rbso::Planner> bug_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: custom_planner SCENARIO.yaml\n";
    return 2;
  }
  try {
    rbso::registerBuiltins();  // so that "bug2" exists for our planner to delegate to
    rbso::plannerRegistry().add(
        "straight_or_bug", [](const rbso::PlannerContext& c) { return std::make_unique<StraightOrBug>(c); },
        "straight segment when free, else Bug2");

    rbso::MissionSetup mission(
        rbso::loadScenario(argv[1], {{"planner.name", "straight_or_bug", {"example", 0}}}));
    const rbso::RunRecord run = mission.run();
    std::cout << "planner straight_or_bug: " << run.targetsFound() << "/" << run.targets.size()
              << " targets in " << run.steps << " steps; " << StraightOrBug::straight_ << " straight, "
              << StraightOrBug::delegated_ << " delegated to bug2; collisions "
              << run.robotRobotCollisions + run.robotObstacleCollisions << "\n";
    return run.targetsFound() > 0 && StraightOrBug::straight_ > 0 && StraightOrBug::delegated_ > 0 ? 0 : 1;
  } catch (const rbso::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
