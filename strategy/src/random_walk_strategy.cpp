// The random-walk baseline: goals uniform in free space.

#include "rbso/strategy/random_walk_strategy.hpp"

#include "rbso/core/error.hpp"

namespace rbso {
namespace {

ParamSet randomWalkParamSet(RandomWalkParams& p) {
  ParamSet set("strategy");
  set.add("attempts", p.attempts, Interval::closed(1, 1e9),
          "uniform draws per goal before moving the last one to the nearest free point, >= 1");
  return set;
}

const CollisionChecker& requireCollision(const StrategyContext& context) {
  if (context.collision == nullptr) throw Error("random_walk strategy: the context has no collision checker");
  return *context.collision;
}

}  // namespace

RandomWalkStrategy::RandomWalkStrategy(const StrategyContext& context)
    : collision_(&requireCollision(context)),
      radius_(context.robotRadius),
      repair_(*collision_, context.robotRadius, GenerationParams{}) {
  randomWalkParamSet(params_).bind(context.params);
}

StrategyDecision RandomWalkStrategy::decide(const SwarmView& view, Rng& rng) {
  const Rect& b = collision_->world().bounds;
  StrategyDecision out;
  for (std::size_t i = 0; i < view.pbestPositions.size(); ++i) {
    Vec2 goal;
    bool free = false;
    for (int a = 0; a < params_.attempts && !free; ++a) {
      const double x = rng.uniform(b.min.x() + radius_, b.max.x() - radius_);
      const double y = rng.uniform(b.min.y() + radius_, b.max.y() - radius_);
      goal = repair_.clamp(Vec2(x, y));
      free = collision_->discFree(goal, radius_);
    }
    if (!free) {
      const auto repaired = repair_.nearestFreePoint(goal);
      if (!repaired) throw Error("random_walk strategy: no free point for the robot radius in the map");
      goal = *repaired;
    }
    out.goals.push_back(goal);
  }
  return out;
}

std::vector<ParamInfo> RandomWalkStrategy::params() const {
  RandomWalkParams copy = params_;
  return randomWalkParamSet(copy).describe();
}

}  // namespace rbso
