#include "bug_run.hpp"

#include "rbso/core/error.hpp"

#include <cmath>
#include <utility>

namespace rbso::planning_detail {

Variant parseVariant(const std::string& name) {
  if (name == "bug0") return Variant::Bug0;
  if (name == "bug1") return Variant::Bug1;
  if (name == "bug2") return Variant::Bug2;
  if (name == "tangent") return Variant::Tangent;
  throw Error("bug planner: unknown variant '" + name + "' (known: bug0, bug1, bug2, tangent)");
}

void BugRun::append(const Vec2& p) {
  if (!path_.empty() && (p - path_.back()).norm() <= tol_) return;
  if (path_.empty()) {
    closestDist_ = (p - goal_).norm();
    closestSegment_ = 0;
    closestPoint_ = p;
  } else {
    const Vec2& a = path_.back();
    const Vec2 c = a + closestParam(a, p, goal_) * (p - a);
    const double d = (c - goal_).norm();
    if (d < closestDist_) {
      closestDist_ = d;
      closestSegment_ = path_.size() - 1;
      closestPoint_ = c;
    }
  }
  path_.push_back(p);
}

bool BugRun::stopNow() {
  if (!stopped_ && ++sinceStopCheck_ >= kStopCheckPeriod) {
    sinceStopCheck_ = 0;
    stopped_ = stop_.expired();
  }
  return stopped_;
}

// The robot is at target_ (within goalTol_): end the path exactly at the goal.
PlanStatus BugRun::finish() {
  const Vec2 x = path_.back();
  if (x == goal_) return PlanStatus::ExactSolution;
  if (path_.size() > 1 && (x - goal_).norm() <= tol_) {
    path_.back() = goal_;
    return PlanStatus::ExactSolution;
  }
  if (checker_.sweptDiscFree(x, goal_, radius_)) {
    path_.push_back(goal_);
    return PlanStatus::ExactSolution;
  }
  cutAtClosest();
  return PlanStatus::ApproximateSolution;
}

void BugRun::cutAtClosest() {
  if (path_.size() < 2) return;
  path_.resize(closestSegment_ + 1);
  if ((closestPoint_ - path_.back()).norm() > tol_) path_.push_back(closestPoint_);
}

bool BugRun::wayToGoalOpen(const Vec2& x) const {
  return (goal_ - x).norm() <= params_.sensorRange && checker_.sweptDiscFree(x, goal_, radius_);
}

BugRun::Walker BugRun::walkerAt(const BoundaryPoint& at, int dir) const {
  const BoundaryPoint p = space_.snap(at);
  Walker w{p.ring, p.edge, p.u, dir};
  if (dir < 0 && w.u == 0.0) {  // at a vertex, walking backwards: on the previous edge's end
    const int n = static_cast<int>(space_.rings()[static_cast<std::size_t>(w.ring)].size());
    w.edge = (w.edge + n - 1) % n;
    w.u = 1.0;
  }
  return w;
}

Vec2 BugRun::position(const Walker& w) const {
  const auto [a, b] = space_.edge(w.ring, w.edge);
  if (w.u == 0.0) return a;
  if (w.u == 1.0) return b;
  return a + w.u * (b - a);
}

Vec2 BugRun::pieceEnd(const Walker& w) const {
  const auto [a, b] = space_.edge(w.ring, w.edge);
  return w.dir > 0 ? b : a;
}

void BugRun::advance(Walker& w) const {
  const int n = static_cast<int>(space_.rings()[static_cast<std::size_t>(w.ring)].size());
  if (w.dir > 0) {
    w.edge = (w.edge + 1) % n;
    w.u = 0.0;
  } else {
    w.edge = (w.edge + n - 1) % n;
    w.u = 1.0;
  }
}

// The walker moved by s (0 <= s <= length of its piece) along its piece.
BugRun::Walker BugRun::moved(const Walker& w, double s) const {
  const auto [a, b] = space_.edge(w.ring, w.edge);
  const double len = (b - a).norm();
  Walker out = w;
  out.u = std::clamp(w.u + w.dir * s / len, 0.0, 1.0);
  return out;
}

BoundaryPoint BugRun::boundaryPoint(const Walker& w) const {
  BoundaryPoint p;
  p.ring = w.ring;
  p.edge = w.edge;
  p.u = w.u;
  p.point = position(w);
  return space_.snap(p);
}

// The following direction at a hit (see the header): +1 left (ring order), -1 right.
int BugRun::chooseDirection(const BoundaryPoint& at, const Vec2* preferred) const {
  if (params_.direction == "left") return 1;
  if (params_.direction == "right") return -1;
  const BoundaryPoint p = space_.snap(at);
  const auto [a, b] = space_.edge(p.ring, p.edge);
  Vec2 forward = b - p.point;
  Vec2 backward = a - p.point;
  if (p.u == 0.0) backward = space_.edge(p.ring, p.edge - 1).first - p.point;
  const Vec2 want = preferred ? *preferred : Vec2(target_ - p.point);
  if (want.norm() == 0.0) return 1;
  const double f = forward.normalized().dot(want.normalized());
  const double r = backward.normalized().dot(want.normalized());
  return r > f + 1e-12 ? -1 : 1;
}

// Records a hit point; true when the robot has hit the same boundary point before (a cycle).
bool BugRun::revisited(const BoundaryPoint& hit) {
  for (const BoundaryPoint& h : hitPoints_) {
    if (h.ring == hit.ring && (h.point - hit.point).norm() <= 10.0 * tol_) return true;
  }
  hitPoints_.push_back(hit);
  return false;
}

PlanStatus BugRun::run() {
  path_.clear();
  append(start_);
  target_ = goal_;
  if ((goal_ - start_).norm() <= goalTol_) return finish();
  if (wayToGoalOpen(start_)) {
    append(goal_);
    return PlanStatus::ExactSolution;
  }
  // A start in the thin band that FreeSpace blocks (free for the disc, see free_space.hpp) joins
  // the boundary first; so does a goal, as the point the algorithm aims at.
  if (space_.blocked(start_)) {
    const Vec2 s = space_.nearestFreePoint(start_);
    if (space_.blocked(s) || !checker_.sweptDiscFree(start_, s, radius_)) {
      return PlanStatus::ApproximateSolution;
    }
    append(s);
  }
  if (space_.blocked(goal_)) target_ = space_.nearestFreePoint(goal_);
  mLineStart_ = path_.back();
  path_.reserve(32);  // a path round obstacles: skips the vector's first regrowths (3% of a query)
  return variant_ == Variant::Tangent ? runTangent() : runBug();
}

std::optional<PlanStatus> BugRun::arrivedOrStopped(const Vec2& x) {
  if ((x - target_).norm() <= goalTol_) return finish();
  if (wayToGoalOpen(x)) {
    append(goal_);
    return PlanStatus::ExactSolution;
  }
  if (stopNow()) {
    cutAtClosest();
    return PlanStatus::Timeout;
  }
  return std::nullopt;
}

// Bug0, Bug1 and Bug2: alternate motion-to-goal along a straight line and boundary following.
PlanStatus BugRun::runBug() {
  for (;;) {
    const Vec2 x = path_.back();
    if (const auto status = arrivedOrStopped(x)) return *status;
    const std::optional<BoundaryHit> hit = space_.firstEntry(x, target_);
    if (!hit) {
      append(target_);
      return finish();
    }
    append(hit->where.point);
    const BoundaryPoint h = space_.snap(hit->where);
    if (++hits_ > params_.maxHits || capped()) {
      cutAtClosest();
      return PlanStatus::ApproximateSolution;
    }
    if (revisited(h)) {
      cutAtClosest();
      return PlanStatus::Trapped;
    }
    if (const auto status = conclude(follow(h, chooseDirection(h, nullptr)))) return *status;
  }
}

// The status a boundary-following phase ends the query with; none for Leave (the path then ends
// at the leave point and motion to the goal resumes).
std::optional<PlanStatus> BugRun::conclude(Outcome outcome) {
  switch (outcome) {
    case Outcome::Leave:
      return std::nullopt;
    case Outcome::Reached:
      return finish();
    case Outcome::Trapped:
      cutAtClosest();
      return PlanStatus::Trapped;
    case Outcome::Stopped:
      cutAtClosest();
      return PlanStatus::Timeout;
    case Outcome::Capped:
      break;
  }
  cutAtClosest();
  return PlanStatus::ApproximateSolution;
}

// Boundary following of Bug0/1/2 from hit point `hit` (the path's last point) in direction `dir`,
// edge by edge. On Leave the path ends at the leave point.
BugRun::Outcome BugRun::follow(const BoundaryPoint& hit, int dir) {
  Walker w = walkerAt(hit, dir);
  const double perimeter = space_.perimeter(w.ring);
  const double hitDist = (hit.point - target_).norm();
  const Vec2 mA = mLineStart_, mB = target_;
  const Vec2 mDir = mB - mA;
  double travelled = 0.0;
  bool first = true;
  // Bug1: the closest boundary point to the goal seen on the loop, and where on the loop it is.
  Walker closest = w;
  double closestDist = hitDist;
  double closestAt = 0.0;

  for (;;) {
    if (stopNow()) return Outcome::Stopped;
    if (capped()) return Outcome::Capped;
    const Vec2 p0 = position(w);
    const Vec2 p1 = pieceEnd(w);
    const double len = (p1 - p0).norm();

    // Bug0: leave at a vertex (not the hit point) when the direction to the goal is free.
    if (variant_ == Variant::Bug0 && !first && !space_.entersObstacle(boundaryPoint(w), target_ - p0)) {
      return Outcome::Leave;
    }
    first = false;

    // The earliest event on this piece, at arc length s from p0.
    double eventS = kInf;
    enum class Event { None, Loop, Goal, MLine } event = Event::None;
    const double remaining = perimeter - travelled;
    if (remaining <= len + tol_) {
      eventS = std::max(remaining, 0.0);
      event = Event::Loop;
    }
    const double gs = closestParam(p0, p1, target_) * len;
    if (gs < eventS && (p0 + (len > 0.0 ? gs / len : 0.0) * (p1 - p0) - target_).norm() <= goalTol_) {
      eventS = gs;
      event = Event::Goal;
    }
    if (variant_ == Variant::Bug2 && len > 0.0) {
      // Crossings of the m-line [mA, mB] closer to the goal than the hit point, with the way to
      // the goal free there.
      const Vec2 e = p1 - p0;
      const double denom = e.x() * mDir.y() - e.y() * mDir.x();
      double candidates[2];
      int count = 0;
      if (std::abs(denom) > 1e-12 * e.norm() * mDir.norm()) {
        const Vec2 w0 = mA - p0;
        const double s = (w0.x() * mDir.y() - w0.y() * mDir.x()) / denom;  // along the piece
        const double t = (w0.x() * e.y() - w0.y() * e.x()) / denom;        // along the m-line
        if (s >= -tol_ / len && s <= 1.0 + tol_ / len && t >= -1e-12 && t <= 1.0 + 1e-12) {
          candidates[count++] = std::clamp(s, 0.0, 1.0) * len;
        }
      } else if (std::abs((p0 - mA).x() * mDir.y() - (p0 - mA).y() * mDir.x()) <= tol_ * mDir.norm()) {
        candidates[count++] = 0.0;  // the piece runs along the m-line: try its ends
        candidates[count++] = len;
      }
      for (int k = 0; k < count; ++k) {
        const double s = candidates[k];
        if (s >= eventS) continue;
        const Vec2 q = p0 + (s / len) * (p1 - p0);
        if ((q - target_).norm() >= hitDist - tol_) continue;
        const BoundaryPoint bq = boundaryPoint(moved(w, s));
        if (space_.entersObstacle(bq, target_ - q)) continue;
        eventS = s;
        event = Event::MLine;
        break;
      }
    }

    const double walk = std::min(eventS, len);
    if (variant_ == Variant::Bug1) {  // the closest point to the goal on the part walked
      const double cs = closestParam(p0, p1, target_) * len;
      const double s = std::min(cs, walk);
      const double d = (p0 + (len > 0.0 ? s / len : 0.0) * (p1 - p0) - target_).norm();
      if (d < closestDist - tol_) {
        closestDist = d;
        closestAt = travelled + s;
        closest = moved(w, s);
      }
    }

    if (event != Event::None) {
      const Walker at = moved(w, eventS);
      append(event == Event::Loop ? hit.point : position(at));
      if (event == Event::Goal) return Outcome::Reached;
      if (event == Event::MLine) return Outcome::Leave;
      // The loop is closed: back at the hit point.
      if (variant_ != Variant::Bug1) return Outcome::Trapped;
      // Bug1: go to the closest point the shorter way round, then leave there if possible.
      const bool forward = closestAt <= perimeter - closestAt;
      double toGo = forward ? closestAt : perimeter - closestAt;
      Walker v = walkerAt(hit, forward ? dir : -dir);
      while (toGo > tol_) {
        if (stopNow()) return Outcome::Stopped;
        if (capped()) return Outcome::Capped;
        const Vec2 a = position(v);
        const double l = (pieceEnd(v) - a).norm();
        if (l >= toGo) break;  // the closest point lies on this piece
        append(pieceEnd(v));
        toGo -= l;
        advance(v);
      }
      const BoundaryPoint q = boundaryPoint(closest);
      append(q.point);
      if ((q.point - target_).norm() <= goalTol_) return Outcome::Reached;
      return space_.entersObstacle(q, target_ - q.point) ? Outcome::Trapped : Outcome::Leave;
    }

    append(p1);
    travelled += len;
    advance(w);
  }
}

}  // namespace rbso::planning_detail
