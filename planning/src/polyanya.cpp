#include "polyanya.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace rbso {
namespace planning_detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Orientation tolerance: the sine of the angle below which three points count as collinear.
constexpr double kCollinear = 1e-12;
// UnsettledGoals: at most this many goals in a leaf of the tree.
constexpr int kLeafGoals = 32;
// The stop condition is read every this many pops.
constexpr int kStopCheckPeriod = 256;

// +1 when c lies left of the ray a -> b, -1 right of it, 0 on its line (up to kCollinear).
int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double z = cross(ab, ac);
  // |z| <= kCollinear |ab| |ac|, compared squared (no square roots on the hot path).
  if (z * z <= kCollinear * kCollinear * ab.squaredNorm() * ac.squaredNorm()) return 0;
  return z > 0.0 ? 1 : -1;
}

// The point of segment [a, b] on the line through r and p (clamped to the segment).
Vec2 onLine(const Vec2& a, const Vec2& b, const Vec2& r, const Vec2& p) {
  const Vec2 d = p - r;
  const double denominator = cross(d, a - b);
  if (denominator == 0.0) return a;
  const double u = std::clamp(cross(d, a - r) / denominator, 0.0, 1.0);
  return a + u * (b - a);
}

double distanceToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

// Mirror image of p in the line through a and b.
Vec2 reflect(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return p;
  const Vec2 foot = a + ((p - a).dot(ab) / len2) * ab;
  return 2.0 * foot - p;
}

// The shortest distance from root r through a point of the interval [left, right] to goal q (the
// Polyanya heuristic): q is mirrored to the far side first when it lies on the root's side.
double throughInterval(const Vec2& r, Vec2 q, const Vec2& left, const Vec2& right) {
  if (r == left || r == right) return (q - r).norm();
  const Vec2 lr = right - left;
  if ((cross(lr, r - left) > 0.0) == (cross(lr, q - left) > 0.0)) q = reflect(q, left, right);
  const int sideLeft = orientation(r, left, q);    // +1: q beyond the left end
  const int sideRight = orientation(r, right, q);  // -1: q beyond the right end
  if (sideLeft > 0) return (left - r).norm() + (q - left).norm();
  if (sideRight < 0) return (right - r).norm() + (q - right).norm();
  return (q - r).norm();
}

}  // namespace

void UnsettledGoals::reset(const std::vector<Vec2>& points, const std::vector<int>& members) {
  points_ = &points;
  order_ = members;
  live_.assign(points.size(), 0);
  leafOf_.assign(points.size(), -1);
  for (const int g : members) live_[static_cast<std::size_t>(g)] = 1;
  count_ = members.size();
  nodes_.clear();
  if (!order_.empty()) build(0, static_cast<int>(order_.size()), -1);
}

int UnsettledGoals::build(int begin, int end, int parent) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Vec2 lo = (*points_)[static_cast<std::size_t>(order_[static_cast<std::size_t>(begin)])], hi = lo;
  for (int k = begin + 1; k < end; ++k) {
    const Vec2& p = (*points_)[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])];
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  int left = -1, right = -1;
  if (end - begin > kLeafGoals) {
    // Halves along the wider side, split at the median (ties by goal index, for a fixed tree).
    const int axis = hi.x() - lo.x() >= hi.y() - lo.y() ? 0 : 1;
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end, [&](int a, int b) {
      const double pa = (*points_)[static_cast<std::size_t>(a)][axis],
                   pb = (*points_)[static_cast<std::size_t>(b)][axis];
      return pa != pb ? pa < pb : a < b;
    });
    left = build(begin, mid, index);
    right = build(mid, end, index);
  } else {
    for (int k = begin; k < end; ++k) {
      leafOf_[static_cast<std::size_t>(order_[static_cast<std::size_t>(k)])] = index;
    }
  }
  nodes_[static_cast<std::size_t>(index)] = {lo, hi, begin, end, left, right, parent, end - begin};
  return index;
}

void UnsettledGoals::remove(int goal) {
  const auto g = static_cast<std::size_t>(goal);
  if (!live_[g]) return;
  live_[g] = 0;
  --count_;
  for (int n = leafOf_[g]; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent) {
    --nodes_[static_cast<std::size_t>(n)].live;
  }
}

MeshSearch::MeshSearch(const NavMesh& mesh, double bandReach, BandTest bandTest)
    : mesh_(mesh),
      bandReach_(bandReach),
      bandTest_(std::move(bandTest)),
      rootStamp_(mesh.points().size(), 0),
      rootG_(mesh.points().size(), kInf),
      rootNode_(mesh.points().size(), -1),
      rootLeave_(mesh.points().size(), 0),
      faceStamp_(mesh.triangles().size(), 0),
      faceGoals_(mesh.triangles().size(), -1) {}

const Vec2& MeshSearch::rootPoint(int root) const {
  return root < 0 ? start_ : mesh_.points()[static_cast<std::size_t>(root)];
}

const Vec2& MeshSearch::chainPoint(const Node& node, int k) const {
  if (k == 0) return rootPoint(node.root);
  return mesh_.points()[static_cast<std::size_t>(mesh_.chainVertex(node.root, node.dir, k))];
}

double MeshSearch::chainG(const Node& node, int k) const {
  return k == 0 ? node.g : node.g + mesh_.chainLength(node.root, node.dir, k);
}

MeshSearch::Ray MeshSearch::ray(const Node& node, bool left) const {
  const Vec2& end = left ? node.left : node.right;
  if (node.dir == 0) return {rootPoint(node.root), end};
  const int k = left ? node.kLeft : node.kRight;
  if (left ? node.onLeft : node.onRight) return {chainPoint(node, k), chainPoint(node, k + 1)};
  return {chainPoint(node, k), end};
}

int MeshSearch::tangent(const Node& node, const Vec2& q, int lo, int hi) const {
  // q lies beyond the ring edge after offset k (on its obstacle side) for k below the answer and
  // not from it on: the edges of a convex run turn one way.
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (node.dir * orientation(chainPoint(node, mid), chainPoint(node, mid + 1), q) < 0) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

void MeshSearch::classify(Node& node, bool left, int vertex, int rayK, int lo, int hi) const {
  int& k = left ? node.kLeft : node.kRight;
  bool& on = left ? node.onLeft : node.onRight;
  k = 0;
  on = false;
  if (node.dir == 0) return;
  if (vertex >= 0) {
    const int j = mesh_.chainOffset(node.root, node.dir, vertex);
    if (j >= 0) {
      k = j;
      on = true;
      return;
    }
  }
  k = rayK >= 0 ? rayK : tangent(node, left ? node.left : node.right, lo, hi);
}

MeshSearch::Node MeshSearch::rootedAt(int vertex, bool leftTurn, double g, int leave, int parent) const {
  Node node;
  node.parent = parent;
  node.root = vertex;
  node.g = g;
  node.leave = leave;
  // A left turn keeps the obstacle on the path's left: the ring against its stored order.
  const int dir = leftTurn ? -1 : 1;
  node.dir = mesh_.chainRun(vertex, dir) > 0 ? dir : 0;
  return node;
}

double MeshSearch::priority(const Node& node, int& nearest) const {
  // A path through the interval leaves the chain at an offset between the ends' offsets, so it is
  // no shorter than the path from the lower one's vertex straight through the interval.
  const int k = std::min(node.kLeft, node.kRight);
  const Vec2& r = chainPoint(node, k);
  const double g = chainG(node, k);
  const double h = unsettled_.minimum(
      r,
      [&](int goal) {
        return throughInterval(r, (*goals_)[static_cast<std::size_t>(goal)], node.left, node.right);
      },
      nearest);
  return g + (std::isfinite(h) ? h : distanceToSegment(r, node.left, node.right));
}

bool MeshSearch::admit(const Node& node, int index) {
  if (node.root < 0) return true;
  const auto v = static_cast<std::size_t>(node.root);
  if (rootStamp_[v] == run_) {
    if (rootG_[v] + mesh_.tolerance() < node.g) return false;  // reached shorter before
    if (node.g >= rootG_[v]) return true;
  }
  rootStamp_[v] = run_;
  rootG_[v] = node.g;
  rootNode_[v] = index;
  rootLeave_[v] = 0;
  return true;
}

void MeshSearch::recordChain(const Node& node, int index) {
  // The chain vertices the interval's ends are seen from are reached too: a root there with a
  // larger g is pruned as if it were a root of its own (as the point search would). (The vertices
  // between them are ends of other nodes of the chain; recording every one costs more than it saves.)
  if (node.dir == 0) return;
  for (const int j : {node.kLeft, node.kRight}) {
    if (j == 0) continue;
    const auto v = static_cast<std::size_t>(mesh_.chainVertex(node.root, node.dir, j));
    const double g = chainG(node, j);
    if (rootStamp_[v] == run_ && rootG_[v] <= g) continue;
    rootStamp_[v] = run_;
    rootG_[v] = g;
    rootNode_[v] = index;
    rootLeave_[v] = j;
  }
}

void MeshSearch::push(const Node& node) {
  if (node.face < 0 || !admit(node, static_cast<int>(nodes_.size()))) return;
  nodes_.push_back(node);
  recordChain(node, static_cast<int>(nodes_.size() - 1));
  int nearest = -1;
  const double f = priority(node, nearest);
  open_.push_back({f, order_++, static_cast<int>(nodes_.size() - 1), false, nearest});
  std::push_heap(open_.begin(), open_.end(), std::greater<>());
}

void MeshSearch::process(int index) {
  for (;;) {
    queueGoals(index);
    expand(index);
    // Keep only the successors that lead somewhere.
    std::size_t live = 0;
    for (const Node& s : successors_) {
      if (s.face >= 0) successors_[live++] = s;
    }
    successors_.resize(live);
    if (successors_.size() != 1) break;
    Node next = successors_.front();
    if (next.root == nodes_[static_cast<std::size_t>(index)].root) {
      // Same root: the node moves on in place (its parent, hence its route, is unchanged).
      Node& here = nodes_[static_cast<std::size_t>(index)];
      const bool offsetsChanged = next.kLeft != here.kLeft || next.kRight != here.kRight;
      next.parent = here.parent;
      here = next;
      if (offsetsChanged) recordChain(next, index);
      continue;
    }
    const int at = static_cast<int>(nodes_.size());
    if (!admit(next, at)) return;
    nodes_.push_back(next);
    recordChain(next, at);
    index = at;
  }
  for (const Node& s : successors_) push(s);
}

bool MeshSearch::leavesThrough(int face, int edge, const Vec2& from, const Vec2& q) const {
  const NavMesh::Triangle& t = mesh_.triangles()[static_cast<std::size_t>(face)];
  const Vec2& a = mesh_.points()[static_cast<std::size_t>(t.v[static_cast<std::size_t>(edge)])];
  const Vec2& b = mesh_.points()[static_cast<std::size_t>(t.v[static_cast<std::size_t>((edge + 1) % 3)])];
  // The segment from -> q (from in the closed triangle, q beyond the edge) must cross the edge
  // itself, not the line beyond its ends; the band test then judges the part outside the mesh.
  if (orientation(from, q, a) * orientation(from, q, b) > 0) return false;
  return !bandTest_ || bandTest_(from, q);
}

void MeshSearch::registerGoal(int goal, int face, int edge) {
  const auto fi = static_cast<std::size_t>(face);
  if (faceStamp_[fi] != run_) {
    faceStamp_[fi] = run_;
    faceGoals_[fi] = -1;
  }
  registrations_.push_back({goal, faceGoals_[fi], edge});
  faceGoals_[fi] = static_cast<int>(registrations_.size() - 1);
}

void MeshSearch::queueGoals(int index) {
  const Node& n = nodes_[static_cast<std::size_t>(index)];
  const auto f = static_cast<std::size_t>(n.face);
  if (faceStamp_[f] != run_) return;
  const Ray left = ray(n, true), right = ray(n, false);
  // A point root on the interval's line sees everything straight.
  const bool flat = n.dir == 0 && (left.a == n.left || left.a == n.right);
  for (int k = faceGoals_[f]; k >= 0; k = registrations_[static_cast<std::size_t>(k)].next) {
    const Registration& reg = registrations_[static_cast<std::size_t>(k)];
    const int goal = reg.goal;
    if (settled_[static_cast<std::size_t>(goal)]) continue;
    const Vec2& q = (*goals_)[static_cast<std::size_t>(goal)];
    Final fin{goal, index, left.a, 0.0, n.kLeft};
    if (!flat && orientation(left.a, left.b, q) > 0) {
      fin.via = n.left;
    } else if (!flat && orientation(right.a, right.b, q) < 0) {
      fin.via = n.right;
      fin.leave = n.kRight;
    } else {
      fin.leave = n.dir == 0 ? 0 : tangent(n, q, std::min(n.kLeft, n.kRight), std::max(n.kLeft, n.kRight));
      fin.via = chainPoint(n, fin.leave);
    }
    if (reg.edge >= 0 && !leavesThrough(n.face, reg.edge, fin.via, q)) continue;
    const Vec2& from = chainPoint(n, fin.leave);
    fin.length = chainG(n, fin.leave) + (fin.via - from).norm() + (q - fin.via).norm();
    finals_.push_back(fin);
    open_.push_back({fin.length, order_++, static_cast<int>(finals_.size() - 1), true});
    std::push_heap(open_.begin(), open_.end(), std::greater<>());
  }
}

void MeshSearch::expand(int index) {
  successors_.clear();
  const Node n = nodes_[static_cast<std::size_t>(index)];
  const auto& points = mesh_.points();
  const NavMesh::Triangle& t = mesh_.triangles()[static_cast<std::size_t>(n.face)];
  int k = 0;
  while (k < 3 && !(t.v[static_cast<std::size_t>(k)] == n.leftVertex &&
                    t.v[static_cast<std::size_t>((k + 1) % 3)] == n.rightVertex)) {
    ++k;
  }
  if (k == 3) return;  // cannot happen for a consistent mesh
  // Seen from the root: t3 the left end of the entry edge, t1 its right end, t2 beyond.
  const int e12 = (k + 1) % 3, e23 = (k + 2) % 3;
  const int v3 = n.leftVertex, v1 = n.rightVertex, v2 = t.v[static_cast<std::size_t>(e23)];
  const Vec2& t1 = points[static_cast<std::size_t>(v1)];
  const Vec2& t2 = points[static_cast<std::size_t>(v2)];
  const Vec2& t3 = points[static_cast<std::size_t>(v3)];
  const int next12 = t.next[static_cast<std::size_t>(e12)];
  const int next23 = t.next[static_cast<std::size_t>(e23)];
  const Vec2& L = n.left;
  const Vec2& R = n.right;
  const Ray lr = ray(n, true), rr = ray(n, false);
  const int lo = std::min(n.kLeft, n.kRight), hi = std::max(n.kLeft, n.kRight);

  // An end of a successor: its point, the mesh vertex it is (-1: none) and the offset of the ray
  // it lies on (-1: none; found by the tangent search).
  struct End {
    Vec2 p;
    int vertex;
    int rayK;
  };
  // A successor on edge t1-t2 (left end towards t2) or t2-t3 (left end towards t3) with the root
  // of `base` (this node's, or a new one).
  auto add = [&](const Node& base, bool on12, const End& left, const End& right, int from, int to) {
    Node s = base;
    s.parent = index;
    s.left = left.p;
    s.right = right.p;
    s.leftVertex = on12 ? v2 : v3;
    s.rightVertex = on12 ? v1 : v2;
    s.face = on12 ? next12 : next23;
    if (s.face < 0) return;
    classify(s, true, left.vertex, left.rayK, from, to);
    classify(s, false, right.vertex, right.rayK, from, to);
    successors_.push_back(s);
  };
  auto same = [&](bool on12, const End& left, const End& right) { add(n, on12, left, right, lo, hi); };
  // Turns happen only round corners, and only taut ones (the obstacle on the inner side); a chain's
  // own vertices need none (its rays already run along the ring).
  const bool turnLeft = L == t3 && !n.onLeft && mesh_.corner(v3) && mesh_.tautTurn(v3, t3 - lr.a, true);
  const bool turnRight = R == t1 && !n.onRight && mesh_.corner(v1) && mesh_.tautTurn(v1, t1 - rr.a, false);
  auto turned = [&](bool left) {
    return left ? rootedAt(v3, true, chainG(n, n.kLeft) + (t3 - lr.a).norm(), n.kLeft, index)
                : rootedAt(v1, false, chainG(n, n.kRight) + (t1 - rr.a).norm(), n.kRight, index);
  };
  auto fresh = [&](const Node& root, bool on12, const End& left, const End& right) {
    add(root, on12, left, right, 0, root.dir == 0 ? 0 : mesh_.chainRun(root.root, root.dir));
  };
  const End T1{t1, v1, -1}, T2{t2, v2, -1}, T3{t3, v3, -1};

  if (n.dir == 0 && (lr.a == L || lr.a == R || orientation(lr.a, L, R) == 0)) {
    // A point root on the interval's line: no cone to push; turn round the nearer end if it is a
    // corner, seeing the whole triangle from there.
    const Vec2& r = lr.a;
    const bool left = r == L || (r != R && (L - r).squaredNorm() < (R - r).squaredNorm());
    if (left ? !turnLeft : !turnRight) return;
    const Node root = turned(left);
    fresh(root, true, T2, T1);
    fresh(root, false, T3, T2);
    return;
  }
  // Where t2 lies from each ray. A chain's ray along a ring edge can start at an end of the entry
  // edge (that vertex is the chain's: onLeft, onRight). It then leaves the triangle at once, and
  // the whole triangle lies on the cone's side: the triangle's angle there is inside the free
  // angle, which the ring edge bounds, and may reach past the ray's line behind the vertex (a
  // side test against the line would then put t2 on the wrong side).
  const int leftSide = n.onLeft && lr.a == t3 ? -1 : orientation(lr.a, lr.b, t2);
  const int rightSide = n.onRight && rr.a == t1 ? 1 : orientation(rr.a, rr.b, t2);
  switch (leftSide) {
    case 1: {  // the left ray meets t1-t2
      const End li{onLine(t1, t2, lr.a, lr.b), -1, n.kLeft};
      const End ri = R == t1 ? End{t1, v1, n.kRight} : End{onLine(t1, t2, rr.a, rr.b), -1, n.kRight};
      same(true, li, ri);
      if (turnLeft) {
        const Node root = turned(true);
        fresh(root, true, T2, {li.p, -1, 0});
        fresh(root, false, T3, T2);
      }
      return;
    }
    case 0: {  // the left ray passes through t2
      const End ri = R == t1 ? End{t1, v1, n.kRight} : End{onLine(t1, t2, rr.a, rr.b), -1, n.kRight};
      same(true, {t2, v2, n.kLeft}, ri);
      if (turnLeft) fresh(turned(true), false, T3, {t2, v2, 0});
      return;
    }
    default: {  // the left ray meets t2-t3
      const End li = L == t3 ? End{t3, v3, n.kLeft} : End{onLine(t2, t3, lr.a, lr.b), -1, n.kLeft};
      switch (rightSide) {
        case -1: {  // the right ray meets t2-t3 too
          const End ri{onLine(t2, t3, rr.a, rr.b), -1, n.kRight};
          if (turnRight) {
            const Node root = turned(false);
            fresh(root, true, T2, T1);
            fresh(root, false, {ri.p, -1, 0}, T2);
          }
          same(false, li, ri);
          return;
        }
        case 0:  // the right ray passes through t2
          if (turnRight) fresh(turned(false), true, {t2, v2, 0}, T1);
          same(false, li, {t2, v2, n.kRight});
          return;
        default: {  // the cone holds t2
          const End ri = R == t1 ? End{t1, v1, n.kRight} : End{onLine(t1, t2, rr.a, rr.b), -1, n.kRight};
          same(true, T2, ri);
          same(false, li, T2);
          return;
        }
      }
    }
  }
}

std::vector<Vec2> MeshSearch::route(int node, int leave, const Vec2& last) const {
  std::vector<Vec2> reversed{last};
  int k = leave;
  for (int i = node; i >= 0;) {
    const Node& n = nodes_[static_cast<std::size_t>(i)];
    for (int j = k; j >= 0; --j) reversed.push_back(chainPoint(n, j));
    // Up to the first node with this root: it knows where the path reached the root from.
    int first = i;
    while (nodes_[static_cast<std::size_t>(first)].parent >= 0 &&
           nodes_[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(first)].parent)].root == n.root) {
      first = nodes_[static_cast<std::size_t>(first)].parent;
    }
    k = nodes_[static_cast<std::size_t>(first)].leave;
    if (nodes_[static_cast<std::size_t>(first)].parent < 0 && n.root != -1) reversed.push_back(start_);
    i = nodes_[static_cast<std::size_t>(first)].parent;
  }
  std::vector<Vec2> path;
  for (auto it = reversed.rbegin(); it != reversed.rend(); ++it) {
    if (path.empty() || *it != path.back()) path.push_back(*it);
  }
  return path;
}

bool MeshSearch::run(const Vec2& start, const std::vector<Vec2>& goals, const StopCondition& stop,
                     std::vector<MeshRoute>& routes) {
  ++run_;
  start_ = start;
  goals_ = &goals;
  nodes_.clear();
  finals_.clear();
  open_.clear();
  registrations_.clear();
  order_ = 0;
  routes.assign(goals.size(), MeshRoute{});
  settled_.assign(goals.size(), 0);
  for (MeshRoute& route : routes) route.path = {start};

  mesh_.locate(start, located_);
  const std::vector<int> startFaces = located_;
  std::vector<std::pair<int, int>> startEntries;
  if (startFaces.empty() && bandReach_ > 0.0) mesh_.entries(start, bandReach_, startEntries);
  if (startFaces.empty() && startEntries.empty()) return true;
  std::vector<int> inReach;  // goals in reach of the mesh
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const int goal = static_cast<int>(k);
    mesh_.locate(goals[k], located_);
    for (const int f : located_) registerGoal(goal, f, -1);
    bool reachable = !located_.empty();
    if (!reachable && bandReach_ > 0.0) {
      mesh_.entries(goals[k], bandReach_, entries_);
      for (const auto& [f, edge] : entries_) registerGoal(goal, f, edge);
      reachable = !entries_.empty();
    }
    if (reachable) inReach.push_back(goal);
  }
  unsettled_.reset(goals, inReach);
  auto settle = [&](const Final& fin) {
    MeshRoute& out = routes[static_cast<std::size_t>(fin.goal)];
    const Vec2& q = goals[static_cast<std::size_t>(fin.goal)];
    out.reached = true;
    out.length = fin.length;
    if (fin.node < 0) {
      out.path = {start};
    } else {
      out.path = route(fin.node, fin.leave, fin.via);
    }
    if (out.path.back() != q) out.path.push_back(q);
    settled_[static_cast<std::size_t>(fin.goal)] = 1;
    unsettled_.remove(fin.goal);
  };

  // Goals in a triangle of the start are seen directly; the start's triangles seed the search with
  // their other edges (a start on an edge or a vertex lies in several).
  for (const int f : startFaces) {
    const auto fi = static_cast<std::size_t>(f);
    if (faceStamp_[fi] == run_) {
      for (int k = faceGoals_[fi]; k >= 0; k = registrations_[static_cast<std::size_t>(k)].next) {
        const Registration& reg = registrations_[static_cast<std::size_t>(k)];
        if (settled_[static_cast<std::size_t>(reg.goal)]) continue;
        const Vec2& q = goals[static_cast<std::size_t>(reg.goal)];
        if (reg.edge >= 0 && !leavesThrough(f, reg.edge, start, q)) continue;
        settle({reg.goal, -1, start, (q - start).norm()});
      }
    }
  }
  // A start in the band enters through the boundary edges near it: each a node whose root (the
  // start) lies beyond the edge, expanding into the edge's triangle.
  for (const auto& [f, i] : startEntries) {
    const NavMesh::Triangle& t = mesh_.triangles()[static_cast<std::size_t>(f)];
    const int a = t.v[static_cast<std::size_t>(i)], b = t.v[static_cast<std::size_t>((i + 1) % 3)];
    push({-1, -1, mesh_.points()[static_cast<std::size_t>(a)], mesh_.points()[static_cast<std::size_t>(b)], a,
          b, f, 0.0});
  }
  for (const int f : startFaces) {
    const NavMesh::Triangle& t = mesh_.triangles()[static_cast<std::size_t>(f)];
    for (int i = 0; i < 3; ++i) {
      const int a = t.v[static_cast<std::size_t>(i)], b = t.v[static_cast<std::size_t>((i + 1) % 3)];
      const Vec2& pa = mesh_.points()[static_cast<std::size_t>(a)];
      const Vec2& pb = mesh_.points()[static_cast<std::size_t>(b)];
      if (distanceToSegment(start, pa, pb) <= mesh_.tolerance()) continue;  // the start is on it
      push({-1, -1, pb, pa, b, a, t.next[static_cast<std::size_t>(i)], 0.0});
    }
  }

  int pops = 0;
  while (unsettled_.size() > 0 && !open_.empty()) {
    if (++pops % kStopCheckPeriod == 0 && stop.expired()) {
      for (std::size_t k = 0; k < goals.size(); ++k) {
        if (!settled_[k]) routes[k] = MeshRoute{false, kInf, {start}};
      }
      return false;
    }
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const Entry e = open_.back();
    open_.pop_back();
    if (e.final) {
      const Final fin = finals_[static_cast<std::size_t>(e.index)];
      if (!settled_[static_cast<std::size_t>(fin.goal)]) settle(fin);
      continue;
    }
    const Node& n = nodes_[static_cast<std::size_t>(e.index)];
    if (n.root >= 0 && rootG_[static_cast<std::size_t>(n.root)] + mesh_.tolerance() < n.g) continue;
    if (e.nearest >= 0 && settled_[static_cast<std::size_t>(e.nearest)]) {
      // The goal of the heuristic's minimum has settled: the priority may have risen (the others'
      // settling cannot change it); if so, queue the node again.
      int nearest = -1;
      const double f = priority(n, nearest);
      if (f > e.f) {
        open_.push_back({f, e.order, e.index, false, nearest});
        std::push_heap(open_.begin(), open_.end(), std::greater<>());
        continue;
      }
    }
    process(e.index);
  }

  // Not reached: lead to the reached corner nearest to the goal (ties: the shorter route).
  for (std::size_t k = 0; k < goals.size(); ++k) {
    if (settled_[k]) continue;
    const Vec2& q = goals[k];
    double nearest = (q - start).norm(), best = 0.0;
    int to = -1;
    for (std::size_t v = 0; v < rootStamp_.size(); ++v) {
      if (rootStamp_[v] != run_) continue;
      const double d = (q - mesh_.points()[v]).norm();
      if (d < nearest || (d == nearest && to >= 0 && rootG_[v] < best)) {
        nearest = d;
        best = rootG_[v];
        to = static_cast<int>(v);
      }
    }
    if (to >= 0)
      routes[k].path =
          route(rootNode_[static_cast<std::size_t>(to)], rootLeave_[static_cast<std::size_t>(to)],
                mesh_.points()[static_cast<std::size_t>(to)]);
  }
  return true;
}

}  // namespace planning_detail
}  // namespace rbso
