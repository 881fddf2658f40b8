// Registration of the built-in strategies.

#include "rbso/strategy/builtin_strategies.hpp"

#include "rbso/core/strategy.hpp"
#include "rbso/strategy/baseline_strategies.hpp"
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
  registry.add(
      "pso", [](const StrategyContext& c) { return std::make_unique<PsoStrategy>(c); },
      "baseline: robotic particle swarm optimisation (inertia, cognitive and social pulls, clamped "
      "velocity)");
  registry.add(
      "gso", [](const StrategyContext& c) { return std::make_unique<GsoStrategy>(c); },
      "baseline: glowworm swarm optimisation (Krishnanand & Ghose 2009), for several signal sources");
  registry.add(
      "levy", [](const StrategyContext& c) { return std::make_unique<LevyStrategy>(c); },
      "baseline: Levy walk (power-law step lengths, exponent mu)");
  registry.add(
      "sweep", [](const StrategyContext& c) { return std::make_unique<SweepStrategy>(c); },
      "baseline: coverage, one strip per robot swept in boustrophedon lanes 2 epsilon apart");
}

}  // namespace rbso
