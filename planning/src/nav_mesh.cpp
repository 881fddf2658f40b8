#include "nav_mesh.hpp"

#include "box_grid.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/property_map.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <functional>
#include <utility>

namespace rbso {
namespace planning_detail {
namespace {

struct FaceInfo {
  int nesting = -1;  // constraints crossed from the outside; odd: inside the free space
  int id = -1;       // index into NavMesh::triangles_ (free faces only)
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// The group of coinciding ring points a vertex stands for (-1: created by CGAL where constraints
// cross), then its id in NavMesh::points_.
struct VertexInfo {
  int group = -1;
  int id = -1;
};
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact predicates: the rings never cross (they bound a valid Boost.Geometry multipolygon), but two
// may touch, and the CDT must not fail on such input.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
// Without the Delaunay flips: for tests that the search does not depend on the triangulation.
using Ct = CGAL::Constrained_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using FaceHandle = Tds::Face_handle;

// Marks the faces reachable from `start` without crossing a constraint with `level`, collecting
// the constrained edges on the way (CGAL's "polygon with holes" recipe).
template <class Tri>
void markDomain(Tri& cdt, FaceHandle start, int level, std::deque<typename Tri::Edge>& border) {
  if (start->info().nesting != -1) return;
  std::deque<FaceHandle> queue{start};
  while (!queue.empty()) {
    const FaceHandle f = queue.front();
    queue.pop_front();
    if (f->info().nesting != -1) continue;
    f->info().nesting = level;
    for (int i = 0; i < 3; ++i) {
      const FaceHandle n = f->neighbor(i);
      if (n->info().nesting != -1) continue;
      if (cdt.is_constrained(typename Tri::Edge(f, i))) {
        border.emplace_back(f, i);
      } else {
        queue.push_back(n);
      }
    }
  }
}

// Inserts the points and then the constraints, as CGAL's insert_constraints(points, indices) does,
// but in a spatial sort with the middle policy: the median policy it uses partitions with
// nth_element, twice the time (6.7 against 3.4 ms for lak303d's 44,000 points). The order does not
// change the triangulation (CGAL's constrained Delaunay triangulation breaks cocircular ties by
// symbolic perturbation, so it is unique): the same mesh, triangle for triangle, on every map of
// the geodesic benchmark (checked when this was written).
template <class Tri>
void triangulate(Tri& cdt, const std::vector<Kernel::Point_2>& points,
                 const std::vector<std::pair<std::size_t, std::size_t>>& edges) {
  std::vector<std::size_t> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  CGAL::Spatial_sort_traits_adapter_2<Kernel, CGAL::Pointer_property_map<Kernel::Point_2>::const_type> traits(
      CGAL::make_property_map(points));
  CGAL::spatial_sort(order.begin(), order.end(), traits, CGAL::Hilbert_sort_middle_policy());
  std::vector<typename Tri::Vertex_handle> vertex(points.size());
  FaceHandle hint;
  for (const std::size_t i : order) {
    vertex[i] = cdt.insert(points[i], hint);
    hint = vertex[i]->face();
  }
  for (const auto& [a, b] : edges) {
    if (vertex[a] != vertex[b]) cdt.insert_constraint(vertex[a], vertex[b]);
  }
}

}  // namespace

// The triangles' boxes, padded by the tolerance, on a uniform grid (box_grid.hpp).
struct NavMesh::Index {
  std::vector<std::pair<Vec2, Vec2>> boxes;  // per triangle: lower and upper corner
  std::optional<BoxGrid> grid;

  // The triangles whose box meets the closed box [lo, hi], ascending.
  void meeting(const Vec2& lo, const Vec2& hi, std::vector<int>& out) const {
    grid->meeting(
        lo, hi, [this](int id) { return boxes[static_cast<std::size_t>(id)]; }, out);
  }
};

NavMesh::NavMesh(const FreeSpace& space, Triangulation kind)
    : index_(std::make_unique<Index>()), tolerance_(space.tolerance()) {
  if (kind == Triangulation::ConstrainedDelaunay) {
    build<Cdt>(space);
  } else {
    build<Ct>(space);
  }
}

template <class Tri>
void NavMesh::build(const FreeSpace& space) {
  // Every ring point, the ring edges as index pairs; CGAL inserts them in one spatially sorted
  // batch and merges points that coincide (rings may touch).
  std::vector<Kernel::Point_2> ringPoints;
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<std::pair<std::size_t, std::size_t>> rings;  // first point, count
  std::size_t total = 0;
  for (const auto& ring : space.rings()) total += ring.size();
  ringPoints.reserve(total);
  edges.reserve(total);
  for (const auto& ring : space.rings()) {
    const std::size_t n = ring.size();
    if (n < 3) continue;
    const std::size_t first = ringPoints.size();
    rings.emplace_back(first, n);
    for (std::size_t i = 0; i < n; ++i) {
      ringPoints.emplace_back(ring[i].x(), ring[i].y());
      if (ring[i] != ring[(i + 1) % n]) edges.emplace_back(first + i, first + (i + 1) % n);
    }
  }
  const std::size_t count = ringPoints.size();
  // Two independent parts at a time on the thread budget for large meshes (for small ones a thread
  // costs more than it saves); each part writes its own members, so the mesh is the same.
  const std::size_t threads = count >= kParallelPoints ? workerCount(0) : 1;

  // While CGAL triangulates: per ring point its bend flag, exterior angle and ring neighbours, and
  // the groups of coinciding ring points (rings may touch), found by sorting: per group the bend
  // flag (a merged point bends when any of its occurrences does), ring neighbours and the number of
  // occurrences.
  struct Occurrence {
    bool bend = false;
    int count = 0;
    std::array<Vec2, 2> neighbours{};
    int id = -1;
  };
  struct Keyed {  // a ring point by value, for a cache-friendly sort
    double x, y;
    std::size_t index;
    bool operator<(const Keyed& o) const { return x != o.x ? x < o.x : y < o.y; }
  };
  std::vector<char> bends(count);
  std::vector<double> turning(count);  // exterior angle, > 0 for a right turn
  std::vector<int> group(count);
  std::vector<Occurrence> groups;
  std::vector<Keyed> groupPoint;  // one per group, ascending
  Tri cdt;
  parallelInvoke(
      threads, [&] { triangulate(cdt, ringPoints, edges); },  // CGAL merges the points that coincide
      [&] {
        auto at = [&](std::size_t k) { return Vec2(ringPoints[k].x(), ringPoints[k].y()); };
        std::vector<std::array<Vec2, 2>> neighbours(count);
        for (const auto& [first, n] : rings) {
          for (std::size_t i = 0; i < n; ++i) {
            const Vec2 prev = at(first + (i + n - 1) % n), here = at(first + i),
                       next = at(first + (i + 1) % n);
            // A shortest path bends only where the boundary turns away from the free space (a right
            // turn: the free angle exceeds 180 degrees); nearly straight counts too.
            const Vec2 in = here - prev, out = next - here;
            bends[first + i] = cross(in, out) <= 1e-9 * in.norm() * out.norm() ? 1 : 0;
            turning[first + i] = std::atan2(-cross(in, out), in.dot(out));
            neighbours[first + i] = {prev, next};
          }
        }
        std::vector<Keyed> sorted(count);
        for (std::size_t i = 0; i < count; ++i) sorted[i] = {ringPoints[i].x(), ringPoints[i].y(), i};
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t k = 0; k < count; ++k) {
          const std::size_t i = sorted[k].index;
          if (k == 0 || sorted[k - 1] < sorted[k]) {
            groupPoint.push_back(sorted[k]);
            groups.emplace_back();
          }
          group[i] = static_cast<int>(groups.size() - 1);
          Occurrence& o = groups.back();
          o.bend = o.bend || bends[i] != 0;
          ++o.count;
          o.neighbours = neighbours[i];
        }
      });
  parallelInvoke(
      threads,
      [&] {
        // Each vertex's group, by binary search among the groups' points (sorted by coordinates); a
        // vertex CGAL created where constraints cross matches none and keeps group -1.
        for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
          const Keyed p{v->point().x(), v->point().y(), 0};
          const auto at = std::lower_bound(groupPoint.begin(), groupPoint.end(), p);
          if (at != groupPoint.end() && !(p < *at))
            v->info().group = static_cast<int>(at - groupPoint.begin());
        }
      },
      [&] {
        // The faces' nesting (the vertices' info, written meanwhile, is not read here).
        for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = -1;
        std::deque<typename Tri::Edge> border;
        markDomain(cdt, cdt.infinite_face(), 0, border);
        while (!border.empty()) {
          const typename Tri::Edge e = border.front();
          border.pop_front();
          const FaceHandle n = e.first->neighbor(e.second);
          if (n->info().nesting == -1) markDomain(cdt, n, e.first->info().nesting + 1, border);
        }
      });
  // Vertex ids in the triangulation's (deterministic) order.
  const auto vertices = static_cast<std::size_t>(cdt.number_of_vertices());
  points_.reserve(vertices);
  corner_.reserve(vertices);
  touching_.reserve(vertices);
  ringNeighbours_.reserve(vertices);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    v->info().id = static_cast<int>(points_.size());
    points_.emplace_back(v->point().x(), v->point().y());
    // A vertex CGAL created where two constraints cross lies on the boundary: keep it as a corner
    // that allows every turn.
    const int g = v->info().group;
    Occurrence* o = g >= 0 ? &groups[static_cast<std::size_t>(g)] : nullptr;
    if (o) o->id = v->info().id;
    corner_.push_back(!o || o->bend ? 1 : 0);
    touching_.push_back(!o || o->count > 1 ? 1 : 0);
    ringNeighbours_.push_back(o ? o->neighbours : std::array<Vec2, 2>{});
  }

  parallelInvoke(
      threads,
      [&] {
        // Rings as vertex ids, for the chains, each stored twice over (so that walking k < n steps
        // either way from a vertex in the first copy needs no wrap-around), with prefix sums of the
        // edge lengths over both copies. A vertex on several rings (or twice on one) gets no slot
        // and no chain.
        loopIds_.reserve(2 * count);
        loopLength_.reserve(2 * count + rings.size());
        slot_.assign(points_.size(), ChainSlot{});
        runForward_.assign(points_.size(), 0);
        runBackward_.assign(points_.size(), 0);
        for (std::size_t r = 0; r < rings.size(); ++r) {
          const auto [first, n] = rings[r];
          const int ids = static_cast<int>(loopIds_.size()), lengths = static_cast<int>(loopLength_.size());
          for (std::size_t i = 0; i < n; ++i) {
            const Occurrence& o = groups[static_cast<std::size_t>(group[first + i])];
            loopIds_.push_back(o.id);
            if (o.count == 1) {
              slot_[static_cast<std::size_t>(o.id)] = {static_cast<int>(r), static_cast<int>(i),
                                                       static_cast<int>(n), ids + static_cast<int>(i),
                                                       lengths + static_cast<int>(i)};
            }
          }
          loopIds_.insert(loopIds_.end(), loopIds_.begin() + ids,
                          loopIds_.begin() + ids + static_cast<int>(n));
          loopLength_.push_back(0.0);
          for (std::size_t i = 0; i < 2 * n; ++i) {
            const Kernel::Point_2& p = ringPoints[first + i % n];
            const Kernel::Point_2& q = ringPoints[first + (i + 1) % n];
            const double dx = q.x() - p.x(), dy = q.y() - p.y();
            loopLength_.push_back(loopLength_.back() + std::sqrt(dx * dx + dy * dy));
          }
          // Chain runs: the bend vertices after each vertex, in each direction, while the turning
          // after it stays within kChainTurning (see the header). Per direction, a window (i, end]
          // of steps from position i (both ends move forward only, so O(n) per ring) holding
          // chainable bends.
          const int size = static_cast<int>(n);
          std::vector<char> ok(n);  // a chainable bend vertex (only this ring's slots decide it)
          for (std::size_t i = 0; i < n; ++i) {
            ok[i] = bends[first + i] != 0 && slot_[static_cast<std::size_t>(loopIds_[ids + i])].ring >= 0;
          }
          for (const int dir : {1, -1}) {
            auto position = [&](int step) {
              return static_cast<std::size_t>(((dir * step) % size + size) % size);
            };
            std::vector<int>& runs = dir > 0 ? runForward_ : runBackward_;
            int end = 0;
            double turned = 0.0;  // over the window
            for (int i = 0; i < size; ++i) {
              if (end < i) {
                end = i;
                turned = 0.0;
              }
              while (end + 1 <= i + size - 2 && ok[position(end + 1)] &&
                     turned + turning[first + position(end + 1)] <= kChainTurning) {
                ++end;
                turned += turning[first + position(end)];
              }
              const int v = loopIds_[ids + position(i)];
              if (slot_[static_cast<std::size_t>(v)].ring >= 0) runs[static_cast<std::size_t>(v)] = end - i;
              if (end >= i + 1) turned -= turning[first + position(i + 1)];
            }
          }
        }
      },
      [&] {
        // The free triangles with their neighbours across open edges, and their boxes' grid.
        int free = 0;
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
          if (f->info().nesting % 2 == 1) f->info().id = free++;
        }
        triangles_.resize(static_cast<std::size_t>(free));
        std::vector<std::pair<Vec2, Vec2>>& boxes = index_->boxes;
        boxes.resize(triangles_.size());
        for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
          const int id = f->info().id;
          if (id < 0) continue;
          Triangle& t = triangles_[static_cast<std::size_t>(id)];
          Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
          for (int i = 0; i < 3; ++i) {
            t.v[static_cast<std::size_t>(i)] = f->vertex(i)->info().id;
            // Edge i runs from vertex i to vertex i + 1: CGAL's edge opposite vertex i + 2.
            const int opposite = (i + 2) % 3;
            const FaceHandle n = f->neighbor(opposite);
            const bool open = !cdt.is_constrained(typename Tri::Edge(f, opposite)) && !cdt.is_infinite(n) &&
                              n->info().id >= 0;
            t.next[static_cast<std::size_t>(i)] = open ? n->info().id : -1;
            const Vec2& p = points_[static_cast<std::size_t>(t.v[static_cast<std::size_t>(i)])];
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
          }
          const Vec2 pad = Vec2::Constant(tolerance_);
          boxes[static_cast<std::size_t>(id)] = {lo - pad, hi + pad};
        }
        index_->grid.emplace(boxes, tolerance_, 4.0);  // point location and band entries
      });
}

NavMesh::~NavMesh() = default;

int NavMesh::chainVertex(int v, int dir, int k) const {
  const ChainSlot& at = slot_[static_cast<std::size_t>(v)];
  return loopIds_[static_cast<std::size_t>(at.ids + (dir > 0 ? k : at.n - k))];
}

double NavMesh::chainLength(int v, int dir, int k) const {
  const ChainSlot& at = slot_[static_cast<std::size_t>(v)];
  const double* prefix = loopLength_.data() + at.lengths;  // prefix[j] - prefix[0]: v to j steps on
  return dir > 0 ? prefix[k] - prefix[0] : prefix[at.n] - prefix[at.n - k];
}

int NavMesh::chainOffset(int v, int dir, int w) const {
  const ChainSlot& a = slot_[static_cast<std::size_t>(v)];
  const ChainSlot& b = slot_[static_cast<std::size_t>(w)];
  if (a.ring < 0 || b.ring != a.ring) return -1;
  int k = dir > 0 ? b.pos - a.pos : a.pos - b.pos;
  if (k < 0) k += a.n;
  return k <= chainRun(v, dir) ? k : -1;
}

bool NavMesh::tautTurn(int v, const Vec2& direction, bool left) const {
  const auto i = static_cast<std::size_t>(v);
  if (touching_[i]) return true;
  const Vec2& p = points_[i];
  // The obstacle's wedge at a corner spans less than 180 degrees between the two ring edges, so it
  // reaches the inner side of the turn iff one of its edges does (up to a small tolerance).
  for (const Vec2& q : ringNeighbours_[i]) {
    const Vec2 e = q - p;
    const double c = cross(direction, e);
    // Within a sine of 1e-9 of the line counts as the inner side (compared squared).
    if (left ? c > 0.0 : c < 0.0) return true;
    if (c * c <= 1e-18 * direction.squaredNorm() * e.squaredNorm()) return true;
  }
  return false;
}

void NavMesh::entries(const Vec2& p, double reach, std::vector<std::pair<int, int>>& out) const {
  out.clear();
  std::vector<int> near;
  index_->meeting(p - Vec2(reach, reach), p + Vec2(reach, reach), near);
  for (const int id : near) {
    const Triangle& t = triangles_[static_cast<std::size_t>(id)];
    for (int i = 0; i < 3; ++i) {
      if (t.next[static_cast<std::size_t>(i)] >= 0) continue;
      const Vec2& a = points_[static_cast<std::size_t>(t.v[static_cast<std::size_t>(i)])];
      const Vec2& b = points_[static_cast<std::size_t>(t.v[static_cast<std::size_t>((i + 1) % 3)])];
      const Vec2 ab = b - a;
      const double len2 = ab.squaredNorm();
      if (len2 == 0.0 || cross(ab, p - a) >= 0.0) continue;  // not beyond the edge
      const double u = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
      if ((a + u * ab - p).norm() <= reach) out.emplace_back(id, i);  // ascending, as `near` is
    }
  }
}

void NavMesh::locate(const Vec2& p, std::vector<int>& out) const {
  out.clear();
  std::vector<int> near;
  index_->meeting(p, p, near);
  for (const int id : near) {
    const Triangle& t = triangles_[static_cast<std::size_t>(id)];
    bool inside = true;
    for (int i = 0; i < 3 && inside; ++i) {
      const Vec2& a = points_[static_cast<std::size_t>(t.v[static_cast<std::size_t>(i)])];
      const Vec2& b = points_[static_cast<std::size_t>(t.v[static_cast<std::size_t>((i + 1) % 3)])];
      // Left of (or on) edge a -> b, up to the tolerance measured as a distance from its line.
      inside = cross(b - a, p - a) >= -tolerance_ * (b - a).norm();
    }
    if (inside) out.push_back(id);
  }
}

}  // namespace planning_detail
}  // namespace rbso
