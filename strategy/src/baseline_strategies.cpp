// The baseline strategies: pso, gso, levy, sweep (equations in baseline_strategies.hpp).

#include "rbso/strategy/baseline_strategies.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace rbso {
namespace {

const CollisionChecker& requireCollision(const StrategyContext& context, const char* name) {
  if (context.collision == nullptr)
    throw Error(std::string(name) + " strategy: the context has no collision checker");
  return *context.collision;
}

Interval positiveOrZero() { return Interval::nonNegative(); }

ParamSet psoParamSet(PsoParams& p) {
  ParamSet set("strategy");
  set.add("inertia", p.inertia, Interval::unit(), "w: weight of the previous velocity, [0, 1]")
      .add("cognitive", p.cognitive, positiveOrZero(), "c1: pull towards the robot's own best reading, >= 0")
      .add("social", p.social, positiveOrZero(), "c2: pull towards the neighbourhood's best reading, >= 0")
      .add("max_step", p.maxStep, positiveOrZero(),
           "velocity clamp, units per iteration, >= 0; 0 = the distance a robot drives in one iteration")
      .add("topology", p.topology, {"global", "ring"},
           "neighbourhood: global (every robot) or ring (the robot and its two neighbours by index)");
  return set;
}

ParamSet gsoParamSet(GsoParams& p) {
  ParamSet set("strategy");
  set.add("rho", p.rho, Interval::unit(), "luciferin decay per iteration, [0, 1]")
      .add("gamma", p.gamma, positiveOrZero(), "luciferin gain per unit of reading, >= 0")
      .add("beta", p.beta, positiveOrZero(), "decision-range gain per missing neighbour, units, >= 0")
      .add("desired", p.desired, Interval::closed(1, 1e6), "n_t: neighbours wanted, >= 1")
      .add("luciferin", p.luciferin, positiveOrZero(), "l_0: initial luciferin, >= 0")
      .add("sensor_range", p.sensorRange, positiveOrZero(),
           "r_s: largest decision range, units, >= 0; 0 = the distance a robot drives in one iteration")
      .add("step", p.step, positiveOrZero(),
           "move length per iteration, units, >= 0; 0 = half the distance of one iteration")
      .add("explore", p.explore,
           "move a random step when no brighter neighbour is in range (the paper stays)");
  return set;
}

ParamSet levyParamSet(LevyParams& p) {
  ParamSet set("strategy");
  set.add("exponent", p.exponent, Interval{1.0, 3.0, true, false},
          "mu: step lengths have density ~ l^-mu, in (1, 3]; 2 is the optimal search of Viswanathan et al.")
      .add("min_step", p.minStep, positiveOrZero(),
           "l_min, units, >= 0; 0 = a tenth of the distance of one iteration (one flight per iteration)")
      .add("max_step", p.maxStep, positiveOrZero(), "cap, units, >= 0; 0 = the distance of one iteration");
  return set;
}

ParamSet sweepParamSet(SweepParams& p) {
  ParamSet set("strategy");
  set.add("spacing", p.spacing, positiveOrZero(),
          "lane spacing, units, >= 0; 0 = twice the capture distance");
  return set;
}

template <class P>
std::vector<ParamInfo> describe(ParamSet (*make)(P&), P copy) {
  return make(copy).describe();
}

}  // namespace

// ---- pso ------------------------------------------------------------------------------------------

FreeGoal::FreeGoal(const CollisionChecker& collision, double radius, std::string strategy)
    : collision_(&collision),
      radius_(radius),
      generator_(collision, radius, GenerationParams{}),
      strategy_(std::move(strategy)) {}

Vec2 FreeGoal::operator()(const Vec2& p) const {
  const Vec2 clamped = generator_.clamp(p);
  if (collision_->discFree(clamped, radius_)) return clamped;
  const auto repaired = generator_.nearestFreePoint(clamped);
  if (!repaired) throw Error(strategy_ + " strategy: no free point for the robot radius in the map");
  return *repaired;
}

PsoStrategy::PsoStrategy(const StrategyContext& context)
    : free_(requireCollision(context, "pso"), context.robotRadius, "pso") {
  psoParamSet(params_).bind(context.params);
  clamp_ = params_.maxStep > 0.0 ? params_.maxStep : context.reachPerIteration;
}

void PsoStrategy::reset() { velocity_.clear(); }

StrategyDecision PsoStrategy::decide(const SwarmView& view, Rng& rng) {
  const std::size_t n = view.positions.size();
  StrategyDecision out;
  out.assigned = true;  // a particle moves to its own next position
  // The neighbourhood best of each row (pbest by fitness; ties: the lower row).
  auto best = [&](std::size_t lo, std::size_t hi) {  // rows [lo, hi] cyclically for ring
    std::size_t b = lo % n;
    for (std::size_t k = lo; k <= hi; ++k) {
      const std::size_t j = k % n;
      if (view.pbestFitness[j] > view.pbestFitness[b]) b = j;
    }
    return b;
  };
  const std::size_t global = n > 0 ? best(0, n - 1) : 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int robot = view.robots.empty() ? static_cast<int>(i) : view.robots[i];
    auto it = velocity_.find(robot);
    if (it == velocity_.end()) {
      const double vx = rng.uniform(-clamp_, clamp_), vy = rng.uniform(-clamp_, clamp_);
      it = velocity_.emplace(robot, Vec2(vx, vy)).first;
    }
    const std::size_t nb = params_.topology == "ring" ? best(i + n - 1, i + n + 1) : global;
    const Vec2& x = view.positions[i];
    Vec2 v = it->second;
    for (int a = 0; a < 2; ++a) {
      const double r1 = rng.uniform(), r2 = rng.uniform();
      v[a] = params_.inertia * v[a] + params_.cognitive * r1 * (view.pbestPositions[i][a] - x[a]) +
             params_.social * r2 * (view.pbestPositions[nb][a] - x[a]);
    }
    if (v.norm() > clamp_) v *= clamp_ / v.norm();
    it->second = v;
    out.goals.push_back(free_(x + v));
  }
  return out;
}

std::vector<ParamInfo> PsoStrategy::params() const { return describe(psoParamSet, params_); }

// ---- gso ------------------------------------------------------------------------------------------

GsoStrategy::GsoStrategy(const StrategyContext& context)
    : free_(requireCollision(context, "gso"), context.robotRadius, "gso") {
  gsoParamSet(params_).bind(context.params);
  range_ = params_.sensorRange > 0.0 ? params_.sensorRange : context.reachPerIteration;
  step_ = params_.step > 0.0 ? params_.step : 0.5 * context.reachPerIteration;
}

void GsoStrategy::reset() {
  luciferin_.clear();
  decisionRange_.clear();
}

StrategyDecision GsoStrategy::decide(const SwarmView& view, Rng& rng) {
  const std::size_t n = view.positions.size();
  std::vector<int> robot(n);
  for (std::size_t i = 0; i < n; ++i) robot[i] = view.robots.empty() ? static_cast<int>(i) : view.robots[i];
  // 1. Luciferin update, every glowworm, from its latest reading.
  std::vector<double> l(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto found = luciferin_.find(robot[i]);
    const double before = found != luciferin_.end() ? found->second : params_.luciferin;
    l[i] = luciferin_[robot[i]] = (1.0 - params_.rho) * before + params_.gamma * view.fitness[i];
    decisionRange_.emplace(robot[i], range_);
  }
  // 2. Movement, on the updated luciferin; 3. decision-range update.
  StrategyDecision out;
  out.assigned = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& x = view.positions[i];
    double& rd = decisionRange_[robot[i]];
    std::vector<std::size_t> neighbours;
    double total = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j != i && (view.positions[j] - x).norm() < rd && l[i] < l[j]) {
        neighbours.push_back(j);
        total += l[j] - l[i];
      }
    }
    Vec2 goal = x;
    if (!neighbours.empty()) {
      // Roulette over (l_j - l_i) / total: the first j whose cumulative share exceeds u.
      const double u = rng.uniform() * total;
      std::size_t pick = neighbours.back();
      double cumulative = 0.0;
      for (std::size_t j : neighbours) {
        cumulative += l[j] - l[i];
        if (u < cumulative) {
          pick = j;
          break;
        }
      }
      const Vec2 towards = view.positions[pick] - x;
      const double d = towards.norm();
      goal = d > 0.0 ? Vec2(x + towards * (std::min(step_, d) / d)) : x;
    } else if (params_.explore) {
      const double heading = rng.uniform(0.0, 2.0 * M_PI);
      goal = x + step_ * Vec2(std::cos(heading), std::sin(heading));
    }
    rd = std::min(range_, std::max(0.0, rd + params_.beta *
                                                 (params_.desired - static_cast<double>(neighbours.size()))));
    out.goals.push_back(free_(goal));
  }
  return out;
}

std::vector<ParamInfo> GsoStrategy::params() const { return describe(gsoParamSet, params_); }

// ---- levy -----------------------------------------------------------------------------------------

LevyStrategy::LevyStrategy(const StrategyContext& context)
    : free_(requireCollision(context, "levy"), context.robotRadius, "levy") {
  levyParamSet(params_).bind(context.params);
  minStep_ = params_.minStep > 0.0 ? params_.minStep : 0.1 * context.reachPerIteration;
  maxStep_ = params_.maxStep > 0.0 ? params_.maxStep : context.reachPerIteration;
  if (maxStep_ < minStep_) maxStep_ = minStep_;
}

StrategyDecision LevyStrategy::decide(const SwarmView& view, Rng& rng) {
  StrategyDecision out;
  out.assigned = true;  // each robot walks on from where it is
  for (const Vec2& x : view.positions) {
    const double heading = rng.uniform(0.0, 2.0 * M_PI);
    const double u = 1.0 - rng.uniform();  // (0, 1]
    const double length = std::min(maxStep_, minStep_ * std::pow(u, -1.0 / (params_.exponent - 1.0)));
    out.goals.push_back(free_(x + length * Vec2(std::cos(heading), std::sin(heading))));
  }
  return out;
}

std::vector<ParamInfo> LevyStrategy::params() const { return describe(levyParamSet, params_); }

// ---- sweep ----------------------------------------------------------------------------------------

SweepStrategy::SweepStrategy(const StrategyContext& context)
    : radius_(context.robotRadius), free_(requireCollision(context, "sweep"), context.robotRadius, "sweep") {
  sweepParamSet(params_).bind(context.params);
  spacing_ = params_.spacing > 0.0 ? params_.spacing : 2.0 * context.captureDistance;
  doneWithin_ = 0.5 * context.captureDistance;
}

SweepStrategy::Lanes SweepStrategy::lanesFor(int strip, int strips) const {
  const Rect& b = free_.collision().world().bounds;
  const double width = b.width() / strips;
  const double x0 = b.min.x() + strip * width;
  const double lo = b.min.y() + radius_, hi = b.max.y() - radius_;
  // The fewest lanes at most `spacing` apart that cover the strip: evenly spread, half a gap in
  // from each edge (every point of the strip is within spacing / 2 of a lane).
  const int count = std::max(1, static_cast<int>(std::ceil(width / spacing_ - 1e-9)));
  std::vector<double> xs;
  for (int k = 0; k < count; ++k) xs.push_back(x0 + (k + 0.5) * width / count);
  Lanes lanes;
  bool up = true;
  for (double x : xs) {
    lanes.waypoints.push_back(free_(Vec2(x, up ? lo : hi)));
    lanes.waypoints.push_back(free_(Vec2(x, up ? hi : lo)));
    up = !up;
  }
  return lanes;
}

void SweepStrategy::reset() {
  swarmSize_ = -1;
  lanes_.clear();
}

StrategyDecision SweepStrategy::decide(const SwarmView& view, Rng&) {
  const std::size_t n = view.positions.size();
  if (swarmSize_ < 0) {  // the strips are cut once, for the robots of the first decision
    swarmSize_ = static_cast<int>(n);
    for (std::size_t i = 0; i < n; ++i) {
      lanes_[view.robots.empty() ? static_cast<int>(i) : view.robots[i]] =
          lanesFor(static_cast<int>(i), swarmSize_);
    }
  }
  StrategyDecision out;
  out.assigned = true;
  for (std::size_t i = 0; i < n; ++i) {
    const int robot = view.robots.empty() ? static_cast<int>(i) : view.robots[i];
    Lanes& lanes = lanes_.at(robot);
    const Vec2& x = view.positions[i];
    // Done with the current waypoint: reached, or no progress towards it over the last iteration.
    const double d = (lanes.waypoints[lanes.next] - x).norm();
    if (d <= doneWithin_ || (lanes.lastDistance >= 0.0 && d >= lanes.lastDistance - 1e-9)) {
      lanes.next = (lanes.next + 1) % lanes.waypoints.size();
      lanes.lastDistance = -1.0;
    } else {
      lanes.lastDistance = d;
    }
    if (lanes.lastDistance < 0.0) lanes.lastDistance = (lanes.waypoints[lanes.next] - x).norm();
    out.goals.push_back(lanes.waypoints[lanes.next]);
  }
  return out;
}

std::vector<ParamInfo> SweepStrategy::params() const { return describe(sweepParamSet, params_); }

}  // namespace rbso
