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
/// Rows are the live robots (all of them unless some failed: scenario `faults`).
struct SwarmView {
  std::vector<Vec2> pbestPositions;  ///< by row
  std::vector<double> pbestFitness;  ///< by row
  std::vector<Vec2> positions;       ///< current robot positions, by row
  std::vector<double> fitness;       ///< the latest reading at each robot's position, by row
  std::vector<int> robots;           ///< the robot of each row (its index in the swarm)
  int iteration = 0;                 ///< k, from 0
  int iterationBudget = 40;          ///< K = T_g / m_s
};

/// A strategy's decision. `goals` has one entry per robot (generation order).
struct StrategyDecision {
  std::vector<std::vector<int>> groups;  ///< robot indices, in split order (may be empty)
  std::vector<int> centers;              ///< robot index per group
  std::vector<Vec2> goals;
  /// Goal k is row k's own (a coverage plan, a particle's next position): the engine plans it for
  /// that robot without asking the allocator. False: the allocator matches goals to robots.
  bool assigned = false;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  /// Decides the next goals. Every goal is inside the bounds and free for the robot radius.
  virtual StrategyDecision decide(const SwarmView& view, Rng& rng) = 0;
  virtual std::vector<ParamInfo> params() const = 0;
  /// Forgets whatever earlier missions left behind (velocities, luciferin, lanes), so that one
  /// object serves many missions and each runs as with a fresh one. The engine calls it before a
  /// mission's first decision; stateless strategies keep the default, which does nothing.
  virtual void reset() {}
};

struct StrategyContext {
  const CollisionChecker* collision = nullptr;  ///< outlives the strategy
  double robotRadius = 5.0;
  ParamEntries params;  ///< the scenario's strategy.* entries (no name)
  /// How far a robot can drive in one iteration: speed x dt x max_steps_per_iteration, units.
  double reachPerIteration = 5000.0;
  double captureDistance = 10.0;  ///< epsilon, units
};

using StrategyRegistry = Registry<Strategy, StrategyContext>;
StrategyRegistry& strategyRegistry();

}  // namespace rbso
