#pragma once
/// @file
/// Where a scenario's targets and robots are at the start: listed ones as given, others drawn in
/// free space with the scenario's seed. The one place that decides it, for the mission engine and
/// for `rbso map render` alike.

#include "rbso/formats/scenario.hpp"

#include <vector>

namespace rbso {

/// Initial positions of a mission.
struct Placement {
  std::vector<Vec2> targets;      ///< by target index
  std::vector<Vec2> robotStarts;  ///< by robot index
};

/// Places the targets (where a robot disc centred on them is free, docs/algorithm.md §2, at least two
/// capture distances apart) and the robots (discs free and not overlapping each other). Random
/// draws use streams derived from the scenario's seed, so the targets do not change when only the
/// swarm does.
/// @throws ConfigError naming `swarm.robots` / `targets.random` (with the scenario file) when they
/// do not fit in the map's free space.
Placement placeEntities(const Scenario& scenario);

}  // namespace rbso
