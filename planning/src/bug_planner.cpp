#include "rbso/planning/bug_planner.hpp"

#include "rbso/core/error.hpp"

#include "rbso/core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace rbso {
namespace {

enum class Variant { Bug0, Bug1, Bug2, Tangent };

Variant parseVariant(const std::string& name) {
  if (name == "bug0") return Variant::Bug0;
  if (name == "bug1") return Variant::Bug1;
  if (name == "bug2") return Variant::Bug2;
  if (name == "tangent") return Variant::Tangent;
  throw Error("bug planner: unknown variant '" + name + "' (known: bug0, bug1, bug2, tangent)");
}

constexpr double kInf = std::numeric_limits<double>::infinity();
// The stop condition is read every this many walked edges or motion steps.
constexpr int kStopCheckPeriod = 32;

// Closest point to g on segment [a, b], as its parameter in [0, 1].
double closestParam(const Vec2& a, const Vec2& b, const Vec2& g) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  if (len2 == 0.0) return 0.0;
  return std::clamp((g - a).dot(e) / len2, 0.0, 1.0);
}

// One query of one variant: the state of the robot and of the path it drives.
class BugRun {
 public:
  BugRun(const CollisionChecker& checker, const FreeSpace& space, const BugParams& params, Variant variant,
         const PlanRequest& request, const StopCondition& stop)
      : checker_(checker),
        space_(space),
        params_(params),
        variant_(variant),
        start_(request.start),
        goal_(request.goal),
        radius_(request.robotRadius),
        stop_(stop),
        tol_(space.tolerance()),
        goalTol_(std::max(params.goalTolerance, space.tolerance())) {}

  /// Runs the query; the path is then in path().
  PlanStatus run();
  std::vector<Vec2>& path() { return path_; }

 private:
  // How a phase of the run ended.
  enum class Outcome { Reached, Leave, Trapped, Stopped, Capped };

  // A position on a boundary ring and the walking direction (+1: ring order, obstacle on the right).
  struct Walker {
    int ring = -1;
    int edge = 0;
    double u = 0.0;
    int dir = 1;
  };

  // ---- the path ----
  void append(const Vec2& p);
  bool capped() const { return static_cast<int>(path_.size()) >= params_.maxPathPoints; }
  bool stopNow();
  PlanStatus finish();
  void cutAtClosest();

  // ---- sensing ----
  bool wayToGoalOpen(const Vec2& x) const;

  // ---- boundary walking ----
  Walker walkerAt(const BoundaryPoint& at, int dir) const;
  Vec2 position(const Walker& w) const;
  Vec2 pieceEnd(const Walker& w) const;
  void advance(Walker& w) const;
  Walker moved(const Walker& w, double s) const;
  BoundaryPoint boundaryPoint(const Walker& w) const;
  int chooseDirection(const BoundaryPoint& at, const Vec2* preferred) const;
  bool revisited(const BoundaryPoint& hit);

  // ---- the algorithms ----
  PlanStatus runBug();
  PlanStatus runTangent();
  std::optional<PlanStatus> conclude(Outcome outcome);
  Outcome follow(const BoundaryPoint& hit, int dir);
  Outcome followTangent(const BoundaryPoint& hit, int dir);
  double reach(const Vec2& y, int ring, Vec2& point) const;
  struct Endpoint {
    Vec2 point;
    bool onCircle = false;
  };
  std::vector<Endpoint> endpoints(const Vec2& x) const;

  const CollisionChecker& checker_;
  const FreeSpace& space_;
  const BugParams& params_;
  Variant variant_;
  Vec2 start_;
  Vec2 goal_;
  double radius_;
  const StopCondition& stop_;
  double tol_;
  double goalTol_;

  Vec2 target_{0.0, 0.0};      // the goal, or its projection onto the boundary when in the lost band
  Vec2 mLineStart_{0.0, 0.0};  // Bug2's m-line runs from here to target_
  std::vector<Vec2> path_;
  double closestDist_ = kInf;  // closest approach to the goal along the path
  std::size_t closestSegment_ = 0;
  Vec2 closestPoint_{0.0, 0.0};
  int sinceStopCheck_ = kStopCheckPeriod - 1;  // the first call reads the clock
  bool stopped_ = false;
  int hits_ = 0;
  std::vector<BoundaryPoint> hitPoints_;
};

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
  return variant_ == Variant::Tangent ? runTangent() : runBug();
}

// Bug0, Bug1 and Bug2: alternate motion-to-goal along a straight line and boundary following.
PlanStatus BugRun::runBug() {
  for (;;) {
    const Vec2 x = path_.back();
    if ((x - target_).norm() <= goalTol_) return finish();
    if (wayToGoalOpen(x)) {
      append(goal_);
      return PlanStatus::ExactSolution;
    }
    if (stopNow()) {
      cutAtClosest();
      return PlanStatus::Timeout;
    }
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
    const double d = (target_ - x).norm();
    if (d <= goalTol_) return finish();
    if (wayToGoalOpen(x)) {
      append(goal_);
      return PlanStatus::ExactSolution;
    }
    if (stopNow()) {
      cutAtClosest();
      return PlanStatus::Timeout;
    }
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

}  // namespace

const std::vector<std::string>& BugPlanner::variants() {
  static const std::vector<std::string> names{"bug0", "bug1", "bug2", "tangent"};
  return names;
}

BugPlanner::BugPlanner(const PlannerContext& context) : Planner(context.collision, "bug planner") {
  bind(context, true);
}

BugPlanner::BugPlanner(const PlannerContext& context, const std::string& variant)
    : Planner(context.collision, "bug planner") {
  parseVariant(variant);
  params_.variant = variant;
  bind(context, false);
}

void BugPlanner::bind(const PlannerContext& context, bool variantSettable) {
  if (variantSettable) {
    paramSet_.add("variant", params_.variant, variants(),
                  "bug0 | bug1 | bug2 (m-line, Lumelsky & Stepanov 1987) | tangent (Kamon et al. 1998)");
  }
  paramSet_
      .add("sensor_range", params_.sensorRange, Interval::positive(),
           "units; the way to the goal and TangentBug's endpoints are sensed within it")
      .add("goal_tolerance", params_.goalTolerance, Interval::nonNegative(),
           "units; at the goal within this distance (absorbs rounding)")
      .add("direction", params_.direction, {"auto", "left", "right"},
           "boundary-following side: left keeps the obstacle on the right; auto: towards the goal")
      .add("circle_segments", params_.circleSegments, Interval::closed(8, 1024),
           "segments per circle of rounded C-space corners; more: tighter corners, more edges")
      .add("max_hits", params_.maxHits, Interval::closed(1, 1e9),
           "most obstacle encounters per query (then approximate_solution)")
      .add("max_path_points", params_.maxPathPoints, Interval::closed(2, 1e9),
           "most points per path (then approximate_solution)")
      .add("threads", params_.threads, Interval::closed(0, 1024),
           "worker threads for batches and matrices of queries, 0: one per hardware thread; "
           "results do not depend on it");
  paramSet_.bind(context.params);
}

PlannerCaps BugPlanner::caps() const {
  PlannerCaps caps;
  caps.reactive = true;
  caps.deterministic = true;
  caps.freeByConstruction = true;  // walks FreeSpace's circumscribed rings; bridges checked exactly
  return caps;
}

std::vector<ParamInfo> BugPlanner::params() const { return paramSet_.describe(); }

const FreeSpace& BugPlanner::freeSpace(double robotRadius) {
  auto it = freeSpaces_.find(robotRadius);
  if (it == freeSpaces_.end()) {
    it = freeSpaces_
             .emplace(robotRadius, std::make_unique<FreeSpace>(collisionChecker().world(), robotRadius,
                                                               params_.circleSegments))
             .first;
  }
  return *it->second;
}

std::vector<PlanResult> BugPlanner::solvePairs(const std::vector<PlanRequest>& requests,
                                               const StopCondition& stop) {
  // The free spaces first (the only state solve() changes); then the queries only read.
  for (const PlanRequest& request : requests) freeSpace(request.robotRadius);
  std::vector<PlanResult> results(requests.size());
  parallelFor(requests.size(), workerCount(params_.threads),
              [&](std::size_t i) { results[i] = solve(requests[i], stop); });
  return results;
}

std::vector<std::vector<PlanResult>> BugPlanner::solveRows(const RowsRequest& request,
                                                           const StopCondition& stop) {
  freeSpace(request.robotRadius);
  std::vector<std::vector<PlanResult>> rows(request.starts.size());
  parallelFor(request.starts.size(), workerCount(params_.threads), [&](std::size_t i) {
    rows[i].reserve(request.goals.size());
    for (const Vec2& goal : request.goals)
      rows[i].push_back(solve({request.starts[i], goal, request.robotRadius}, stop));
  });
  return rows;
}

PlanResult BugPlanner::solve(const PlanRequest& request, const StopCondition& stop) {
  BugRun run(collisionChecker(), freeSpace(request.robotRadius), params_, parseVariant(params_.variant),
             request, stop);
  PlanResult result;
  result.status = run.run();
  result.path = std::move(run.path());
  return result;
}

}  // namespace rbso
