#include "ompl_graph.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

namespace rbso::ompl_detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

LazyGraph::LazyGraph(std::vector<Vec2> vertices, const std::vector<std::pair<int, int>>& edges, bool trusted)
    : vertices_(std::move(vertices)) {
  const int n = static_cast<int>(vertices_.size());
  edges_.reserve(edges.size());
  for (auto [a, b] : edges) {
    if (a == b || a < 0 || b < 0 || a >= n || b >= n) continue;
    edges_.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  edgeLength_.resize(edges_.size());
  edgeState_.assign(edges_.size(), trusted ? kValid : kUnknown);
  offset_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    edgeLength_[e] = (vertices_[edges_[e].first] - vertices_[edges_[e].second]).norm();
    ++offset_[edges_[e].first + 1];
    ++offset_[edges_[e].second + 1];
  }
  std::partial_sum(offset_.begin(), offset_.end(), offset_.begin());
  adjEdge_.resize(2 * edges_.size());
  std::vector<int> fill(offset_.begin(), offset_.end() - 1);
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    adjEdge_[fill[edges_[e].first]++] = static_cast<int>(e);
    adjEdge_[fill[edges_[e].second]++] = static_cast<int>(e);
  }
}

bool LazyGraph::edgeOk(int e, const CollisionChecker& checker, double radius) {
  if (edgeState_[e] == kUnknown) {
    const auto [a, b] = edges_[e];
    edgeState_[e] = checker.sweptDiscFree(vertices_[a], vertices_[b], radius) ? kValid : kInvalid;
  }
  return edgeState_[e] == kValid;
}

std::vector<int> LazyGraph::nearest(const Vec2& p, std::size_t k) const {
  std::vector<std::pair<double, int>> d(vertices_.size());
  for (std::size_t i = 0; i < vertices_.size(); ++i)
    d[i] = {(vertices_[i] - p).squaredNorm(), static_cast<int>(i)};
  k = std::min(k, d.size());
  std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
  std::vector<int> out(k);
  for (std::size_t i = 0; i < k; ++i) out[i] = d[i].second;
  return out;
}

void LazyGraph::dijkstra(const std::vector<Source>& sources, const CollisionChecker& checker, double radius) {
  dist_.assign(vertices_.size(), kInf);
  parentEdge_.assign(vertices_.size(), -1);
  // Entries (distance, vertex, edge it is reached by; -1 for a source). A vertex is settled by its
  // first entry whose edge is valid, which is checked only then: exact shortest distances in the
  // valid subgraph, with one check per settled vertex (plus the invalid ones met on the way).
  struct Entry {
    double dist;
    int vertex;
    int edge;
    bool operator>(const Entry& o) const { return dist > o.dist; }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (const Source& s : sources) open.push({s.dist, s.vertex, -1});
  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const int v = top.vertex;
    if (dist_[v] < kInf) continue;  // settled
    if (top.edge >= 0 && !edgeOk(top.edge, checker, radius)) continue;
    dist_[v] = top.dist;
    parentEdge_[v] = top.edge;
    for (int i = offset_[v]; i < offset_[v + 1]; ++i) {
      const int e = adjEdge_[i];
      if (edgeState_[e] == kInvalid) continue;
      const int w = edges_[e].first == v ? edges_[e].second : edges_[e].first;
      if (dist_[w] == kInf) open.push({top.dist + edgeLength_[e], w, e});
    }
  }
}

std::vector<Route> LazyGraph::routes(const CollisionChecker& checker, double radius, const Vec2& start,
                                     int startVertex, const std::vector<Vec2>& goals, int connectK) {
  const std::size_t k = static_cast<std::size_t>(std::max(connectK, 1));
  std::vector<Route> out(goals.size());
  std::vector<bool> direct(goals.size(), false);
  bool anyLeft = false;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (checker.sweptDiscFree(start, goals[g], radius)) {
      direct[g] = true;
      out[g].kind = RouteKind::Reached;
      out[g].path = {start, goals[g]};
    } else {
      anyLeft = true;
    }
  }
  if (!anyLeft) return out;
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (!direct[g]) out[g].path = {start};
  }
  if (vertices_.empty()) return out;

  // The start joins the graph: at its vertex, or through its nearest joinable vertices.
  std::vector<Source> sources;
  if (startVertex >= 0) {
    sources.push_back({startVertex, 0.0});
  } else {
    std::vector<int> cand = nearest(start, 8 * k);
    for (std::size_t i = 0; i < cand.size(); ++i) {
      if (i >= k && !sources.empty()) break;
      const int v = cand[i];
      if (checker.sweptDiscFree(start, vertices_[v], radius))
        sources.push_back({v, (vertices_[v] - start).norm()});
    }
  }
  if (sources.empty()) return out;  // RouteKind::None for all but the direct ones

  // Goal candidates (nearest vertices) and a cache of goal-edge checks, for the whole row.
  std::vector<std::vector<int>> candidates(goals.size());
  std::vector<std::unordered_map<int, bool>> goalEdge(goals.size());
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (!direct[g]) candidates[g] = nearest(goals[g], 8 * k);
  }
  auto goalEdgeOk = [&](std::size_t g, int v) {
    auto it = goalEdge[g].find(v);
    if (it == goalEdge[g].end()) {
      it = goalEdge[g].emplace(v, checker.sweptDiscFree(vertices_[v], goals[g], radius)).first;
    }
    return it->second;
  };

  // The best joinable candidate of goal g among candidates[g][lo, hi), or -1.
  std::vector<std::pair<double, int>> order;
  auto bestJoin = [&](std::size_t g, std::size_t lo, std::size_t hi) {
    order.clear();
    for (std::size_t i = lo; i < hi; ++i) {
      const int v = candidates[g][i];
      if (dist_[v] < kInf) order.push_back({dist_[v] + (vertices_[v] - goals[g]).norm(), v});
    }
    std::sort(order.begin(), order.end());
    for (const auto& [cost, v] : order) {
      if (goalEdgeOk(g, v)) return v;
    }
    return -1;
  };

  dijkstra(sources, checker, radius);
  std::vector<int> target(goals.size(), -1);
  std::vector<bool> reached(goals.size(), false);
  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (direct[g]) continue;
    const std::size_t n = candidates[g].size();
    int chosen = bestJoin(g, 0, std::min(k, n));
    if (chosen < 0 && n > k) chosen = bestJoin(g, k, n);
    reached[g] = chosen >= 0;
    if (chosen < 0) {  // the reachable vertex closest to the goal
      double best = kInf;
      for (std::size_t v = 0; v < vertices_.size(); ++v) {
        const double d = (vertices_[v] - goals[g]).squaredNorm();
        if (dist_[v] < kInf && d < best) {
          best = d;
          chosen = static_cast<int>(v);
        }
      }
    }
    target[g] = chosen;
  }

  for (std::size_t g = 0; g < goals.size(); ++g) {
    if (direct[g] || target[g] < 0) continue;
    std::vector<Vec2> back;
    if (reached[g]) back.push_back(goals[g]);
    int v = target[g];
    back.push_back(vertices_[v]);
    while (parentEdge_[v] >= 0) {
      const int e = parentEdge_[v];
      v = edges_[e].first == v ? edges_[e].second : edges_[e].first;
      back.push_back(vertices_[v]);
    }
    // v is a source: the start's own vertex, or one joined to the start by a checked segment.
    if (startVertex < 0) back.push_back(start);
    std::reverse(back.begin(), back.end());
    out[g].kind = reached[g] ? RouteKind::Reached : RouteKind::Closest;
    out[g].path = std::move(back);
  }
  return out;
}

}  // namespace rbso::ompl_detail
