#include "rbso/planning/geodesic_planner.hpp"

#include "nav_mesh.hpp"
#include "rbso/core/parallel.hpp"
#include "polyanya.hpp"

#include "rbso/core/error.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

namespace rbso {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The direct start-goal segment is tested exactly when the mesh path is at most this many band
// widths longer than it (see the file comment of the header).
constexpr double kDirectSlackBands = 8.0;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

struct GeodesicPlanner::Structure {
  double radius = 0.0;
  std::unique_ptr<FreeSpace> space;
  std::unique_ptr<planning_detail::NavMesh> mesh;
  NavMeshStats stats;
  // Points this far outside the mesh (the blocked band) join it directly; the exact swept-disc test
  // judges the segments through the band.
  double bandReach = 0.0;
  planning_detail::MeshSearch::BandTest bandTest;
  // Search workspaces, one per worker that needs one (taken and given back under the mutex).
  std::mutex mutex;
  std::vector<std::unique_ptr<planning_detail::MeshSearch>> idle;

  std::unique_ptr<planning_detail::MeshSearch> take() {
    std::lock_guard<std::mutex> lock(mutex);
    if (idle.empty()) return std::make_unique<planning_detail::MeshSearch>(*mesh, bandReach, bandTest);
    auto search = std::move(idle.back());
    idle.pop_back();
    return search;
  }
  void give(std::unique_ptr<planning_detail::MeshSearch> search) {
    std::lock_guard<std::mutex> lock(mutex);
    idle.push_back(std::move(search));
  }

  // Where the search starts or ends for a valid point p: p itself when the free space holds it;
  // for a point in the blocked band, its nearest free boundary point when the disc can drive there
  // straight. False when neither.
  bool entry(const CollisionChecker& checker, const Vec2& p, Vec2& at) const {
    std::vector<int> faces;
    if (!space->blocked(p)) {
      mesh->locate(p, faces);
      if (!faces.empty()) {
        at = p;
        return true;
      }
    }
    const Vec2 q = space->nearestFreePoint(p);
    mesh->locate(q, faces);
    if (faces.empty() || !checker.sweptDiscFree(p, q, radius)) return false;
    at = q;
    return true;
  }
};

GeodesicPlanner::GeodesicPlanner(const PlannerContext& context)
    : Planner(context.collision, "geodesic planner") {
  paramSet_
      .add("circle_segments", params_.circleSegments, Interval::closed(8, 1024),
           "segments per circle of rounded C-space corners; more: closer to the true optimum, a larger mesh")
      .add("threads", params_.threads, Interval::closed(0, 1024),
           "worker threads for rows and batches of queries, 0: one per hardware thread; results do not "
           "depend on it");
  paramSet_.bind(context.params);
}

GeodesicPlanner::~GeodesicPlanner() = default;

PlannerCaps GeodesicPlanner::caps() const {
  PlannerCaps caps;
  caps.multiQuery = true;
  caps.reactive = false;
  caps.optimizing = false;
  caps.deterministic = true;
  caps.rowSearch = true;           // one search on the kept mesh answers a row
  caps.freeByConstruction = true;  // the mesh of FreeSpace; band segments checked exactly
  return caps;
}

std::vector<ParamInfo> GeodesicPlanner::params() const { return paramSet_.describe(); }

GeodesicPlanner::Structure& GeodesicPlanner::structure(double robotRadius) {
  checkRadius(robotRadius);
  auto it = structures_.find(robotRadius);
  if (it != structures_.end()) return *it->second;
  const auto t0 = std::chrono::steady_clock::now();
  auto built = std::make_unique<Structure>();
  built->radius = robotRadius;
  built->space = std::make_unique<FreeSpace>(collisionChecker().world(), robotRadius, params_.circleSegments);
  built->mesh = std::make_unique<planning_detail::NavMesh>(*built->space);
  built->bandReach = 2.0 * built->space->maxBandWidth() + built->space->tolerance();
  built->bandTest = [checker = &collisionChecker(), robotRadius](const Vec2& a, const Vec2& b) {
    return checker->sweptDiscFree(a, b, robotRadius);
  };
  built->stats.vertices = static_cast<int>(built->mesh->points().size());
  for (int v = 0; v < built->stats.vertices; ++v) built->stats.corners += built->mesh->corner(v) ? 1 : 0;
  built->stats.triangles = static_cast<int>(built->mesh->triangles().size());
  built->stats.buildTime = seconds(t0);
  return *structures_.emplace(robotRadius, std::move(built)).first->second;
}

const FreeSpace& GeodesicPlanner::freeSpace(double robotRadius) { return *structure(robotRadius).space; }

NavMeshStats GeodesicPlanner::meshStats(double robotRadius) { return structure(robotRadius).stats; }

double GeodesicPlanner::cornerExcess(double robotRadius) {
  const FreeSpace& space = freeSpace(robotRadius);
  return space.inflation() / std::cos(kPi / space.circleSegments()) - robotRadius;
}

std::vector<PlanResult> GeodesicPlanner::row(Structure& s, const Vec2& start, const std::vector<Vec2>& goals,
                                             const StopCondition& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const double r = s.radius;
  std::vector<PlanResult> results(goals.size());
  for (PlanResult& result : results) result.path = {start};
  auto finish = [&] {
    const double each = seconds(t0) / static_cast<double>(std::max<std::size_t>(1, goals.size()));
    for (PlanResult& result : results) {
      result.length = pathLength(result.path);
      result.planningTime = each;
    }
    return results;
  };
  if (stop.expired()) {
    for (PlanResult& result : results) result.status = PlanStatus::Timeout;
    return finish();
  }

  // The goals the search answers (all but the start itself; the base class has refused invalid ones).
  std::vector<std::size_t> asked;
  std::vector<Vec2> ends;
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const Vec2& goal = goals[k];
    if (goal != start) {
      asked.push_back(k);
      ends.push_back(goal);
    }
  }
  // 1. The search itself: a start or goal in the blocked band joins the mesh straight through the
  //    boundary edges near it (the last segments are checked inside, the first ones here).
  std::vector<planning_detail::MeshRoute> routes;
  bool completed = true;
  if (!ends.empty()) {
    auto search = s.take();
    completed = search->run(start, ends, stop, routes);
    s.give(std::move(search));
  }
  const bool startInBand = s.space->blocked(start);
  std::vector<char> endInBand(ends.size());  // asked once per goal, used by both stages
  for (std::size_t i = 0; i < ends.size(); ++i) endInBand[i] = s.space->blocked(ends[i]) ? 1 : 0;
  std::vector<std::size_t> again;  // indices into `asked` for the second stage
  for (std::size_t i = 0; i < asked.size(); ++i) {
    planning_detail::MeshRoute& route = routes[i];
    if (route.reached && startInBand && route.path.size() >= 2 &&
        !collisionChecker().sweptDiscFree(route.path[0], route.path[1], r)) {
      route = planning_detail::MeshRoute{false, std::numeric_limits<double>::infinity(), {start}};
    }
    if (!route.reached && completed && (startInBand || endInBand[i])) again.push_back(i);
  }
  // 2. Band points the first stage could not join: through their nearest free boundary point.
  Vec2 from = start;
  if (!again.empty() && s.entry(collisionChecker(), start, from)) {
    std::vector<Vec2> exits;
    std::vector<std::size_t> which;
    for (const std::size_t i : again) {
      Vec2 at = ends[i];
      if (s.entry(collisionChecker(), ends[i], at)) {
        exits.push_back(at);
        which.push_back(i);
      }
    }
    std::vector<planning_detail::MeshRoute> bridged;
    if (!exits.empty()) {
      auto search = s.take();
      completed = search->run(from, exits, stop, bridged) && completed;
      s.give(std::move(search));
    }
    for (std::size_t j = 0; j < which.size(); ++j) {
      if (!bridged[j].reached) continue;
      planning_detail::MeshRoute& route = routes[which[j]];
      route.reached = true;
      route.path = {start};
      for (const Vec2& p : bridged[j].path) {
        if (p != route.path.back()) route.path.push_back(p);
      }
      if (route.path.back() != ends[which[j]]) route.path.push_back(ends[which[j]]);
    }
  }

  const double slack = kDirectSlackBands * s.space->maxBandWidth() + s.space->tolerance();
  for (PlanResult& result : results) result.status = PlanStatus::ExactSolution;  // the start itself
  for (std::size_t i = 0; i < asked.size(); ++i) {
    PlanResult& result = results[asked[i]];
    const Vec2& goal = ends[i];
    planning_detail::MeshRoute& route = routes[i];
    const double direct = (goal - start).norm();
    const double length = route.reached ? pathLength(route.path) : 0.0;
    // The direct segment, judged by the exact test alone, when it may be shorter: always for a band
    // point (two points in the band along one wall see each other only through it), otherwise when
    // the mesh path is not straight but within the slack of it.
    const bool band = startInBand || endInBand[i] != 0;
    const bool tryDirect =
        !route.reached || (length > direct * (1.0 + 1e-12) && (band || length <= direct + slack));
    if (tryDirect && collisionChecker().sweptDiscFree(start, goal, r)) {
      result.status = PlanStatus::ExactSolution;
      result.path = {start, goal};
    } else if (route.reached) {
      result.status = PlanStatus::ExactSolution;
      result.path = std::move(route.path);
    } else if (!completed) {
      result.status = PlanStatus::Timeout;
    } else {
      result.status = PlanStatus::ApproximateSolution;
      result.path = std::move(route.path);
    }
  }
  return finish();
}

PlanResult GeodesicPlanner::solve(const PlanRequest& request, const StopCondition& stop) {
  return row(structure(request.robotRadius), request.start, {request.goal}, stop).front();
}

std::vector<std::vector<PlanResult>> GeodesicPlanner::solveRows(const RowsRequest& request,
                                                                const StopCondition& stop) {
  Structure& s = structure(request.robotRadius);
  std::vector<std::vector<PlanResult>> rows(request.starts.size());
  parallelFor(request.starts.size(), workerCount(params_.threads),
              [&](std::size_t i) { rows[i] = row(s, request.starts[i], request.goals, stop); });
  return rows;
}

std::vector<PlanResult> GeodesicPlanner::solvePairs(const std::vector<PlanRequest>& requests,
                                                    const StopCondition& stop) {
  std::vector<Structure*> of(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) of[i] = &structure(requests[i].robotRadius);
  std::vector<PlanResult> results(requests.size());
  parallelFor(requests.size(), workerCount(params_.threads), [&](std::size_t i) {
    const auto t0 = std::chrono::steady_clock::now();
    results[i] = row(*of[i], requests[i].start, {requests[i].goal}, stop).front();
    results[i].planningTime = seconds(t0);
  });
  return results;
}

}  // namespace rbso
