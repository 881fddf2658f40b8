#pragma once
// Internal to planning/: the catalog of OMPL geometric planners (ompl_catalog.cpp) as the adapter
// (ompl_planner.cpp) uses it. Keeps the planner headers, which compile slowly, in one translation unit.

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace rbso::ompl_detail {

/// How planRows answers a row (see ompl_planner.hpp).
enum class RowKind { Roadmap, Tree, Pairs };

/// One OMPL planner as the adapter offers it.
struct PlannerSpec {
  using MakeFn = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;
  std::string name;               ///< lowercase registry name
  std::string summary;            ///< one line
  RowKind kind = RowKind::Pairs;  ///< Roadmap, or the default row strategy of a single-query planner
  bool treeCapable = false;       ///< a tree grown from the start alone is a usable row structure
  bool optimizing = false;        ///< asymptotically (near-)optimal
  bool multiThreaded = false;     ///< runs threads of its own (never deterministic)
  bool lazyEdges = false;         ///< leaves the edges of its graph unchecked (LazyPRM, LazyRRT)
  /// Default `iterations`: anytime tree planners get a budget so that a run ends the same way on
  /// any machine (0: the run ends by itself, at its first solution or its sample set's end, or by
  /// time_limit).
  int defaultIterations = 0;
  /// Builds the planner. Called under the adapter's seeding lock, so any ompl::RNG it creates is
  /// seeded from the run's seed.
  MakeFn make;
  /// Roadmap planners: grows the roadmap until the condition holds (or the planner gives up).
  std::function<void(ompl::base::Planner&, const ompl::base::PlannerTerminationCondition&)> grow;
  /// Roadmap planners: the number of milestones.
  std::function<std::size_t(const ompl::base::Planner&)> milestones;
};

/// Every planner, alphabetically by name.
const std::vector<PlannerSpec>& catalog();
/// The planner called `name`, or nullptr.
const PlannerSpec* findSpec(const std::string& name);

}  // namespace rbso::ompl_detail
