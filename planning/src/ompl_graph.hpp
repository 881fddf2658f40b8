#pragma once
// Internal to planning/: the graph search that answers whole rows on a roadmap or a tree copied out
// of OMPL (ompl_planner.cpp). No OMPL types: the graph is plain points and index pairs.

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/geometry.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace rbso::ompl_detail {

/// How a goal was reached by LazyGraph::routes().
enum class RouteKind {
  Reached,  ///< the path ends at the goal
  Closest,  ///< the goal could not be joined; the path ends at the reachable vertex closest to it
  None,     ///< the start could not be joined to the graph; the path is the start alone
};

/// One route of a row.
struct Route {
  RouteKind kind = RouteKind::None;
  std::vector<Vec2> path;  ///< from the start; every segment checked with sweptDiscFree
};

/// An undirected geometric graph for one robot radius whose edges may be checked lazily (sweptDiscFree
/// when a search needs the edge) with the results cached for the graph's lifetime. Vertices need
/// not be valid: an edge check covers its end discs. Not thread-safe (the cache is mutated).
class LazyGraph {
 public:
  /// @param vertices the points; @param edges index pairs into them (duplicates and loops dropped).
  /// @param trusted the edges are known valid (the planner checked them with the same checker and
  ///        radius); otherwise each is checked when a search first needs it.
  LazyGraph(std::vector<Vec2> vertices, const std::vector<std::pair<int, int>>& edges, bool trusted);

  std::size_t vertexCount() const { return vertices_.size(); }
  std::size_t edgeCount() const { return edges_.size(); }

  /// Routes from `start` to every goal, with one Dijkstra from the start over the valid edges (an
  /// unchecked edge is checked when it would settle a vertex). A goal in straight sight of the start
  /// (sweptDiscFree) gets the segment. Otherwise the start is joined to its `connectK` nearest vertices
  /// (or is vertex `startVertex` when >= 0, which must be exactly at the start: a tree's root), each goal to
  /// the one of its `connectK` nearest vertices that minimises the path length (up to 8 connectK are tried
  /// when none of them can be joined), and the shortest graph path is taken. Complexity: O(E log E) for
  /// Dijkstra, at most one sweptDiscFree per vertex settled by a new edge (the checks are cached), O(V) per
  /// point for the nearest vertices.
  std::vector<Route> routes(const CollisionChecker& checker, double radius, const Vec2& start,
                            int startVertex, const std::vector<Vec2>& goals, int connectK);

 private:
  enum EdgeState : std::uint8_t { kUnknown = 0, kValid = 1, kInvalid = 2 };
  struct Source {
    int vertex;
    double dist;
  };
  bool edgeOk(int e, const CollisionChecker& checker, double radius);
  std::vector<int> nearest(const Vec2& p, std::size_t k) const;
  void dijkstra(const std::vector<Source>& sources, const CollisionChecker& checker, double radius);

  std::vector<Vec2> vertices_;
  std::vector<std::pair<int, int>> edges_;
  std::vector<double> edgeLength_;
  std::vector<std::uint8_t> edgeState_;
  std::vector<int> offset_;  // CSR: the edges of vertex v are adjEdge_[offset_[v] .. offset_[v + 1])
  std::vector<int> adjEdge_;
  // Dijkstra results
  std::vector<double> dist_;
  std::vector<int> parentEdge_;  // -1 at a source
};

}  // namespace rbso::ompl_detail
