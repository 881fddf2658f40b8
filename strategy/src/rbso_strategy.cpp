// The RBSO strategy: grouping, centres and BSO generation behind the Strategy interface.

#include "rbso/strategy/rbso_strategy.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>

namespace rbso {
namespace {

const CollisionChecker& requireCollision(const StrategyContext& context) {
  if (context.collision == nullptr) throw Error("rbso strategy: the context has no collision checker");
  return *context.collision;
}

RbsoParams bindEntries(const ParamEntries& entries) {
  RbsoParams params;
  rbsoParamSet(params).bind(entries);
  return params;
}

/// Re-checks a params struct with the binder's own range checks (values round-trip exactly).
RbsoParams validated(const RbsoParams& params) {
  RbsoParams copy = params;
  ParamEntries entries;
  for (const ParamInfo& info : rbsoParamSet(copy).describe()) {
    entries.push_back({info.key, info.value, {"RbsoParams", 0}});
  }
  return bindEntries(entries);
}

GenerationParams generationParams(const RbsoParams& p, const World& world) {
  GenerationParams g;
  g.pOne = p.pOne;
  g.pCenter = p.pCenter;
  g.stepScale = p.stepScale > 0.0
                    ? p.stepScale
                    : kDefaultStepScaleFactor * std::max(world.bounds.width(), world.bounds.height());
  g.slope = p.slope;
  g.redraws = p.redraws;
  g.boundary = p.boundary == "reflect" ? BoundaryRule::Reflect : BoundaryRule::Clamp;
  return g;
}

}  // namespace

ParamSet rbsoParamSet(RbsoParams& p) {
  ParamSet set("strategy");
  set.add("p_one", p.pOne, Interval::unit(), "probability of a one-group base (BSO p_one), [0, 1]")
      .add("p_center", p.pCenter, Interval::unit(),
           "probability of group centres rather than random members as base, [0, 1]")
      .add("max_groups", p.maxGroups, Interval::nonNegative(),
           "m_g, the largest number of groups, >= 0; 0 = N/4 (paper), at least 2")
      .add("group_distance", p.groupDistance, Interval::nonNegative(),
           "m_d, distance threshold of the grouping stop rule, units, >= 0")
      .add("grouping", p.grouping, {"diana", "farthest_pair"},
           "grouping method: DIANA (default) or the paper's Alg. 2 farthest-pair split")
      .add("stop_rule", p.stopRule, {"between", "within"},
           "between: stop when the newest split's mean between-group distance exceeds m_d; "
           "within: split only groups whose mean internal distance exceeds m_d")
      .add("step_scale", p.stepScale, Interval::nonNegative(),
           "noise standard deviation at xi = 1, units, >= 0; 0 = 0.7 x the larger map side; "
           "larger explores more")
      .add("slope", p.slope, Interval::positive(),
           "slope of the logsig step-size schedule, iterations, > 0; larger decays more gently")
      .add("redraws", p.redraws, Interval::nonNegative(),
           "noise redraws for a goal in an obstacle, >= 0, before moving it to the nearest free point")
      .add("boundary", p.boundary, {"clamp", "reflect"},
           "a generated goal beyond the bounds: clamp onto the edge (paper) or reflect back inside");
  return set;
}

RbsoStrategy::RbsoStrategy(const StrategyContext& context)
    : RbsoStrategy(requireCollision(context), context.robotRadius, bindEntries(context.params)) {}

RbsoStrategy::RbsoStrategy(const CollisionChecker& collision, double robotRadius, const RbsoParams& params)
    : params_(validated(params)),
      generator_(collision, robotRadius, generationParams(params_, collision.world())) {}

Grouping RbsoStrategy::group(const std::vector<Vec2>& points) const {
  GroupingParams gp;
  const int n = static_cast<int>(points.size());
  gp.maxGroups = params_.maxGroups > 0 ? params_.maxGroups : std::max(2, n / 4);
  gp.groupDistance = params_.groupDistance;
  gp.rule = params_.stopRule == "within" ? StopRule::Within : StopRule::Between;
  return params_.grouping == "farthest_pair" ? groupFarthestPair(points, gp) : groupDiana(points, gp);
}

RbsoDecision RbsoStrategy::decideWithDetails(const SwarmView& view, Rng& rng) const {
  const std::vector<Vec2>& points = view.pbestPositions;
  if (view.pbestFitness.size() != points.size()) {
    throw Error("rbso strategy: pbestFitness and pbestPositions differ in size");
  }
  RbsoDecision out;
  out.grouping = group(points);
  out.decision.groups = out.grouping.groups;
  if (points.empty()) return out;
  out.decision.centers = groupCenters(out.decision.groups, view.pbestFitness, rng);
  out.draws.reserve(points.size());
  out.decision.goals.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.draws.push_back(generator_.draw(out.decision.groups, out.decision.centers, points, view.iteration,
                                        view.iterationBudget, rng));
    out.decision.goals.push_back(out.draws.back().goal);
  }
  return out;
}

StrategyDecision RbsoStrategy::decide(const SwarmView& view, Rng& rng) {
  return decideWithDetails(view, rng).decision;
}

std::vector<ParamInfo> RbsoStrategy::params() const {
  RbsoParams copy = params_;
  return rbsoParamSet(copy).describe();
}

}  // namespace rbso
