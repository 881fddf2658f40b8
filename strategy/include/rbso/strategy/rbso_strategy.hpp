#pragma once
/// @file
/// The RBSO strategy (paper §3.1-3.2; docs/algorithm.md §4-5): group the pbest positions (DIANA or the
/// farthest-pair split), pick each group's centre by pbest fitness, and generate one goal per robot
/// by BSO's new-individual rule (Y. Shi, "Brain Storm Optimization Algorithm", ICSI 2011).
/// Registered as "rbso" by registerBuiltinStrategies().

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/strategy.hpp"
#include "rbso/strategy/generation.hpp"
#include "rbso/strategy/grouping.hpp"

#include <string>
#include <vector>

namespace rbso {

/// The parameters of the RBSO strategy; YAML / --set keys under `strategy.` in snake_case.
/// Default step_scale as a fraction of the larger map side (see RbsoParams::stepScale).
constexpr double kDefaultStepScaleFactor = 0.7;

struct RbsoParams {
  /// p_one: probability of a one-group base, [0, 1].
  double pOne = 0.4;
  /// p_center: probability of group centres rather than random members as base, [0, 1].
  double pCenter = 0.8;
  /// max_groups: m_g, >= 0; 0 means N / 4 (paper Table 2), at least 2.
  int maxGroups = 0;
  /// group_distance: m_d of the stop rule, units, >= 0; smaller stops the between rule earlier.
  double groupDistance = 250;
  /// grouping: diana | farthest_pair.
  std::string grouping = "diana";
  /// stop_rule: between | within (docs/algorithm.md §4).
  std::string stopRule = "between";
  /// step_scale: noise standard deviation at xi = 1, units, >= 0; 0 means kDefaultStepScaleFactor
  /// times the larger map side. Larger explores more. docs/algorithm.md §5 suggests 0.5; with robot-robot
  /// conflicts and Bug2 paths the paper scenario found all targets in 85 of 100 seeds at 0.5 and
  /// in 99 of 100 at 0.7 (scripts/paper_reproduction.py), so the default is 0.7.
  double stepScale = 0;
  /// slope: the logsig's slope, iterations, > 0; larger decays the step size more gently.
  double slope = 20;
  /// redraws: noise redraws for a goal in an obstacle, >= 0, before the nearest-free-point repair.
  int redraws = 20;
  /// boundary: clamp (the paper: goals beyond the bounds sit on their edge) | reflect (mirrored
  /// back inside; README "Variants beyond the paper" has the evidence).
  std::string boundary = "clamp";
};

/// The ParamSet "strategy" declaring every key of RbsoParams, bound to `params` (which must outlive
/// it): p_one, p_center, max_groups, group_distance, grouping, stop_rule, step_scale, slope, redraws,
/// boundary.
ParamSet rbsoParamSet(RbsoParams& params);

/// A decision with everything behind it, for traces and tests.
struct RbsoDecision {
  StrategyDecision decision;    ///< what decide() returns
  Grouping grouping;            ///< the grouping with its split records
  std::vector<GoalDraw> draws;  ///< one per goal, in generation order
};

/// The RBSO strategy. decide() is deterministic given the Rng's state; the object holds no state
/// between iterations, so const calls may run concurrently with distinct Rngs. Not copyable.
/// Cost per decision: the grouping's (see grouping.hpp, O(N^2) to O(N^3)) plus N goal draws.
class RbsoStrategy : public Strategy {
 public:
  /// Binds `context.params` (YAML / --set entries) over the defaults.
  /// @throws ConfigError "<file>:<line>: strategy.<key>: ..." for an unknown key or a bad value.
  /// @throws rbso::Error when context.collision is null or the radius is negative.
  explicit RbsoStrategy(const StrategyContext& context);
  /// From a params struct (embedding code).
  /// @throws ConfigError (location "RbsoParams") when a field is out of range.
  RbsoStrategy(const CollisionChecker& collision, double robotRadius, const RbsoParams& params);
  RbsoStrategy(const RbsoStrategy&) = delete;
  RbsoStrategy& operator=(const RbsoStrategy&) = delete;

  /// Groups, centres and N goals (docs/algorithm.md §4-5). Every goal is inside the bounds and free for the
  /// robot radius. N = 0 gives an empty decision; N = 1 a single group, and every goal a one-group base.
  /// @throws rbso::Error when view.pbestFitness and view.pbestPositions differ in size, or the map
  /// has no free point for the radius.
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  /// decide() with the grouping's split records and every goal's draw; same Rng use as decide().
  RbsoDecision decideWithDetails(const SwarmView& view, Rng& rng) const;
  /// The grouping of `points` with this strategy's method and stop rule, m_g resolved for N points.
  Grouping group(const std::vector<Vec2>& points) const;

  std::vector<ParamInfo> params() const override;
  /// The bound parameters (step_scale as given, 0 included).
  const RbsoParams& settings() const { return params_; }
  /// The generator, with step_scale resolved.
  const GoalGenerator& generator() const { return generator_; }

 private:
  RbsoParams params_;
  GoalGenerator generator_;
};

}  // namespace rbso
