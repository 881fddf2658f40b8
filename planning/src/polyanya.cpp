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
// Above this many unsettled goals the priority is g plus the distance to the interval (cheap, no
// goal favoured) instead of the minimum of the heuristic over the goals (one evaluation per goal;
// never smaller, so the switch as goals settle only raises priorities). Measured: 100 goals on
// maps/swarm-100-map.yaml 12.7 ms per row with the minimum, 29 ms without; 1,000 goals on
// maps/swarm-1000-map.yaml 5.1 s with it, 1.4 s without.
constexpr std::size_t kHeuristicGoals = 128;
// The stop condition is read every this many pops.
constexpr int kStopCheckPeriod = 256;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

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

MeshSearch::MeshSearch(const NavMesh& mesh, double bandReach, BandTest bandTest)
    : mesh_(mesh),
      bandReach_(bandReach),
      bandTest_(std::move(bandTest)),
      rootStamp_(mesh.points().size(), 0),
      rootG_(mesh.points().size(), kInf),
      rootNode_(mesh.points().size(), -1),
      faceStamp_(mesh.triangles().size(), 0),
      faceGoals_(mesh.triangles().size(), -1) {}

const Vec2& MeshSearch::rootPoint(int root) const {
  return root < 0 ? start_ : mesh_.points()[static_cast<std::size_t>(root)];
}

double MeshSearch::priority(const Node& node) const {
  const Vec2& r = rootPoint(node.root);
  if (unsettled_.size() > kHeuristicGoals) return node.g + distanceToSegment(r, node.left, node.right);
  double h = kInf;
  for (const int goal : unsettled_) {
    h = std::min(h, throughInterval(r, (*goals_)[static_cast<std::size_t>(goal)], node.left, node.right));
  }
  return node.g + (std::isfinite(h) ? h : distanceToSegment(r, node.left, node.right));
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
  return true;
}

void MeshSearch::push(const Node& node) {
  if (node.face < 0 || !admit(node, static_cast<int>(nodes_.size()))) return;
  nodes_.push_back(node);
  open_.push_back({priority(node), order_++, static_cast<int>(nodes_.size() - 1), false, settledCount_});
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
      next.parent = nodes_[static_cast<std::size_t>(index)].parent;
      nodes_[static_cast<std::size_t>(index)] = next;
      continue;
    }
    const int at = static_cast<int>(nodes_.size());
    if (!admit(next, at)) return;
    nodes_.push_back(next);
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
  const Vec2& r = rootPoint(n.root);
  for (int k = faceGoals_[f]; k >= 0; k = registrations_[static_cast<std::size_t>(k)].next) {
    const Registration& reg = registrations_[static_cast<std::size_t>(k)];
    const int goal = reg.goal;
    if (settled_[static_cast<std::size_t>(goal)]) continue;
    const Vec2& q = (*goals_)[static_cast<std::size_t>(goal)];
    Final fin{goal, index, r, 0.0};
    if (r != n.left && r != n.right && orientation(r, n.left, q) > 0) {
      fin.via = n.left;
    } else if (r != n.left && r != n.right && orientation(r, n.right, q) < 0) {
      fin.via = n.right;
    }
    if (reg.edge >= 0 && !leavesThrough(n.face, reg.edge, fin.via, q)) continue;
    fin.length = n.g + (fin.via - r).norm() + (q - fin.via).norm();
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
  const Vec2& r = rootPoint(n.root);
  const Vec2& L = n.left;
  const Vec2& R = n.right;

  // Successors on edge t1-t2 (left end towards t2) and t2-t3 (left end towards t3).
  auto on12 = [&](const Vec2& left, const Vec2& right, int root, double g) {
    successors_.push_back({index, root, left, right, v2, v1, next12, g});
  };
  auto on23 = [&](const Vec2& left, const Vec2& right, int root, double g) {
    successors_.push_back({index, root, left, right, v3, v2, next23, g});
  };
  // Turns happen only round corners, and only taut ones (the obstacle on the inner side).
  const bool turnLeft = L == t3 && mesh_.corner(v3) && mesh_.tautTurn(v3, t3 - r, true);
  const bool turnRight = R == t1 && mesh_.corner(v1) && mesh_.tautTurn(v1, t1 - r, false);
  const double gLeft = n.g + (t3 - r).norm();
  const double gRight = n.g + (t1 - r).norm();

  if (r == L || r == R || orientation(r, L, R) == 0) {
    // The root is on the interval's line: no cone to push; turn round the nearer end if it is a
    // corner, seeing the whole triangle from there.
    const bool left = r == L || (r != R && (L - r).squaredNorm() < (R - r).squaredNorm());
    if (left ? !turnLeft : !turnRight) return;
    const int root = left ? v3 : v1;
    const double g = left ? gLeft : gRight;
    on12(t2, t1, root, g);
    on23(t3, t2, root, g);
    return;
  }
  switch (orientation(r, L, t2)) {
    case 1: {  // the left ray meets t1-t2
      const Vec2 li = onLine(t1, t2, r, L);
      const Vec2 ri = R == t1 ? t1 : onLine(t1, t2, r, R);
      on12(li, ri, n.root, n.g);
      if (turnLeft) {
        on12(t2, li, v3, gLeft);
        on23(t3, t2, v3, gLeft);
      }
      return;
    }
    case 0: {  // the left ray passes through t2
      const Vec2 ri = R == t1 ? t1 : onLine(t1, t2, r, R);
      on12(t2, ri, n.root, n.g);
      if (turnLeft) on23(t3, t2, v3, gLeft);
      return;
    }
    default: {  // the left ray meets t2-t3
      const Vec2 li = L == t3 ? t3 : onLine(t2, t3, r, L);
      switch (orientation(r, R, t2)) {
        case -1: {  // the right ray meets t2-t3 too
          const Vec2 ri = onLine(t2, t3, r, R);
          if (turnRight) {
            on12(t2, t1, v1, gRight);
            on23(ri, t2, v1, gRight);
          }
          on23(li, ri, n.root, n.g);
          return;
        }
        case 0:  // the right ray passes through t2
          if (turnRight) on12(t2, t1, v1, gRight);
          on23(li, t2, n.root, n.g);
          return;
        default: {  // the cone holds t2
          const Vec2 ri = R == t1 ? t1 : onLine(t1, t2, r, R);
          on12(t2, ri, n.root, n.g);
          on23(li, t2, n.root, n.g);
          return;
        }
      }
    }
  }
}

std::vector<Vec2> MeshSearch::route(int node, const Vec2& last) const {
  std::vector<Vec2> reversed{last};
  int previousRoot = -2;
  for (int i = node; i >= 0; i = nodes_[static_cast<std::size_t>(i)].parent) {
    const int root = nodes_[static_cast<std::size_t>(i)].root;
    if (root != previousRoot) reversed.push_back(rootPoint(root));
    previousRoot = root;
  }
  if (previousRoot != -1) reversed.push_back(start_);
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
  unsettled_.clear();
  unsettledSlot_.assign(goals.size(), -1);
  settledCount_ = 0;
  for (MeshRoute& route : routes) route.path = {start};

  mesh_.locate(start, located_);
  const std::vector<int> startFaces = located_;
  std::vector<std::pair<int, int>> startEntries;
  if (startFaces.empty() && bandReach_ > 0.0) mesh_.entries(start, bandReach_, startEntries);
  if (startFaces.empty() && startEntries.empty()) return true;
  std::size_t open = 0;  // goals in reach of the mesh, not yet settled
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const int goal = static_cast<int>(k);
    mesh_.locate(goals[k], located_);
    for (const int f : located_) registerGoal(goal, f, -1);
    bool inReach = !located_.empty();
    if (!inReach && bandReach_ > 0.0) {
      mesh_.entries(goals[k], bandReach_, entries_);
      for (const auto& [f, edge] : entries_) registerGoal(goal, f, edge);
      inReach = !entries_.empty();
    }
    if (inReach) {
      ++open;
      unsettledSlot_[k] = static_cast<int>(unsettled_.size());
      unsettled_.push_back(goal);
    }
  }
  auto settle = [&](const Final& fin) {
    MeshRoute& out = routes[static_cast<std::size_t>(fin.goal)];
    const Vec2& q = goals[static_cast<std::size_t>(fin.goal)];
    out.reached = true;
    out.length = fin.length;
    if (fin.node < 0) {
      out.path = {start};
    } else {
      out.path = route(fin.node, fin.via);
    }
    if (out.path.back() != q) out.path.push_back(q);
    settled_[static_cast<std::size_t>(fin.goal)] = 1;
    --open;
    // Out of the heuristic's minimum (swap with the last).
    const int slot = unsettledSlot_[static_cast<std::size_t>(fin.goal)];
    const int moved = unsettled_.back();
    unsettled_[static_cast<std::size_t>(slot)] = moved;
    unsettledSlot_[static_cast<std::size_t>(moved)] = slot;
    unsettled_.pop_back();
    unsettledSlot_[static_cast<std::size_t>(fin.goal)] = -1;
    ++settledCount_;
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
  while (open > 0 && !open_.empty()) {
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
    if (e.version != settledCount_) {
      // Goals settled since: the priority may have risen; if so, queue the node again.
      const double f = priority(n);
      if (f > e.f) {
        open_.push_back({f, e.order, e.index, false, settledCount_});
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
    if (to >= 0) routes[k].path = route(rootNode_[static_cast<std::size_t>(to)], rootPoint(to));
  }
  return true;
}

}  // namespace planning_detail
}  // namespace rbso
