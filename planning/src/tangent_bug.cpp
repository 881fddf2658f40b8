#include "bug_run.hpp"

#include <cmath>
#include <utility>

namespace rbso::planning_detail {

// ---- TangentBug ----

// Candidates for the endpoints O_i of the boundary seen from x within the sensor range: boundary
// vertices past which the line of sight from x continues into free space (the silhouette), and the
// points where the boundary crosses the sensor's circle. The caller tests them for visibility.
std::vector<BugRun::Endpoint> BugRun::endpoints(const Vec2& x) const {
  const double range = params_.sensorRange;
  std::vector<Endpoint> out;
  for (const auto& [ring, index] : space_.edgesNear(x, range)) {
    const auto [p, q] = space_.edge(ring, index);
    const double dp = (p - x).norm();
    if (dp <= range && dp > tol_) {
      BoundaryPoint v;
      v.ring = ring;
      v.edge = index;
      v.u = 0.0;
      v.point = p;
      if (!space_.entersObstacle(v, p - x)) out.push_back({p, false});
    }
    // |p + t e - x| = range
    const Vec2 e = q - p, f = p - x;
    const double a = e.squaredNorm(), b = 2.0 * f.dot(e), c = f.squaredNorm() - range * range;
    const double disc = b * b - 4.0 * a * c;
    if (a == 0.0 || disc < 0.0) continue;
    const double sq = std::sqrt(disc);
    for (double t : {(-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)}) {
      if (t >= 0.0 && t <= 1.0) out.push_back({p + t * e, true});
    }
  }
  return out;
}

// d_reach at y: the distance to the goal of the closest point of ring `ring` visible from y within
// the sensor range, or of the point sensor_range ahead towards the goal when that way is free.
double BugRun::reach(const Vec2& y, int ring, Vec2& point) const {
  const double range = params_.sensorRange;
  double best = kInf;
  const double d = (target_ - y).norm();
  if (d > 0.0) {
    const double ahead = std::min(range, d);
    const Vec2 t = y + (ahead / d) * (target_ - y);
    if (space_.segmentFree(y, t)) {
      best = d - ahead;
      point = t;
    }
  }
  // The closest point to the goal of each edge part within range, tested for visibility in order.
  std::vector<std::pair<double, Vec2>> candidates;
  for (const auto& [rg, index] : space_.edgesNear(y, range)) {
    if (rg != ring) continue;
    const auto [p, q] = space_.edge(rg, index);
    // The part of the edge inside the sensor's disc: t in [t0, t1].
    const Vec2 e = q - p, f = p - y;
    const double a = e.squaredNorm(), b = 2.0 * f.dot(e), c = f.squaredNorm() - range * range;
    const double disc = b * b - 4.0 * a * c;
    if (a == 0.0 || disc < 0.0) continue;
    const double sq = std::sqrt(disc);
    const double t0 = std::max(0.0, (-b - sq) / (2.0 * a)), t1 = std::min(1.0, (-b + sq) / (2.0 * a));
    if (t0 > t1) continue;
    const Vec2 cp = p + std::clamp((target_ - p).dot(e) / a, t0, t1) * e;
    const double dc = (cp - target_).norm();
    if (dc < best - tol_) candidates.emplace_back(dc, cp);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& l, const auto& r) { return l.first < r.first; });
  for (const auto& [dc, cp] : candidates) {
    if (space_.segmentFree(y, cp)) {
      best = dc;
      point = cp;
      break;
    }
  }
  return best;
}

PlanStatus BugRun::runTangent() {
  const double range = params_.sensorRange;
  double hPrev = kInf;      // heuristic distance of the last motion towards an endpoint
  Vec2 lastMove(0.0, 0.0);  // zero: none yet
  for (long steps = 0;; ++steps) {
    const Vec2 x = path_.back();
    if (const auto status = arrivedOrStopped(x)) return *status;
    const double d = (target_ - x).norm();
    if (capped() || steps > 4L * params_.maxPathPoints) {
      cutAtClosest();
      return PlanStatus::ApproximateSolution;
    }
    const std::optional<BoundaryHit> hit = space_.firstEntry(x, target_);
    if (!hit) {
      append(target_);
      return finish();
    }
    const double blockedAt = hit->t * d;
    if (blockedAt - range > 10.0 * tol_) {  // the blocking boundary is beyond the sensor: drive to its edge
      append(x + ((blockedAt - range) / d) * (target_ - x));
      lastMove = target_ - x;
      hPrev = kInf;
      continue;
    }
    // Blocked within range: the best endpoint of the visible boundary. Candidates are tested for
    // visibility in order of the heuristic, so only the winner and those before it cost a query.
    std::vector<Endpoint> ends = endpoints(x);
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      order.emplace_back((ends[i].point - x).norm() + (ends[i].point - target_).norm(), i);
    }
    std::sort(order.begin(), order.end());
    const Endpoint* best = nullptr;
    double bestH = kInf;
    for (const auto& [h, i] : order) {
      if (space_.segmentFree(x, ends[i].point)) {
        best = &ends[i];
        bestH = h;
        break;
      }
    }
    if (best && (best->point - target_).norm() < d - tol_ && bestH <= hPrev + tol_) {
      const Vec2 to = best->point - x;
      const double step = best->onCircle ? std::min(to.norm(), 0.5 * range) : to.norm();
      append(x + (step / to.norm()) * to);
      lastMove = to;
      hPrev = bestH - step;
      continue;
    }
    // A local minimum of the heuristic: drive to the blocking boundary and follow it.
    append(hit->where.point);
    const BoundaryPoint h = space_.snap(hit->where);
    if (++hits_ > params_.maxHits) {
      cutAtClosest();
      return PlanStatus::ApproximateSolution;
    }
    if (revisited(h)) {
      cutAtClosest();
      return PlanStatus::Trapped;
    }
    const Vec2 preferred = best ? Vec2(best->point - x) : lastMove;
    const int dir = chooseDirection(h, preferred.norm() > 0.0 ? &preferred : nullptr);
    if (const auto status = conclude(followTangent(h, dir))) return *status;
    hPrev = kInf;
    lastMove.setZero();
  }
}

// TangentBug's boundary following from `hit` in direction `dir`. On Leave the path ends at the
// point realising d_reach; on Reached at the goal (or at target_).
BugRun::Outcome BugRun::followTangent(const BoundaryPoint& hit, int dir) {
  const double range = params_.sensorRange;
  const double spacing = 0.25 * range;  // sensing points along long edges
  Walker w = walkerAt(hit, dir);
  const double perimeter = space_.perimeter(w.ring);
  double travelled = 0.0;
  Vec2 point;
  double followed = std::min((hit.point - target_).norm(), reach(hit.point, w.ring, point));
  double sinceSense = 0.0;

  // Senses at y (on the boundary): true when the robot leaves there (the path then ends at the
  // leave point, or at the goal when `reached` is set).
  bool reached = false;
  auto senseAt = [&](const Vec2& y) {
    sinceSense = 0.0;
    if (wayToGoalOpen(y)) {
      append(y);
      append(goal_);
      reached = true;
      return true;
    }
    const double dReach = reach(y, w.ring, point);
    if (dReach < followed - tol_) {
      append(y);
      append(point);
      return true;
    }
    followed = std::min(followed, dReach);
    return false;
  };

  for (;;) {
    if (stopNow()) return Outcome::Stopped;
    if (capped()) return Outcome::Capped;
    const Vec2 p0 = position(w);
    const Vec2 p1 = pieceEnd(w);
    const double len = (p1 - p0).norm();
    if (travelled > 0.0 && senseAt(p0)) return reached ? Outcome::Reached : Outcome::Leave;

    double eventS = kInf;
    bool loop = false;
    const double remaining = perimeter - travelled;
    if (remaining <= len + tol_) {
      eventS = std::max(remaining, 0.0);
      loop = true;
    }
    const double gs = closestParam(p0, p1, target_) * len;
    bool goal = false;
    if (gs < eventS && (p0 + (len > 0.0 ? gs / len : 0.0) * (p1 - p0) - target_).norm() <= goalTol_) {
      eventS = gs;
      goal = true;
      loop = false;
    }
    // Sensing points inside the piece, every `spacing` of travel.
    for (double s = spacing - sinceSense; s < std::min(eventS, len); s += spacing) {
      const Vec2 y = p0 + (s / len) * (p1 - p0);
      followed = std::min(followed, (p0 + closestParam(p0, y, target_) * (y - p0) - target_).norm());
      if (senseAt(y)) return reached ? Outcome::Reached : Outcome::Leave;
    }
    const double walk = std::min(eventS, len);
    const Vec2 end = p0 + (len > 0.0 ? walk / len : 0.0) * (p1 - p0);
    followed = std::min(followed, (p0 + closestParam(p0, end, target_) * (end - p0) - target_).norm());
    if (goal) {
      append(end);
      return Outcome::Reached;
    }
    if (loop) {
      append(hit.point);
      return Outcome::Trapped;
    }
    append(p1);
    travelled += len;
    sinceSense += len;
    advance(w);
  }
}

}  // namespace rbso::planning_detail
