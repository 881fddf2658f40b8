#pragma once
/// @file
/// A mission scenario (README "Map and scenario files"): the world plus swarm, targets, signal and mission
/// settings, and the raw settings of the pluggable components (strategy, planner, allocation),
/// which those components bind and check themselves through their ParamSets.

#include "rbso/core/params.hpp"
#include "rbso/core/signal_field.hpp"
#include "rbso/core/world.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rbso {

/// Where robots start.
struct SwarmStart {
  bool random = true;     ///< uniformly in free space (when no `around` and no positions)
  Vec2 around{0.0, 0.0};  ///< deployment point, used when `aroundSet`
  bool aroundSet = false;
  double spread = 50.0;         ///< units, > 0: robots start within this distance of `around`
  std::vector<Vec2> positions;  ///< listed starts, one per robot, when not empty
};

/// The swarm: homogeneous disc robots.
struct SwarmConfig {
  int robots = 20;      ///< N, >= 1
  double radius = 5.0;  ///< robot disc radius r, units, > 0
  double speed = 10.0;  ///< max speed v, units/s, > 0
  SwarmStart start;
};

/// Where targets are.
struct TargetsConfig {
  int random = 10;           ///< number of targets placed in free space, when `listed` is empty
  std::vector<Vec2> listed;  ///< explicit targets (the map's own targets when it lists some)
};

/// Time and step budgets of a mission (docs/algorithm.md §3).
struct MissionConfig {
  double dt = 0.1;                 ///< time step, s, > 0
  int maxSteps = 20000;            ///< T_g: the mission's step budget, >= 1
  int maxStepsPerIteration = 500;  ///< m_s: steps per iteration at most, >= 1
};

/// A robot failure the scenario schedules.
struct ScheduledFailure {
  int robot = 0;  ///< robot index, in [0, N)
  int step = 0;   ///< the robot stops for good before the moves of this step, in [0, T_g]
};

/// Faults injected into a mission (README "Faults"): robots that stop for good and stay where they
/// are (an obstacle for the others), and Gaussian noise on every reading.
struct FaultsConfig {
  std::vector<ScheduledFailure> failures;  ///< at most one per robot
  double failureRate = 0.0;                ///< probability per live robot per step, [0, 1]
  double sensorNoise = 0.0;                ///< standard deviation of the noise added to readings, >= 0
  /// The scenario has a `faults` section: its keys appear in the resolved settings and results.json
  /// lists the failures. Without one, outputs are those of a build without faults.
  bool given = false;
};

/// A component's raw settings; `name` selects the implementation from its registry.
struct ComponentConfig {
  std::string name;
  ParamEntries params;         ///< everything but `name`, bound later by the component
  SourceLocation nameWhere{};  ///< where `name` was set (file line 0: the default)
};

/// A complete scenario. Defaults are the paper's (Table 2).
struct Scenario {
  std::string file;     ///< the scenario file ("" when built in code)
  std::string mapFile;  ///< the map file as written in the scenario ("" when embedded)
  World world;
  std::uint64_t seed = 1;
  SwarmConfig swarm;
  TargetsConfig targets;
  SignalParams signal;
  MissionConfig mission;
  FaultsConfig faults;
  ComponentConfig strategy{"rbso", {}, {}};
  ComponentConfig planner{"bug", {}, {}};
  ComponentConfig allocation{"hungarian", {}, {}};  ///< `name` is the key `solver`
  /// Where each dotted key was set (the last setting wins), for messages about it.
  std::map<std::string, SourceLocation> sources;
  /// Where `key` was set; the file as a whole (line 0) when it has its default.
  SourceLocation where(const std::string& key) const {
    auto it = sources.find(key);
    return it != sources.end() ? it->second : SourceLocation{file, 0};
  }
};

/// A seed as written ("42"): digits only, at most 2^64 - 1 (no sign, no spaces, nothing empty).
/// @throws ConfigError at `where`/`key` otherwise.
std::uint64_t parseSeedText(const std::string& text, const SourceLocation& where, const std::string& key);

/// Reads a scenario file. Its map is a file relative to the scenario's folder (`map: x.yaml`) or
/// embedded (`map: {bounds: ..., obstacles: ...}`). `overrides` ("swarm.robots=30", ...) apply
/// after the file, as if written in it.
/// @throws ConfigError / MapFormatError "<file>:<line>: <key>: <what>" for any bad input:
/// unknown keys, wrong types, values out of range, a missing map, listed targets or starts in
/// obstacles or outside the bounds.
Scenario loadScenario(const std::string& path, const std::vector<ParamEntry>& overrides = {});

/// A scenario file, or a map file run with the default scenario (the paper's settings) on it.
/// @throws as loadScenario() or loadMap().
Scenario loadScenarioOrMap(const std::string& path, const std::vector<ParamEntry>& overrides = {});

/// Parses scenario YAML text; `file` names it in messages and anchors a relative map path.
Scenario parseScenario(const std::string& yamlText, const std::string& file,
                       const std::vector<ParamEntry>& overrides = {});

/// The fully resolved settings, every key with its value, as (dotted key, YAML text) pairs in a
/// fixed order: swarm.*, targets.*, signal.*, mission.*, faults.* (when given), then the components'
/// raw entries.
std::vector<std::pair<std::string, std::string>> resolvedSettings(const Scenario& scenario);

/// The scenario as YAML with its map embedded; parseScenario(scenarioToYaml(s)) reproduces s.
std::string scenarioToYaml(const Scenario& scenario);

/// True when the file at `path` is a scenario (has a `swarm`, `mission`, `map`, ... key) rather
/// than a map. Used by the `rbso map` verbs, which accept both.
bool looksLikeScenario(const std::string& path);

}  // namespace rbso
