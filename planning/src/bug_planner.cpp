#include "rbso/planning/bug_planner.hpp"

#include "bug_bound.hpp"
#include "bug_run.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <utility>

namespace rbso {

using planning_detail::BugRun;
using planning_detail::parseVariant;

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

BugPlanner::~BugPlanner() = default;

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
  caps.lengthBounds = parseVariant(params_.variant) == planning_detail::Variant::Bug2;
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

namespace {

// Bug2Bound::target() of the goals this thread asked last, a direct-mapped cache of 1,024: a
// batch asks each goal for many rows, and whether a goal lies in the blocked band cost 5% of a
// bound (BM_BugScaleBounds). An entry names its bound by Bug2Bound::id(), never reused.
const Vec2& cachedTarget(const planning_detail::Bug2Bound& bound, const Vec2& goal) {
  struct Entry {
    std::uint64_t bound = 0;  // 0: empty
    std::uint64_t bits[2] = {0, 0};
    Vec2 target;
  };
  constexpr int kBits = 10;
  thread_local std::array<Entry, std::size_t{1} << kBits> entries;
  std::uint64_t bits[2];
  std::memcpy(bits, goal.data(), sizeof bits);
  const std::size_t slot = static_cast<std::size_t>(
      (bits[0] * 0x9E3779B97F4A7C15ULL ^ bits[1] * 0xC2B2AE3D27D4EB4FULL) >> (64 - kBits));
  Entry& e = entries[slot];
  if (e.bound != bound.id() || e.bits[0] != bits[0] || e.bits[1] != bits[1]) {
    e.bound = bound.id();
    e.bits[0] = bits[0];
    e.bits[1] = bits[1];
    e.target = bound.target(goal);
  }
  return e.target;
}

}  // namespace

std::vector<double> BugPlanner::solveLengthBounds(const std::vector<PlanRequest>& requests) {
  if (!caps().lengthBounds) return Planner::solveLengthBounds(requests);
  // The structures first (the only state this changes); then the bounds only read.
  const int direction = params_.direction == "left" ? 1 : params_.direction == "right" ? -1 : 0;
  std::vector<const planning_detail::Bug2Bound*> of(requests.size());
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const double r = requests[k].robotRadius;
    if (k > 0 && r == requests[k - 1].robotRadius) {  // one radius in a mission: no lookup
      of[k] = of[k - 1];
      continue;
    }
    auto it = bounds_.find(r);
    if (it == bounds_.end()) {
      it = bounds_
               .emplace(r, std::make_unique<planning_detail::Bug2Bound>(freeSpace(r), params_.sensorRange,
                                                                        params_.goalTolerance, direction))
               .first;
    }
    of[k] = it->second.get();
  }
  std::vector<double> out(requests.size());
  // Runs of up to 32 per take, at least 8 runs per thread: a bound costs ~1.8 us, and taking them
  // one at a time from the shared counter cost 6% of the bounds' wall time on 2 threads (1,000-robot
  // run, 9.26 -> 8.73 s), while small batches still spread over the threads.
  const std::size_t threads = workerCount(params_.threads);
  const std::size_t chunk = std::clamp<std::size_t>(requests.size() / (8 * threads), 1, 32);
  // A run's requests are mostly one start's (the allocator asks row by row), so each finds what the
  // bound needs of its start once per run of equal starts; a goal's, once per thread while it
  // stays in that thread's cache.
  parallelFor((requests.size() + chunk - 1) / chunk, threads, [&](std::size_t j) {
    const std::size_t end = std::min(requests.size(), (j + 1) * chunk);
    const planning_detail::Bug2Bound* bound = nullptr;
    planning_detail::Bug2Bound::Start start;
    for (std::size_t k = j * chunk; k < end; ++k) {
      const PlanRequest& q = requests[k];
      if (of[k] != bound || std::memcmp(q.start.data(), start.point.data(), sizeof(double) * 2) != 0) {
        bound = of[k];
        start = bound->start(q.start);
      }
      out[k] = (*bound)(start, q.goal, cachedTarget(*bound, q.goal));
    }
  });
  return out;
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
