#include "visibility_graph_planner.hpp"

#include "obstacle_raster.hpp"

#include "rbso/core/error.hpp"

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/properties.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <variant>

namespace rbso {
namespace reference {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
// Relative tolerance on the sine of the angle between a line and a ring edge in the tangency test.
// Generous on purpose: a line accepted as tangent is still checked for visibility, so the tolerance
// only costs time, never validity.
constexpr double kTangentTolerance = 1e-9;
// Angular slack (rad) of the group pruning, so that it never drops a pair tangentAt() accepts.
constexpr double kPruneSlack = 1e-6;
// Most vertices in a group of the pruning (keeps the groups' discs small on long arcs).
constexpr std::uint32_t kGroupSize = 32;
// Most cached point links per graph; the cache is emptied when full (results do not depend on it).
constexpr std::size_t kLinkCacheCapacity = 4096;
// The stop condition is read every this many vertices of the graph build.
constexpr int kStopCheckPeriod = 16;

using Index = std::uint32_t;
struct EdgeWeight {
  double weight = 0.0;
};
using CsrGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, EdgeWeight,
                                                    boost::no_property, Index, Index>;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

// Raster cells per axis for the early "blocked" test: half the smallest rectangle or circle across,
// so that every such obstacle marks cells (64 to 2048 per axis; a grid map gets about its own cells).
int rasterCells(const World& world) {
  double smallest = kInf;
  for (const Shape& shape : world.obstacles) {
    if (const Rect* r = std::get_if<Rect>(&shape)) smallest = std::min({smallest, r->width(), r->height()});
    if (const Circle* c = std::get_if<Circle>(&shape)) smallest = std::min(smallest, 2.0 * c->radius);
  }
  const double side = std::max(world.bounds.width(), world.bounds.height());
  const double cells = std::isfinite(smallest) && smallest > 0.0 ? 2.0 * side / smallest : 64.0;
  return static_cast<int>(std::clamp(cells, 64.0, 2048.0));
}

// A convex vertex of a free-space ring with its ring neighbours. The lines tangent at it are those
// whose direction lies within `halfAngle` of the line along `bisector` (the exterior angle between
// its two edges).
struct GraphVertex {
  Vec2 point{0.0, 0.0};
  Vec2 prev{0.0, 0.0};
  Vec2 next{0.0, 0.0};
  int component = -1;
  Vec2 bisector{1.0, 0.0};
  double tanHalfAngle = 0.0;  // tan(halfAngle + kPruneSlack); +inf when the cone covers everything
};

// Consecutive vertices [begin, end) of one ring (so of one component), within a disc: pairs are
// pruned a group at a time.
struct VertexGroup {
  Index begin = 0;
  Index end = 0;
  Vec2 center{0.0, 0.0};
  double radius = 0.0;
};

// A point's connection to a graph vertex.
struct Link {
  Index vertex = 0;
  double length = 0.0;
};

// True when the line through v along `d` is tangent to the boundary at v: both ring neighbours lie
// on one (closed) side of it. A vanishing `d` counts as tangent.
bool tangentAt(const GraphVertex& v, const Vec2& d, double tol) {
  const double len = d.norm();
  if (len <= tol) return true;
  const Vec2 a = v.prev - v.point;
  const Vec2 b = v.next - v.point;
  const double ca = cross(d, a);
  const double cb = cross(d, b);
  const double ea = kTangentTolerance * len * a.norm();
  const double eb = kTangentTolerance * len * b.norm();
  return !((ca > ea && cb < -eb) || (ca < -ea && cb > eb));
}

// False when no line tangent at u meets the disc of group g, so that no vertex of g can pair with u.
bool mayPair(const GraphVertex& u, const VertexGroup& g) {
  if (!std::isfinite(u.tanHalfAngle)) return true;
  const Vec2 c = g.center - u.point;
  const double d2 = c.squaredNorm();
  const double rho2 = g.radius * g.radius;
  if (d2 <= rho2 * (1.0 + 1e-9)) return true;
  // The lines through u meeting the disc make an angle <= delta with c, tan(delta) = rho / sqrt(d2 - rho2);
  // a tangent line exists among them iff the angle between c and the bisector's line is at most
  // halfAngle + delta.
  const double tanDelta = g.radius / std::sqrt(d2 - rho2);
  const double denominator = 1.0 - u.tanHalfAngle * tanDelta;
  if (denominator <= 0.0) return true;  // halfAngle + delta >= 90 degrees
  const double tanSum = (u.tanHalfAngle + tanDelta) / denominator;
  return std::abs(cross(u.bisector, c)) <= tanSum * std::abs(u.bisector.dot(c));
}

}  // namespace

struct VisibilityGraphPlanner::Graph {
  double radius = 0.0;
  std::unique_ptr<FreeSpace> space;
  std::unique_ptr<ObstacleRaster> raster;  // an early "blocked" for long candidate segments
  std::vector<GraphVertex> vertices;
  CsrGraph csr;
  VisibilityGraphStats stats;
  std::map<std::pair<double, double>, std::vector<Link>> links;  // cache: point -> its links

  // Builds the graph; false when `stop` expired first.
  bool build(const CollisionChecker& checker, double r, int circleSegments, const StopCondition& stop);
  // The links of a valid point p (cached).
  const std::vector<Link>& linksOf(const CollisionChecker& checker, const Vec2& p);
  // One row: Dijkstra from `start`, then every goal. Start and goals are valid.
  void answer(const CollisionChecker& checker, const Vec2& start, const std::vector<Vec2>& goals,
              const std::vector<bool>& goalValid, std::vector<PlanResult>& results);
};

bool VisibilityGraphPlanner::Graph::build(const CollisionChecker& checker, double r, int circleSegments,
                                          const StopCondition& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  radius = r;
  space = std::make_unique<FreeSpace>(checker.world(), r, circleSegments);
  raster = std::make_unique<ObstacleRaster>(checker.world(), rasterCells(checker.world()));
  const auto& rings = space->rings();
  std::vector<VertexGroup> groups;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const auto& ring = rings[k];
    const std::size_t n = ring.size();
    bool extend = false;  // whether the previous ring vertex joined the last group
    for (std::size_t i = 0; i < n; ++i) {
      GraphVertex v;
      v.prev = ring[(i + n - 1) % n];
      v.point = ring[i];
      v.next = ring[(i + 1) % n];
      // Free space on the left of every edge: a right turn opens a free angle above 180 degrees.
      const Vec2 in = (v.point - v.prev).normalized();
      const Vec2 out = (v.next - v.point).normalized();
      if (cross(in, out) >= 0.0) {
        extend = false;
        continue;
      }
      v.component = space->component(static_cast<int>(k));
      const double halfAngle = 0.5 * std::acos(std::clamp(in.dot(out), -1.0, 1.0)) + kPruneSlack;
      v.bisector = (in + out).normalized();
      v.tanHalfAngle = halfAngle < 0.5 * kPi - 1e-6 && v.bisector.allFinite() ? std::tan(halfAngle) : kInf;
      const Index id = static_cast<Index>(vertices.size());
      if (!extend || groups.back().end - groups.back().begin >= kGroupSize) {
        VertexGroup group;
        group.begin = id;
        groups.push_back(group);
      }
      groups.back().end = id + 1;
      extend = true;
      vertices.push_back(v);
    }
  }
  for (VertexGroup& g : groups) {
    Vec2 lo = vertices[g.begin].point, hi = lo;
    for (Index i = g.begin; i < g.end; ++i) {
      lo = lo.cwiseMin(vertices[i].point);
      hi = hi.cwiseMax(vertices[i].point);
    }
    g.center = 0.5 * (lo + hi);
    for (Index i = g.begin; i < g.end; ++i)
      g.radius = std::max(g.radius, (vertices[i].point - g.center).norm());
    g.radius = g.radius * (1.0 + 1e-9) + space->tolerance();
  }

  const double tol = space->tolerance();
  const Index count = static_cast<Index>(vertices.size());
  std::vector<std::pair<Index, Index>> arcs;
  std::vector<EdgeWeight> weights;
  for (Index i = 0; i < count; ++i) {
    if (i % kStopCheckPeriod == 0 && stop.expired()) return false;
    const GraphVertex& u = vertices[i];
    for (const VertexGroup& g : groups) {
      if (g.end <= i + 1 || vertices[g.begin].component != u.component || !mayPair(u, g)) continue;
      for (Index j = std::max(g.begin, i + 1); j < g.end; ++j) {
        const GraphVertex& w = vertices[j];
        const Vec2 d = w.point - u.point;
        if (!tangentAt(u, d, tol) || !tangentAt(w, d, tol)) continue;
        ++stats.candidatePairs;
        if (raster->blocks(u.point, w.point) || space->firstEntry(u.point, w.point) ||
            !checker.sweptDiscFree(u.point, w.point, r)) {
          continue;
        }
        const double length = d.norm();
        arcs.emplace_back(i, j);
        arcs.emplace_back(j, i);
        weights.push_back({length});
        weights.push_back({length});
      }
    }
  }
  csr = CsrGraph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), weights.begin(), count);
  stats.vertices = static_cast<int>(count);
  stats.edges = static_cast<int>(arcs.size() / 2);
  stats.buildTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

const std::vector<Link>& VisibilityGraphPlanner::Graph::linksOf(const CollisionChecker& checker,
                                                                const Vec2& p) {
  const std::pair<double, double> key{p.x(), p.y()};
  auto it = links.find(key);
  if (it != links.end()) return it->second;
  if (links.size() >= kLinkCacheCapacity) links.clear();
  std::vector<Link> out;
  const double tol = space->tolerance();
  const int component = space->componentOf(p);
  for (Index i = 0; i < static_cast<Index>(vertices.size()); ++i) {
    const GraphVertex& v = vertices[i];
    if (component >= 0) {
      // A free point: the tangent links of the polygonal domain, confirmed by the checker.
      if (v.component != component || !tangentAt(v, p - v.point, tol)) continue;
      if (raster->blocks(p, v.point) || space->firstEntry(p, v.point)) continue;
    } else if (raster->blocks(p, v.point)) {
      continue;
    }
    // A point in the band FreeSpace blocks (free for the disc): the checker alone decides.
    if (!checker.sweptDiscFree(p, v.point, radius)) continue;
    out.push_back({i, (v.point - p).norm()});
  }
  return links.emplace(key, std::move(out)).first->second;
}

void VisibilityGraphPlanner::Graph::answer(const CollisionChecker& checker, const Vec2& start,
                                           const std::vector<Vec2>& goals, const std::vector<bool>& goalValid,
                                           std::vector<PlanResult>& results) {
  const Index count = static_cast<Index>(vertices.size());
  std::vector<double> dist(count, kInf);
  std::vector<Index> pred(count);
  std::iota(pred.begin(), pred.end(), Index{0});
  std::vector<boost::default_color_type> color(count, boost::white_color);
  // The start's links seed the search (a super-source with edges of the link lengths). Copied: linking
  // the goals may empty the cache.
  const std::vector<Link> startLinks = linksOf(checker, start);
  std::vector<Index> sources;
  for (const Link& link : startLinks) {
    if (link.length < dist[link.vertex]) {
      if (dist[link.vertex] == kInf) sources.push_back(link.vertex);
      dist[link.vertex] = link.length;
    }
  }
  const auto index = boost::get(boost::vertex_index, csr);
  boost::dijkstra_shortest_paths_no_init(
      csr, sources.begin(), sources.end(), boost::make_iterator_property_map(pred.begin(), index),
      boost::make_iterator_property_map(dist.begin(), index), boost::get(&EdgeWeight::weight, csr), index,
      std::less<double>(), boost::closed_plus<double>(kInf), 0.0, boost::default_dijkstra_visitor(),
      boost::make_iterator_property_map(color.begin(), index));

  // The path start -> ... -> vertex v (v reached).
  auto routeTo = [&](Index v) {
    std::vector<Vec2> chain;
    for (Index x = v;; x = pred[x]) {
      chain.push_back(vertices[x].point);
      if (pred[x] == x) break;
    }
    std::vector<Vec2> path{start};
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      if (*it != path.back()) path.push_back(*it);
    }
    return path;
  };

  for (std::size_t k = 0; k < goals.size(); ++k) {
    PlanResult& result = results[k];
    const Vec2& goal = goals[k];
    result.path = {start};
    if (!goalValid[k]) {
      result.status = PlanStatus::InvalidGoal;
      continue;
    }
    if (goal == start) {
      result.status = PlanStatus::ExactSolution;
      continue;
    }
    double best = kInf;
    bool direct = false;
    Index via = 0;
    if (checker.sweptDiscFree(start, goal, radius)) {
      best = (goal - start).norm();
      direct = true;
    }
    for (const Link& link : linksOf(checker, goal)) {
      const double d = dist[link.vertex] + link.length;
      if (d < best) {
        best = d;
        direct = false;
        via = link.vertex;
      }
    }
    if (best < kInf) {
      result.status = PlanStatus::ExactSolution;
      if (!direct) result.path = routeTo(via);
      if (result.path.back() != goal) result.path.push_back(goal);
      continue;
    }
    // Not connected: go to the reached node nearest to the goal (ties: the shorter route).
    result.status = PlanStatus::ApproximateSolution;
    double nearest = (goal - start).norm();
    double route = 0.0;
    bool atStart = true;
    Index to = 0;
    for (Index v = 0; v < count; ++v) {
      if (dist[v] == kInf) continue;
      const double g = (goal - vertices[v].point).norm();
      if (g < nearest || (g == nearest && dist[v] < route)) {
        nearest = g;
        route = dist[v];
        atStart = false;
        to = v;
      }
    }
    if (!atStart) result.path = routeTo(to);
  }
}

VisibilityGraphPlanner::VisibilityGraphPlanner(const CollisionChecker& checker, int circleSegments)
    : Planner(&checker, "visibility graph planner"), checker_(&checker), circleSegments_(circleSegments) {}

VisibilityGraphPlanner::~VisibilityGraphPlanner() = default;

PlannerCaps VisibilityGraphPlanner::caps() const {
  PlannerCaps caps;
  caps.multiQuery = true;
  caps.reactive = false;
  caps.optimizing = false;
  caps.deterministic = true;
  caps.rowSearch = true;  // one Dijkstra on the kept graph answers a row
  return caps;
}

std::vector<ParamInfo> VisibilityGraphPlanner::params() const { return {}; }

VisibilityGraphPlanner::Graph* VisibilityGraphPlanner::graph(double robotRadius, const StopCondition& stop) {
  checkRadius(robotRadius);
  auto it = graphs_.find(robotRadius);
  if (it != graphs_.end()) return it->second.get();
  auto built = std::make_unique<Graph>();
  if (!built->build(*checker_, robotRadius, circleSegments_, stop)) return nullptr;
  return graphs_.emplace(robotRadius, std::move(built)).first->second.get();
}

const FreeSpace& VisibilityGraphPlanner::freeSpace(double robotRadius) {
  return *graph(robotRadius, StopCondition{})->space;
}

VisibilityGraphStats VisibilityGraphPlanner::graphStats(double robotRadius) {
  return graph(robotRadius, StopCondition{})->stats;
}

double VisibilityGraphPlanner::cornerExcess(double robotRadius) {
  const FreeSpace& space = freeSpace(robotRadius);
  return space.inflation() / std::cos(kPi / space.circleSegments()) - robotRadius;
}

PlanResult VisibilityGraphPlanner::solve(const PlanRequest& request, const StopCondition& stop) {
  return row(request, {request.goal}, stop).front();
}

std::vector<std::vector<PlanResult>> VisibilityGraphPlanner::solveRows(const RowsRequest& request,
                                                                       const StopCondition& stop) {
  std::vector<std::vector<PlanResult>> rows;
  for (const Vec2& start : request.starts)
    rows.push_back(row({start, start, request.robotRadius}, request.goals, stop));
  return rows;
}

std::vector<PlanResult> VisibilityGraphPlanner::row(const PlanRequest& request,
                                                    const std::vector<Vec2>& goals,
                                                    const StopCondition& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const double r = request.robotRadius;
  checkRadius(r);
  const Vec2& start = request.start;
  std::vector<PlanResult> results(goals.size());
  auto all = [&](PlanStatus status) {
    for (PlanResult& result : results) {
      result.status = status;
      result.path = {start};
    }
  };
  if (!finite(start) || !checker_->discFree(start, r)) {
    all(PlanStatus::InvalidStart);
  } else if (stop.expired()) {
    all(PlanStatus::Timeout);
  } else if (Graph* g = graph(r, stop)) {
    std::vector<bool> valid(goals.size());
    for (std::size_t k = 0; k < goals.size(); ++k)
      valid[k] = finite(goals[k]) && checker_->discFree(goals[k], r);
    g->answer(*checker_, start, goals, valid, results);
  } else {
    all(PlanStatus::Timeout);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (PlanResult& result : results) {
    result.length = pathLength(result.path);
    result.planningTime = seconds / static_cast<double>(goals.size());
  }
  return results;
}

}  // namespace reference
}  // namespace rbso
