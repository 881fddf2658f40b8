#pragma once
/// @file
/// Baseline search strategies to compare RBSO with (issue 16; README "Baselines"), each registered
/// by name. Every goal is clamped into the bounds shrunk by the robot radius and, when not free,
/// moved to the nearest free point (GoalGenerator::nearestFreePoint). Strategies keep per-robot
/// state by robot index (SwarmView::robots), so failed robots (faults) drop out cleanly.
///
/// - pso: robotic particle swarm optimisation for target search (Kennedy & Eberhart 1995, with the
///   constriction coefficients of Clerc & Kennedy 2002; used for swarm robotic search by e.g. Doctor,
///   Venayagamoorthy & Gudise 2004). Per robot i and axis: v <- w v + c1 r1 (pbest_i - x_i) +
///   c2 r2 (nbest_i - x_i), r1, r2 uniform in [0, 1) drawn in that order, v clamped to the distance
///   a robot drives in one iteration (its length, keeping the direction); the goal is x_i + v.
///   nbest: the best pbest of all robots (`topology: global`) or of i and its two neighbours in
///   robot order (`ring`). Initial velocities uniform in the clamp's square.
/// - gso: glowworm swarm optimisation (Krishnanand & Ghose, "Glowworm swarm optimization for
///   simultaneous capture of multiple local optima", Swarm Intelligence 3, 2009). Luciferin
///   l_i <- (1 - rho) l_i + gamma J(x_i) with J the latest reading; neighbours j with
///   |x_j - x_i| < r_d^i and l_i < l_j; move `step` towards neighbour j with probability
///   (l_j - l_i) / sum_k (l_k - l_i) (one uniform draw); r_d^i <- min(r_s, max(0, r_d^i + beta
///   (n_t - |N_i|))). With no brighter neighbour the paper's glowworm stays; `explore: true` (the
///   default) moves it `step` in a uniform direction instead, since the targets' signal is zero
///   beyond their influence radius and a swarm of equal glowworms would never move.
/// - levy: Levy walk, one flight per iteration (the strategy's decision period): heading uniform in
///   [0, 2 pi), length l_min u^(-1 / (mu - 1)) (a Pareto law with density ~ l^-mu, u uniform in
///   (0, 1]), capped at the distance of one iteration.
/// - sweep: coverage: the bounds cut into one vertical strip per robot (equal widths, in robot
///   order), each swept in boustrophedon lanes at most 2 epsilon apart (epsilon the capture
///   distance; the fewest that cover the strip, evenly spread), lane ends as waypoints, round and
///   round. Goals are the robots' own (assigned: no
///   allocation). A waypoint is done when its robot is within epsilon / 2 of it, or made no
///   progress towards it over an iteration (e.g. blocked).
#include "rbso/core/strategy.hpp"
#include "rbso/strategy/generation.hpp"

#include <map>
#include <string>
#include <vector>

namespace rbso {

/// A goal made valid: clamped into the bounds shrunk by the robot radius and, when not free, moved
/// to the nearest free point.
class FreeGoal {
 public:
  FreeGoal(const CollisionChecker& collision, double radius, std::string strategy);
  /// @throws Error when the map has no free point for the radius.
  Vec2 operator()(const Vec2& p) const;
  const CollisionChecker& collision() const { return *collision_; }

 private:
  const CollisionChecker* collision_;
  double radius_;
  GoalGenerator generator_;
  std::string strategy_;
};

struct PsoParams {
  double inertia = 0.7298;     ///< w, [0, 1]
  double cognitive = 1.49618;  ///< c1, >= 0
  double social = 1.49618;     ///< c2, >= 0
  double maxStep = 0.0;        ///< velocity clamp, units; 0: the distance of one iteration
  std::string topology = "global";
};

class PsoStrategy : public Strategy {
 public:
  explicit PsoStrategy(const StrategyContext& context);
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  std::vector<ParamInfo> params() const override;
  void reset() override;

 private:
  PsoParams params_;
  double clamp_;
  FreeGoal free_;
  std::map<int, Vec2> velocity_;  // by robot
};

struct GsoParams {
  double rho = 0.4;          ///< luciferin decay, [0, 1]
  double gamma = 0.6;        ///< luciferin enhancement, >= 0
  double beta = 0.08;        ///< decision-range gain, >= 0
  int desired = 5;           ///< n_t, neighbours wanted, >= 1
  double luciferin = 5.0;    ///< l_0, initial luciferin
  double sensorRange = 0.0;  ///< r_s, units; 0: the distance of one iteration
  double step = 0.0;         ///< move length, units; 0: half the distance of one iteration
  bool explore = true;
};

class GsoStrategy : public Strategy {
 public:
  explicit GsoStrategy(const StrategyContext& context);
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  std::vector<ParamInfo> params() const override;
  void reset() override;

 private:
  GsoParams params_;
  double range_, step_;
  FreeGoal free_;
  std::map<int, double> luciferin_, decisionRange_;  // by robot
};

struct LevyParams {
  double exponent = 2.0;  ///< mu, in (1, 3]
  double minStep = 0.0;   ///< l_min, units; 0: a tenth of the distance of one iteration
  double maxStep = 0.0;   ///< cap, units; 0: the distance of one iteration
};

class LevyStrategy : public Strategy {
 public:
  explicit LevyStrategy(const StrategyContext& context);
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  std::vector<ParamInfo> params() const override;

 private:
  LevyParams params_;
  double minStep_, maxStep_;
  FreeGoal free_;
};

struct SweepParams {
  double spacing = 0.0;  ///< lane spacing, units; 0: twice the capture distance
};

class SweepStrategy : public Strategy {
 public:
  explicit SweepStrategy(const StrategyContext& context);
  StrategyDecision decide(const SwarmView& view, Rng& rng) override;
  std::vector<ParamInfo> params() const override;
  void reset() override;

 private:
  struct Lanes {
    std::vector<Vec2> waypoints;  // repaired (free) lane ends, in sweep order
    std::size_t next = 0;
    double lastDistance = -1.0;  // to the current waypoint at the previous decision
  };
  Lanes lanesFor(int strip, int strips) const;

  SweepParams params_;
  double spacing_, doneWithin_, radius_;
  FreeGoal free_;
  int swarmSize_ = -1;          // robots the strips were cut for (the first decision's)
  std::map<int, Lanes> lanes_;  // by robot
};

}  // namespace rbso
