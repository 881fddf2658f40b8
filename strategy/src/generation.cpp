// BSO new-position generation (docs/algorithm.md §5).

#include "rbso/strategy/generation.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rbso {
namespace {

/// The group holding position t when the groups' members are laid end to end, skipping `skip`.
int groupAt(const std::vector<std::vector<int>>& groups, std::uint64_t t, int skip) {
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    if (g == skip) continue;
    if (t < groups[g].size()) return g;
    t -= groups[g].size();
  }
  return -1;  // unreachable for t < the members counted
}

}  // namespace

double stepFactor(int iteration, int budget, double slope) {
  const double x = (0.5 * budget - iteration) / slope;
  return 1.0 / (1.0 + std::exp(-x));
}

GoalGenerator::GoalGenerator(const CollisionChecker& collision, double robotRadius, GenerationParams params)
    : collision_(&collision), radius_(robotRadius), params_(params) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw Error(std::string("GoalGenerator: ") + what);
  };
  require(std::isfinite(robotRadius) && robotRadius >= 0.0, "robot radius must be finite and >= 0");
  require(params.pOne >= 0.0 && params.pOne <= 1.0, "p_one must be in [0, 1]");
  require(params.pCenter >= 0.0 && params.pCenter <= 1.0, "p_center must be in [0, 1]");
  require(std::isfinite(params.stepScale) && params.stepScale >= 0.0, "step_scale must be finite and >= 0");
  require(std::isfinite(params.slope) && params.slope > 0.0, "slope must be finite and > 0");
  require(params.redraws >= 0, "redraws must be >= 0");
}

Vec2 GoalGenerator::clamp(const Vec2& p) const {
  const Rect& b = collision_->world().bounds;
  Vec2 out;
  for (int a = 0; a < 2; ++a) {
    const double lo = b.min[a] + radius_, hi = b.max[a] - radius_;
    out[a] = lo <= hi ? std::clamp(p[a], lo, hi) : 0.5 * (b.min[a] + b.max[a]);
  }
  return out;
}

Vec2 GoalGenerator::intoBounds(const Vec2& p) const {
  Vec2 out = clamp(p);  // also the answer on an axis with no room to reflect in
  if (params_.boundary == BoundaryRule::Clamp) return out;
  const Rect& b = collision_->world().bounds;
  for (int a = 0; a < 2; ++a) {
    const double lo = b.min[a] + radius_, hi = b.max[a] - radius_, w = hi - lo;
    if (!(w > 0.0)) continue;
    double f = std::fmod(p[a] - lo, 2.0 * w);  // in (-2w, 2w)
    if (f < 0.0) f += 2.0 * w;
    out[a] = std::clamp(lo + (f <= w ? f : 2.0 * w - f), lo, hi);  // the clamp only absorbs rounding
  }
  return out;
}

std::optional<Vec2> GoalGenerator::nearestFreePoint(const Vec2& p) const {
  if (collision_->discFree(p, radius_)) return p;
  const Rect& b = collision_->world().bounds;
  const Vec2 lo = b.min + Vec2::Constant(radius_), hi = b.max - Vec2::Constant(radius_);
  if (lo.x() > hi.x() || lo.y() > hi.y()) return std::nullopt;
  const double h = radius_ > 0.0 ? radius_ / 4.0 : std::max(b.width(), b.height()) / 4000.0;
  double reach = 0.0;  // distance to the farthest corner of the shrunk bounds
  for (const Vec2& c : {lo, hi, Vec2(lo.x(), hi.y()), Vec2(hi.x(), lo.y())})
    reach = std::max(reach, (c - p).norm());
  const long rings = static_cast<long>(std::ceil(reach / h));
  constexpr double kTwoPi = 6.283185307179586;
  for (long m = 1; m <= rings; ++m) {
    const double ringRadius = static_cast<double>(m) * h;
    const long count = static_cast<long>(std::ceil(kTwoPi * static_cast<double>(m)));
    for (long t = 0; t < count; ++t) {
      const double angle = kTwoPi * static_cast<double>(t) / static_cast<double>(count);
      const Vec2 q = p + ringRadius * Vec2(std::cos(angle), std::sin(angle));
      if (q.x() < lo.x() || q.x() > hi.x() || q.y() < lo.y() || q.y() > hi.y()) continue;
      if (collision_->discFree(q, radius_)) return q;
    }
  }
  return std::nullopt;
}

GoalDraw GoalGenerator::draw(const std::vector<std::vector<int>>& groups, const std::vector<int>& centers,
                             const std::vector<Vec2>& points, int iteration, int budget, Rng& rng) const {
  if (groups.empty()) throw Error("GoalGenerator::draw: no groups");
  if (centers.size() != groups.size()) throw Error("GoalGenerator::draw: one centre per group expected");
  std::uint64_t total = 0;
  for (const std::vector<int>& g : groups) {
    if (g.empty()) throw Error("GoalGenerator::draw: empty group");
    for (int i : g) {
      if (i < 0 || i >= static_cast<int>(points.size())) {
        throw Error("GoalGenerator::draw: robot " + std::to_string(i) + " has no point");
      }
    }
    total += g.size();
  }
  for (int c : centers) {
    if (c < 0 || c >= static_cast<int>(points.size())) {
      throw Error("GoalGenerator::draw: centre " + std::to_string(c) + " has no point");
    }
  }

  GoalDraw out;
  const bool one = rng.uniform() < params_.pOne || groups.size() < 2;
  out.firstGroup = groupAt(groups, rng.index(total), -1);
  if (!one)
    out.secondGroup = groupAt(groups, rng.index(total - groups[out.firstGroup].size()), out.firstGroup);
  const bool center = rng.uniform() < params_.pCenter;
  auto pick = [&](int g) { return center ? centers[g] : groups[g][rng.index(groups[g].size())]; };
  out.firstRobot = pick(out.firstGroup);
  if (one) {
    out.kind = center ? BaseKind::OneCenter : BaseKind::OneMember;
    out.base = points[out.firstRobot];
  } else {
    out.kind = center ? BaseKind::TwoCenters : BaseKind::TwoMembers;
    out.secondRobot = pick(out.secondGroup);
    out.weight = rng.uniform();
    out.base = out.weight * points[out.firstRobot] + (1.0 - out.weight) * points[out.secondRobot];
  }

  const double factor = stepFactor(iteration, budget, params_.slope);
  for (int attempt = 0;; ++attempt) {
    out.xi = factor * rng.uniform();
    const double nx = rng.normal();
    const double ny = rng.normal();
    out.step = out.xi * params_.stepScale * Vec2(nx, ny);
    out.goal = intoBounds(out.base + out.step);
    out.redraws = attempt;
    if (collision_->discFree(out.goal, radius_)) return out;
    if (attempt >= params_.redraws) break;
  }
  const std::optional<Vec2> repaired = nearestFreePoint(out.goal);
  if (!repaired) {
    throw Error("GoalGenerator::draw: no free point for a robot of radius " + std::to_string(radius_) +
                " in the map");
  }
  out.goal = *repaired;
  out.repaired = true;
  return out;
}

}  // namespace rbso
