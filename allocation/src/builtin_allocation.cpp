#include "rbso/allocation/builtin_allocation.hpp"

#include "rbso/allocation/cost_models.hpp"
#include "rbso/allocation/geodesic_cost_model.hpp"
#include "rbso/allocation/greedy.hpp"
#include "rbso/allocation/hungarian.hpp"

#include <memory>

namespace rbso {

void registerBuiltinAllocation() {
  AssignerRegistry& assigners = assignerRegistry();
  assigners.add(
      "hungarian", [](const AssignerContext& c) { return std::make_unique<HungarianAssigner>(c); },
      "optimal assignment, shortest augmenting path Hungarian method, O(n^3)");
  assigners.add(
      "greedy", [](const AssignerContext& c) { return std::make_unique<GreedyAssigner>(c); },
      "nearest-first baseline (cheapest free pair first; not optimal)");

  CostModelRegistry& models = costModelRegistry();
  models.add(
      "path_length", [](const CostModelContext& c) { return std::make_unique<PathLengthCostModel>(c); },
      "length of the active planner's path; unreachable pairs get a finite penalty");
  models.add(
      "euclidean", [](const CostModelContext& c) { return std::make_unique<EuclideanCostModel>(c); },
      "straight-line distance, obstacles ignored (the paper's)");
  models.add(
      "geodesic", [](const CostModelContext& c) { return std::make_unique<GeodesicCostModel>(c); },
      "exact shortest-path length among the inflated obstacles (visibility graph); plans nothing");
}

}  // namespace rbso
