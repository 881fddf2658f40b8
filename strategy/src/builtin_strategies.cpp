// Registration of the built-in strategies.

#include "rbso/strategy/builtin_strategies.hpp"

#include "rbso/core/strategy.hpp"
#include "rbso/strategy/random_walk_strategy.hpp"
#include "rbso/strategy/rbso_strategy.hpp"

#include <memory>

namespace rbso {

void registerBuiltinStrategies() {
  StrategyRegistry& registry = strategyRegistry();
  registry.add(
      "rbso", [](const StrategyContext& c) { return std::make_unique<RbsoStrategy>(c); },
      "Robotic BSO: DIANA / farthest-pair grouping, BSO new-position generation (paper §3.1-3.2)");
  registry.add(
      "random_walk", [](const StrategyContext& c) { return std::make_unique<RandomWalkStrategy>(c); },
      "baseline: every goal uniform in the free space");
}

}  // namespace rbso
