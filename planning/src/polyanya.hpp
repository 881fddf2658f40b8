#pragma once
// Polyanya (private to planning/): optimal any-angle shortest paths of a point on a navigation mesh
// (Cui, Harabor & Grastien, "Compromise-free pathfinding on a navigation mesh", IJCAI 2017). Written
// for this project from the paper; the authors' C++ was read for its case analysis of a triangle.
//
// A search node is an interval [left, right] of a mesh edge with a root (the start or a boundary
// corner) that sees all of it; its g is the shortest distance to the root. Expanding a node pushes
// its interval through the triangle beyond: the part of the far edges the root sees keeps the root
// (observable successors); where an interval ends at a corner, the part behind it gets that corner
// as its new root (non-observable). A root reached again with a larger g is pruned. Every path
// found is a polyline start -> corners -> goal inside the mesh, and the first time a goal is popped
// its length is optimal (the priorities never overestimate).
//
// Chain roots (written for rbso; not in the paper): a corner of the grown obstacles is a polygonised
// arc of many vertices, and as point roots each would get its own thin wedge of the map behind it,
// searched separately (the cost grew as the square of circle_segments). Instead a root is a vertex
// and the convex run of its ring the path may hug from there (NavMesh::chainRun): each end of an
// interval is seen tangentially from one vertex of the run, and the path's length there is the
// boundary length along the run plus the tangent. The lengths are those of the point search on the
// same mesh; one root covers what its run's vertices covered, so far fewer nodes are generated.
//
// One search answers a whole row: every goal is registered in the triangles containing it, and a
// node entering such a triangle queues the goal with its exact length through the node. The
// priority is g plus Polyanya's heuristic (the distance from the root through the interval to the
// goal) minimised over the goals not yet settled (UnsettledGoals: a few evaluations, not one per
// goal). When a goal settles, the priorities of the nodes whose minimum it was rise, so a popped
// node whose goal has settled is re-evaluated and pushed back if its priority rose. The search stops
// when every goal is settled. (A pure Dijkstra flood, g plus the distance to the interval, expands
// far more: nodes of different roots that cover the same region are not pruned; measured 100 times
// more nodes on the paper map at 128 segments, 9 times more on a row of 1,000 goals on
// maps/swarm-1000-map.yaml.)

#include "nav_mesh.hpp"

#include "rbso/core/planner.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace rbso {
namespace planning_detail {

/// One goal's answer.
struct MeshRoute {
  bool reached = false;                                     ///< a path to the goal exists in the mesh
  double length = std::numeric_limits<double>::infinity();  ///< of `path` when reached
  /// start, corners, goal when reached; otherwise start ... the reached corner nearest to the goal
  /// (the start when none is nearer), or {start} when the search was stopped.
  std::vector<Vec2> path;
};

/// The goals of a search not yet settled, in a k-d tree with live counts, for the minimum of the
/// heuristic over them: no goal's heuristic is below its straight-line distance, so visiting the
/// nearer boxes first and skipping those no nearer than the least value found gives the exact
/// minimum while evaluating a few goals, not all of them.
class UnsettledGoals {
 public:
  /// Holds `members` (indices into `points`, which must outlive the next reset).
  void reset(const std::vector<Vec2>& points, const std::vector<int>& members);
  void remove(int goal);
  std::size_t size() const { return count_; }
  /// The least value(goal) over the members, and in `argmin` the goal it is at (the lowest index
  /// among equal values); value(goal) must be >= |points[goal] - from|. +infinity and -1 when there
  /// are none.
  template <class Value>
  double minimum(const Vec2& from, Value&& value, int& argmin) const;

 private:
  struct Box {
    Vec2 lo{0.0, 0.0};
    Vec2 hi{0.0, 0.0};
    int begin = 0;  // its goals: order_[begin, end)
    int end = 0;
    int left = -1;  // children; -1 for a leaf
    int right = -1;
    int parent = -1;
    int live = 0;  // goals not removed
  };
  int build(int begin, int end, int parent);

  const std::vector<Vec2>* points_ = nullptr;
  std::vector<int> order_;
  std::vector<Box> nodes_;
  std::vector<char> live_;   // per goal
  std::vector<int> leafOf_;  // per goal: its leaf
  std::size_t count_ = 0;
  mutable std::vector<std::pair<int, double>> stack_;  // minimum()'s scratch
};

template <class Value>
double UnsettledGoals::minimum(const Vec2& from, Value&& value, int& argmin) const {
  // Distances are compared squared: no square roots for the boxes.
  double best = std::numeric_limits<double>::infinity(), bestSquared = best;
  argmin = -1;
  const auto scanLeaf = [&](const Box& leaf) {
    for (int k = leaf.begin; k < leaf.end; ++k) {
      const int g = order_[static_cast<std::size_t>(k)];
      if (!live_[static_cast<std::size_t>(g)] ||
          (from - (*points_)[static_cast<std::size_t>(g)]).squaredNorm() >= bestSquared) {
        continue;
      }
      const double x = value(g);
      if (x < best || (x == best && g < argmin)) {
        best = x;
        bestSquared = x * x;
        argmin = g;
      }
    }
  };
  if (count_ == 0) return best;
  const auto boxSquared = [&](int index) {
    const Box& box = nodes_[static_cast<std::size_t>(index)];
    return (from - from.cwiseMax(box.lo).cwiseMin(box.hi)).squaredNorm();
  };
  // Depth first, the nearer half first; a box no nearer than the best value cannot hold a goal of
  // a smaller value. stack_: boxes to visit with their squared distances.
  stack_.clear();
  stack_.push_back({0, boxSquared(0)});
  while (!stack_.empty()) {
    const auto [index, squared] = stack_.back();
    stack_.pop_back();
    const Box& box = nodes_[static_cast<std::size_t>(index)];
    if (box.live == 0 || squared >= bestSquared) continue;
    if (box.left < 0) {
      scanLeaf(box);
      continue;
    }
    const double toLeft = boxSquared(box.left), toRight = boxSquared(box.right);
    if (toLeft <= toRight) {
      stack_.push_back({box.right, toRight});
      stack_.push_back({box.left, toLeft});
    } else {
      stack_.push_back({box.left, toLeft});
      stack_.push_back({box.right, toRight});
    }
  }
  return best;
}

/// Search workspace over one mesh (O(V + T) memory, reused by every call). Not thread-safe: one
/// per thread; the mesh is shared.
class MeshSearch {
 public:
  /// Whether the straight segment between two points, one of them outside the mesh, is free: the
  /// judge of the band outside the mesh (the planner's exact swept-disc test).
  using BandTest = std::function<bool(const Vec2&, const Vec2&)>;

  /// @param bandReach how far outside the mesh a start or goal may lie (the band's width): such a
  ///        point joins the search through the boundary edges within that distance (`entries`).
  explicit MeshSearch(const NavMesh& mesh, double bandReach = 0.0, BandTest bandTest = nullptr);

  /// Shortest paths from `start` to every goal. A start or goal outside the mesh and farther than
  /// bandReach from it is not reached. A path from a start outside the mesh enters it straight
  /// through a boundary edge; its first segment is NOT checked here (the caller checks it with its
  /// band test). A path to a goal outside the mesh leaves it straight through a boundary edge, on a
  /// last segment the band test accepted. Returns false when `stop` expired during the search
  /// (unsettled goals are not reached).
  bool run(const Vec2& start, const std::vector<Vec2>& goals, const StopCondition& stop,
           std::vector<MeshRoute>& routes);

  /// Nodes generated by the last run (statistics).
  std::size_t generated() const { return nodes_.size(); }

 private:
  struct Node {
    int parent = -1;  // node index; -1 for the nodes seeded at the start
    int root = -1;    // vertex; -1 for the start
    Vec2 left{0.0, 0.0};
    Vec2 right{0.0, 0.0};
    int leftVertex = -1;  // the edge's end vertices; the next triangle holds edge leftVertex -> rightVertex
    int rightVertex = -1;
    int face = -1;   // the triangle the node expands into
    double g = 0.0;  // to the root
    // The root as a chain (NavMesh::chainRun): dir 0, the root alone; +-1, the root and the convex
    // run of its ring after it, the path hugging the ring from the root on. Each end of the
    // interval is seen tangentially from the chain vertex at offset kLeft / kRight, or IS that
    // vertex (onLeft / onRight), its ray then running along the ring edge after it.
    int dir = 0;
    int kLeft = 0;
    int kRight = 0;
    bool onLeft = false;
    bool onRight = false;
    int leave = 0;  // the offset in the parent's chain from which the path reaches this root
  };
  struct Final {
    int goal = -1;
    int node = -1;       // the node whose roots lead here; -1: seen directly from the start
    Vec2 via{0.0, 0.0};  // the last point before the goal: a chain vertex or an end of the interval
    double length = 0.0;
    int leave = 0;  // the offset in the node's chain from which the path goes to `via`
  };
  // A ray through an end of an interval: from a, through b.
  struct Ray {
    Vec2 a;
    Vec2 b;
  };
  struct Entry {
    double f = 0.0;
    std::uint64_t order = 0;
    int index = 0;
    bool final = false;
    int nearest = -1;  // nodes: the goal of the heuristic's minimum in f (-1: none)
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : order > o.order; }
  };

  const Vec2& rootPoint(int root) const;
  const Vec2& chainPoint(const Node& node, int k) const;
  double chainG(const Node& node, int k) const;
  Ray ray(const Node& node, bool left) const;
  // The offset in [lo, hi] of the chain vertex from which q is seen tangentially.
  int tangent(const Node& node, const Vec2& q, int lo, int hi) const;
  // Sets a new node's end (left or right) from the vertex it is (-1: none) or the offset of the
  // ray it lies on (-1: none), else by the tangent search in [lo, hi].
  void classify(Node& node, bool left, int vertex, int rayK, int lo, int hi) const;
  Node rootedAt(int vertex, bool leftTurn, double g, int leave, int parent) const;
  // g plus the heuristic; `nearest` is the goal it was minimised at (-1: none unsettled).
  double priority(const Node& node, int& nearest) const;
  // Root pruning: false when the node's root was reached with a shorter g; records the root's best.
  bool admit(const Node& node, int index);
  void recordChain(const Node& node, int index);
  void push(const Node& node);
  // The successors of node `index` into successors_ (not yet admitted).
  void expand(int index);
  // Expands node `index`, following single successors without the open list (Polyanya's
  // "intermediate pruning"), and queues what branches.
  void process(int index);
  void queueGoals(int index);
  // start, roots (chains walked from their first vertex to the offset left), `last`.
  std::vector<Vec2> route(int node, int leave, const Vec2& last) const;

  void registerGoal(int goal, int face, int edge);
  // True when the segment from `from` (in triangle `face`) to q (beyond its boundary edge `edge`)
  // leaves through that edge and the band test accepts it.
  bool leavesThrough(int face, int edge, const Vec2& from, const Vec2& q) const;

  const NavMesh& mesh_;
  double bandReach_ = 0.0;
  BandTest bandTest_;
  std::vector<std::pair<int, int>> entries_;
  // Per-run state; arrays indexed by vertex or triangle are stamped with run_ instead of cleared.
  Vec2 start_{0.0, 0.0};
  const std::vector<Vec2>* goals_ = nullptr;
  std::uint32_t run_ = 0;
  std::vector<std::uint32_t> rootStamp_;
  std::vector<double> rootG_;
  std::vector<int> rootNode_;
  std::vector<int> rootLeave_;  // the offset of the vertex in rootNode_'s chain
  std::vector<std::uint32_t> faceStamp_;
  std::vector<int> faceGoals_;  // first registration of a triangle's goals
  struct Registration {
    int goal = -1;
    int next = -1;  // the triangle's next registration
    int edge = -1;  // -1: the goal lies in the triangle; else beyond this boundary edge of it
  };
  std::vector<Registration> registrations_;
  std::vector<char> settled_;
  UnsettledGoals unsettled_;  // goals in reach of the mesh not yet settled
  std::vector<Node> nodes_;
  std::vector<Node> successors_;
  std::vector<Final> finals_;
  std::vector<Entry> open_;
  std::uint64_t order_ = 0;
  std::vector<int> located_;
};

}  // namespace planning_detail
}  // namespace rbso
