#pragma once
// Minimal planner and collision checker for the cost-model tests.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/planner.hpp"

#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace rbso {
namespace testutil {

/// An empty 1000 x 1000 world; the queries say everything is free.
class FakeChecker final : public CollisionChecker {
 public:
  FakeChecker() { world_.bounds = Rect{{0.0, 0.0}, {1000.0, 1000.0}}; }
  const World& world() const override { return world_; }
  bool discFree(const Vec2&, double) const override { return true; }
  bool sweptDiscFree(const Vec2&, const Vec2&, double) const override { return true; }
  double obstacleDistance(const Vec2&) const override { return std::numeric_limits<double>::infinity(); }

 private:
  World world_;
};

/// Plans the straight line, except for goals listed in `failures`: an approximate solution ends
/// half way, every other failing status returns the start alone. Records every request. Plans
/// against its own FakeChecker (everything free).
class FakePlanner final : public Planner {
 public:
  FakePlanner() : Planner(&checker(), "fake planner") {}
  std::vector<std::pair<Vec2, PlanStatus>> failures;
  std::vector<PlanRequest> requests;
  double reportedTime = 0.25;  ///< s, what every batch answer reports as its planning time

  PlannerCaps caps() const override { return {}; }
  std::vector<ParamInfo> params() const override { return {}; }

 protected:
  PlanResult solve(const PlanRequest& request, const StopCondition&) override {
    requests.push_back(request);
    PlanResult result;
    result.status = PlanStatus::ExactSolution;
    result.path = {request.start, request.goal};
    for (const auto& [goal, status] : failures) {
      if (goal == request.goal) {
        result.status = status;
        result.path = {request.start};
        if (status == PlanStatus::ApproximateSolution)
          result.path.push_back((request.start + request.goal) / 2);
      }
    }
    result.planningTime = reportedTime;
    return result;
  }

 private:
  static const FakeChecker& checker() {
    static const FakeChecker shared;
    return shared;
  }
};

}  // namespace testutil
}  // namespace rbso
