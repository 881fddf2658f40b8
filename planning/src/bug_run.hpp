#pragma once
// One Bug query (private to planning/): the state of the robot and of the path it drives, for
// Bug0/1/2 (bug_run.cpp) and TangentBug (tangent_bug.cpp). BugPlanner (bug_planner.cpp) runs one
// per query.

#include "rbso/core/planner.hpp"
#include "rbso/planning/bug_planner.hpp"
#include "rbso/planning/free_space.hpp"

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rbso::planning_detail {

enum class Variant { Bug0, Bug1, Bug2, Tangent };

/// The variant of a name; Error for an unknown one.
Variant parseVariant(const std::string& name);

inline constexpr double kInf = std::numeric_limits<double>::infinity();
// The stop condition is read every this many walked edges or motion steps.
inline constexpr int kStopCheckPeriod = 32;

// Closest point to g on segment [a, b], as its parameter in [0, 1].
inline double closestParam(const Vec2& a, const Vec2& b, const Vec2& g) {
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
  // The checks every motion-to-goal step starts with at x: at the goal, the way to it open, or
  // the stop condition; the query's status when one of them ends it.
  std::optional<PlanStatus> arrivedOrStopped(const Vec2& x);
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

}  // namespace rbso::planning_detail
