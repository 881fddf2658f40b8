#include "rbso/planning/builtin_planners.hpp"

#include "rbso/core/planner.hpp"
#include "rbso/planning/bug_planner.hpp"
#include "rbso/planning/geodesic_planner.hpp"
#include "rbso/planning/ompl_planner.hpp"

#include <memory>
#include <mutex>
#include <string>

namespace rbso {

void registerBuiltinPlanners() {
  static std::once_flag once;
  std::call_once(once, [] {
    PlannerRegistry& registry = plannerRegistry();
    registry.add(
        "bug", [](const PlannerContext& c) { return std::make_unique<BugPlanner>(c); },
        "Bug family, reactive; Bug2 unless planner.variant says bug0 | bug1 | tangent");
    registry.add(
        "geodesic", [](const PlannerContext& c) { return std::make_unique<GeodesicPlanner>(c); },
        "exact shortest paths among the inflated obstacles (visibility graph + Dijkstra)");
    const struct {
      const char* name;
      const char* summary;
    } fixed[] = {
        {"bug0", "Bug0: leave the boundary as soon as the goal direction is free (incomplete)"},
        {"bug1", "Bug1 (Lumelsky & Stepanov 1987): full loop, leave at the closest point"},
        {"bug2", "Bug2 (Lumelsky & Stepanov 1987): follow the m-line"},
        {"tangent", "TangentBug (Kamon, Rivlin & Rimon 1998) with a finite range sensor"},
    };
    for (const auto& f : fixed) {
      const std::string variant = f.name;
      registry.add(
          variant, [variant](const PlannerContext& c) { return std::make_unique<BugPlanner>(c, variant); },
          f.summary);
    }
    // OMPL's geometric planners (ompl_planner.hpp), each under its lowercase name.
    for (const std::string& name : omplPlannerNames()) {
      registry.add(
          name, [name](const PlannerContext& c) { return std::make_unique<OmplPlanner>(c, name); },
          "OMPL " + omplPlannerSummary(name));
    }
  });
}

}  // namespace rbso
