#pragma once
/// @file
/// The facade that turns a scenario into a runnable mission by asking the registries: the
/// collision world (FCL), the planner, the cost model, the assigner and the strategy. The CLI
/// uses it; so can any embedding program (register your own components first).

#include "rbso/collision/collision_world.hpp"
#include "rbso/engine/mission.hpp"
#include "rbso/reports/run_output.hpp"
#include "rbso/formats/scenario.hpp"

#include <memory>

namespace rbso {

/// Registers every built-in planner, cost model, assigner and strategy, once per process (later
/// calls do nothing, so a component registered under a built-in name stays). Thread-safe.
void registerBuiltins();

/// A scenario with all its components built and checked.
class MissionSetup {
 public:
  /// Builds the components named by the scenario (registerBuiltins() is called first).
  /// @throws ConfigError / UnknownNameError naming the scenario file, line and key.
  explicit MissionSetup(Scenario scenario);
  ~MissionSetup();
  MissionSetup(const MissionSetup&) = delete;
  MissionSetup& operator=(const MissionSetup&) = delete;

  /// Runs the mission once. Components keep their state (roadmaps, caches) between calls, but a
  /// planner's randomness is reseeded per run, so two runs give the same result.
  RunRecord run(const MissionOptions& options = {});

  /// The fully resolved configuration: the scenario's settings with every component's parameters
  /// (defaults included), as written into results.json.
  Settings resolvedConfig() const;

  const Scenario& scenario() const { return scenario_; }
  CollisionWorld& collision() { return *collision_; }
  Planner& planner() { return *planner_; }

 private:
  Scenario scenario_;
  std::unique_ptr<CollisionWorld> collision_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<CostModel> costModel_;
  std::unique_ptr<Assigner> assigner_;
  std::unique_ptr<Strategy> strategy_;
  std::unique_ptr<Allocator> allocator_;
  std::string costName_;
  std::string evaluation_;  ///< lazy | full
};

}  // namespace rbso
