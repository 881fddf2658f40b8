#pragma once
/// @file
/// The experiment file of `rbso bench`: scenarios x configs x seeds.
///
/// ```yaml
/// name: paper-planners              # [A-Za-z0-9_.-]+ (it becomes the OMPL experiment name)
/// scenarios: [../maps/paper.yaml]   # scenario or map files, relative to this file's folder
/// seeds: {from: 1, to: 50}          # or a list [1, 2, 7]
/// configs:                          # each a named set of scenario overrides
///   - {name: bug, planner: {name: bug}}
///   - {name: rrtstar, planner: {name: rrtstar, time_limit: 0.05}}
/// ```
/// A config's keys other than `name` are scenario sections (swarm, targets, signal, mission,
/// strategy, planner, allocation); they override the scenario's values exactly like `--set`, and
/// a key the scenario does not know is an error at the config's line.

#include "rbso/core/params.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rbso {

/// The most runs (scenarios x configs x seeds) an experiment may have: its manifest, progress and
/// runs file stay small, and a typo in a seed range is refused at once.
inline constexpr std::int64_t kMaxExperimentRuns = 100000;

struct ExperimentScenario {
  std::string label;  ///< the file name without its extension; unique in the experiment
  std::string path;   ///< resolved against the experiment file's folder
  std::string key;    ///< "scenarios[i]", for messages
  SourceLocation where;
};

struct ExperimentConfig {
  std::string name;        ///< [A-Za-z0-9_.-]+, unique in the experiment
  ParamEntries overrides;  ///< dotted scenario keys ("planner.name"), located in the experiment file
  SourceLocation where;
};

struct Experiment {
  std::string file;  ///< the experiment file as given
  std::string name;
  std::vector<ExperimentScenario> scenarios;
  std::vector<std::uint64_t> seeds;  ///< ascending, distinct, >= 0
  std::vector<ExperimentConfig> configs;
  std::string text;  ///< the file's content, for logs
};

/// Reads and checks an experiment file (shape, names, seeds; the scenarios' own contents are checked
/// when they are loaded).
/// @throws ConfigError "<file>:<line>: <key>: <what>" for any problem.
Experiment loadExperiment(const std::string& path);
/// The same from text; relative scenario paths resolve against `file`'s folder.
Experiment parseExperiment(const std::string& yamlText, const std::string& file);

}  // namespace rbso
