#pragma once
/// @file
/// The strategy extension point: from the swarm's best readings, decide where the robots go next.
/// RBSO (strategy/) groups the pbest positions and generates new positions with BSO.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/registry.hpp"
#include "rbso/core/rng.hpp"

#include <vector>

namespace rbso {

/// What a strategy sees at the start of an iteration.
struct SwarmView {
  std::vector<Vec2> pbestPositions;  ///< by robot
  std::vector<double> pbestFitness;  ///< by robot
  std::vector<Vec2> positions;       ///< current robot positions
  int iteration = 0;                 ///< k, from 0
  int iterationBudget = 40;          ///< K = T_g / m_s
};

/// A strategy's decision. `goals` has one entry per robot (generation order).
struct StrategyDecision {
  std::vector<std::vector<int>> groups;  ///< robot indices, in split order (may be empty)
  std::vector<int> centers;              ///< robot index per group
  std::vector<Vec2> goals;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// Decides the next goals. Every goal is inside the bounds and free for the robot radius.
  virtual StrategyDecision decide(const SwarmView& view, Rng& rng) = 0;
  virtual std::vector<ParamInfo> params() const = 0;
};

struct StrategyContext {
  const CollisionChecker* collision = nullptr;  ///< outlives the strategy
  double robotRadius = 5.0;
  ParamEntries params;  ///< the scenario's strategy.* entries (no name)
};

using StrategyRegistry = Registry<Strategy, StrategyContext>;
StrategyRegistry& strategyRegistry();

}  // namespace rbso
