#pragma once
/// @file
/// A baseline strategy without any swarm intelligence: every goal is drawn uniformly from the free
/// space (rejection sampling in the bounds shrunk by the robot radius). Registered as "random_walk"
/// by registerBuiltinStrategies(); it tells how much RBSO's grouping and generation add.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/strategy.hpp"
#include "rbso/strategy/generation.hpp"

#include <vector>

namespace rbso {

/// The parameters of the random-walk baseline; keys under `strategy.`.
struct RandomWalkParams {
  int attempts = 1000;  ///< attempts: uniform draws per goal before the nearest-free-point repair, >= 1
};

/// Goals uniform in free space. decide() returns no groups and no centres. Not copyable.
class RandomWalkStrategy : public Strategy {
 public:
  /// @throws ConfigError for an unknown key or a bad value in context.params.
  /// @throws rbso::Error when context.collision is null or the radius is negative.
  explicit RandomWalkStrategy(const StrategyContext& context);
  RandomWalkStrategy(const RandomWalkStrategy&) = delete;
  RandomWalkStrategy& operator=(const RandomWalkStrategy&) = delete;

  /// One goal per robot: up to `attempts` uniform points in the shrunk bounds (two uniform() calls
  /// each), the first free one taken; else the last one moved to the nearest free point.
  /// @throws rbso::Error when the map has no free point for the radius.
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  std::vector<ParamInfo> params() const override;

 private:
  const CollisionChecker* collision_;
  double radius_;
  RandomWalkParams params_;
  GoalGenerator repair_;  // clamp() and nearestFreePoint() only
};

}  // namespace rbso
