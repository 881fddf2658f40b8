#include "rbso/planning/free_space.hpp"

#include "box_grid.hpp"
#include "polygon_union.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"

#include <boost/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <variant>

namespace bg = boost::geometry;

namespace rbso {
namespace {

using planning_detail::BgMulti;
using planning_detail::BgPoint;
using planning_detail::BgPolygon;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Margin added to the offset, relative to the coordinate scale. Boost 1.74's overlay (union,
// difference) rescales coordinates to an integer grid for robustness, which moves the intersection
// points it creates by up to about 5e-8 of the scale (measured); the margin is 20 times that. (Without
// the rescaling, BOOST_GEOMETRY_NO_ROBUSTNESS, the points are exact but the topology fails on
// grown concave polygons next to other obstacles.)
constexpr double kRelativeMargin = 1e-6;
// Tolerance of the queries (points closer than this coincide), relative to the coordinate scale.
constexpr double kRelativeTolerance = 1e-10;
// Relative tolerance on the sine of an angle (parallel edges, directions along an edge).
constexpr double kAngleTolerance = 1e-10;

BgPoint toBg(const Vec2& v) { return BgPoint(v.x(), v.y()); }
Vec2 fromBg(const BgPoint& p) { return {bg::get<0>(p), bg::get<1>(p)}; }
bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

double signedArea(const std::vector<Vec2>& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
  return 0.5 * twice;
}

// The regular n-gon (n a multiple of 4) of circumradius rho centred at the origin, counter-clockwise,
// its vertices at angles (j + 1/2) 2 pi / n so that four of its edges are axis-aligned. Built from
// the first quadrant by exact quarter turns, so it is exactly symmetric.
std::vector<Vec2> regularPolygon(int n, double rho) {
  const int quarter = n / 4;
  std::vector<Vec2> first;
  for (int j = 0; j < quarter; ++j) {
    const double a = (j + 0.5) * 2.0 * kPi / n;
    first.emplace_back(rho * std::cos(a), rho * std::sin(a));
  }
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int q = 0; q < 4; ++q) {
    for (const Vec2& v : first) {
      switch (q) {
        case 0:
          out.emplace_back(v.x(), v.y());
          break;
        case 1:
          out.emplace_back(-v.y(), v.x());
          break;
        case 2:
          out.emplace_back(-v.x(), -v.y());
          break;
        default:
          out.emplace_back(v.y(), -v.x());
          break;
      }
    }
  }
  return out;
}

// Convex hull (Andrew's monotone chain), counter-clockwise, without collinear points. O(m log m).
std::vector<Vec2> convexHull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], pts[i - 1] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

// Minkowski sum of a convex polygon and a convex polygon centred at the origin.
std::vector<Vec2> convexSum(const std::vector<Vec2>& convex, const std::vector<Vec2>& kernel) {
  std::vector<Vec2> sums;
  sums.reserve(convex.size() * kernel.size());
  for (const Vec2& p : convex) {
    for (const Vec2& k : kernel) sums.push_back(p + k);
  }
  return convexHull(std::move(sums));
}

bool isConvex(const std::vector<Vec2>& ccw) {
  const std::size_t n = ccw.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(ccw[(i + 1) % n] - ccw[i], ccw[(i + 2) % n] - ccw[(i + 1) % n]) < 0.0) return false;
  }
  return true;
}

BgPolygon toBgPolygon(const std::vector<Vec2>& ring) {
  BgPolygon poly;
  for (const Vec2& v : ring) poly.outer().push_back(toBg(v));
  poly.outer().push_back(toBg(ring.front()));
  return poly;
}

// Threads for building from `pieces` obstacle pieces: the budget, but one for small maps, where
// starting a thread costs more than it saves (a 20-rectangle map builds in 0.2 ms).
std::size_t threadsFor(std::size_t pieces) { return pieces >= 64 ? workerCount(0) : 1; }

int roundSegments(int n) {
  n = std::max(8, std::min(1024, n));
  return (n + 3) / 4 * 4;
}

// The pieces of one grown obstacle, each convex and counter-clockwise (simple non-convex polygons
// are triangulated first: the sum of a union is the union of the sums); raises `band` to the
// widest blocked band a round part leaves.
std::vector<std::vector<Vec2>> grownPieces(const Shape& shape, const std::vector<Vec2>& kernel, int segments,
                                           double inflation, double r, double& band) {
  std::vector<std::vector<Vec2>> pieces;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Rect>) {
          validate(s);
          pieces.push_back(convexSum({s.min, {s.max.x(), s.min.y()}, s.max, {s.min.x(), s.max.y()}}, kernel));
        } else if constexpr (std::is_same_v<T, Circle>) {
          validate(s);
          // As many segments as keep the lost band about as thin as at a corner of radius r.
          const double grown = s.radius + inflation;
          const double ratio = std::sqrt(grown / std::max(inflation, 1e-12 * grown));
          const int m = roundSegments(static_cast<int>(std::ceil(segments * std::min(ratio, 4.0))));
          std::vector<Vec2> ring = regularPolygon(m, grown / std::cos(kPi / m));
          band = std::max(band, grown / std::cos(kPi / m) - (s.radius + r));
          for (Vec2& v : ring) v += s.center;
          pieces.push_back(std::move(ring));
        } else {
          if (isConvex(s.vertices())) {
            pieces.push_back(convexSum(s.vertices(), kernel));
          } else {
            for (const auto& t : triangulate(s)) pieces.push_back(convexSum({t[0], t[1], t[2]}, kernel));
          }
        }
      },
      shape);
  return pieces;
}

// An open ring from a Boost ring, without repeated points, spikes and collinear vertices, so every
// edge has a length and a direction. Empty when fewer than 3 vertices remain.
template <class BgRing>
std::vector<Vec2> cleanRing(const BgRing& in, double tol) {
  std::vector<Vec2> ring;
  for (const BgPoint& p : in) {
    const Vec2 v = fromBg(p);
    if (ring.empty() || (v - ring.back()).norm() > tol) ring.push_back(v);
  }
  while (ring.size() > 1 && (ring.front() - ring.back()).norm() <= tol) ring.pop_back();
  bool changed = true;
  while (changed && ring.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() >= 3; ++i) {
      const std::size_t n = ring.size();
      const Vec2& prev = ring[(i + n - 1) % n];
      const Vec2& cur = ring[i];
      const Vec2& next = ring[(i + 1) % n];
      const Vec2 a = cur - prev, b = next - cur;
      const bool duplicate = b.norm() <= tol;
      const bool straight = std::abs(cross(a, b)) <= kAngleTolerance * a.norm() * b.norm();
      if (duplicate || straight) {  // collinear (straight on) or a spike (turning back)
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  if (ring.size() < 3) ring.clear();
  return ring;
}

double scaleOf(const World& world) {
  double scale = 1.0;
  auto widen = [&](const Rect& r) {
    scale = std::max({scale, r.min.cwiseAbs().maxCoeff(), r.max.cwiseAbs().maxCoeff()});
  };
  widen(world.bounds);
  for (const Shape& s : world.obstacles) widen(boundingBox(s));
  return scale;
}

}  // namespace

struct FreeSpace::Impl {
  double radius = 0.0;
  int segments = 32;
  double margin = 0.0;
  double inflation = 0.0;
  double tol = 0.0;
  double band = 0.0;
  Rect bounds;

  std::vector<std::vector<Vec2>> rings;
  std::vector<bool> hole;
  std::vector<int> componentOfRing;
  std::vector<double> perimeters;
  int componentCount = 0;
  std::vector<CObstacle> cObstacles;
  std::vector<std::pair<int, int>> edgeIds;  // global id -> (ring, edge)
  // Global id -> the edge's start, direction (end - start) and length, side by side: the segment
  // search reads them for every edge of every cell it walks (one load instead of three dependent
  // ones and a square root; with the wrap in vertex(), 23.1 -> 19.3 us a Bug query on the
  // 1,000-robot map).
  struct EdgeGeometry {
    Vec2 start, direction;
    double length;
  };
  std::vector<EdgeGeometry> edgeGeometry;
  std::optional<planning_detail::BoxGrid> grid;  // segment, nearest and box queries (box_grid.hpp)

  const Vec2& vertex(int ring, int index) const {
    const auto& r = rings[static_cast<std::size_t>(ring)];
    const int n = static_cast<int>(r.size());
    // Callers step one vertex past either end: wrap those without a division (a Bug query asks
    // for vertices edge after edge).
    if (index >= n) {
      index -= n;
    } else if (index < 0) {
      index += n;
    }
    if (index < 0 || index >= n) index = ((index % n) + n) % n;
    return r[static_cast<std::size_t>(index)];
  }

  // True when `dir` (non-zero) from vertex `index` of `ring` stays in the free cone, i.e. the closed
  // counter-clockwise sweep from the outgoing edge to the reversed incoming edge (free on the left).
  bool inFreeCone(int ring, int index, const Vec2& dir) const {
    const Vec2& cur = vertex(ring, index);
    const Vec2 out = (vertex(ring, index + 1) - cur).normalized();
    const Vec2 back = (vertex(ring, index - 1) - cur).normalized();
    const Vec2 d = dir.normalized();
    constexpr double eps = kAngleTolerance * 10.0;
    const double turn = cross(out, back);
    if (std::abs(turn) <= eps && out.dot(back) < 0.0) return cross(out, d) >= -eps;  // straight on
    if (turn > 0.0) return cross(out, d) >= -eps && cross(d, back) >= -eps;          // cone < 180 deg
    return !(cross(back, d) > eps && cross(d, out) > eps);  // cone > 180 deg: not in the complement
  }

  // True when `dir` from the interior of edge `edge` of `ring` points to the edge's right.
  bool intoEdge(int ring, int edge, const Vec2& dir) const {
    const Vec2 e = vertex(ring, edge + 1) - vertex(ring, edge);
    return cross(e, dir) < -kAngleTolerance * e.norm() * dir.norm();
  }

  // The edges nearest to p: every edge whose distance to p is within `slack` of the smallest,
  // with that distance, in ascending id order (p finite).
  std::vector<std::pair<int, double>> nearestEdges(const Vec2& p, double slack) const {
    std::vector<std::pair<int, double>> out;
    double best = kInfinity;
    grid->around(
        p,
        [&](int id) {
          const auto [ring, index] = edgeIds[static_cast<std::size_t>(id)];
          const double d = pointSegmentDistance(p, vertex(ring, index), vertex(ring, index + 1));
          if (d > best + slack) return;
          best = std::min(best, d);
          out.emplace_back(id, d);
        },
        [&](double unseen) { return best + slack < unseen; });
    out.erase(std::remove_if(out.begin(), out.end(), [&](const auto& e) { return e.second > best + slack; }),
              out.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  // componentOf(p) for a finite p, from the boundary features nearest to p. The side of the
  // nearest feature decides: the open segment from p to its nearest boundary point crosses no
  // boundary, so p is free iff it lies on the free side of that feature (left of an edge, or inside
  // a vertex's free cone). Every feature at the nearest distance gives the same answer except at a
  // vertex where a ring touches itself, hence "any says free".
  int componentNear(const Vec2& p) const {
    for (const auto& [id, d] : nearestEdges(p, tol)) {
      const auto [ring, index] = edgeIds[static_cast<std::size_t>(id)];
      const Vec2& a = vertex(ring, index);
      const Vec2& b = vertex(ring, index + 1);
      const Vec2 e = b - a;
      const Vec2 c = a + std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0) * e;
      bool free;
      if (d <= tol) {
        free = true;  // on the boundary
      } else if ((c - a).norm() <= tol) {
        free = inFreeCone(ring, index, p - a);
      } else if ((c - b).norm() <= tol) {
        free = inFreeCone(ring, index + 1, p - b);
      } else {
        free = cross(e, p - a) >= 0.0;
      }
      if (free) return componentOfRing[static_cast<std::size_t>(ring)];
    }
    return -1;
  }

  void build(const World& world, double r, int n);
};

void FreeSpace::Impl::build(const World& world, double r, int n) {
  radius = r;
  segments = roundSegments(n);
  const double scale = scaleOf(world);
  margin = kRelativeMargin * scale;
  tol = kRelativeTolerance * scale;
  inflation = r + margin;
  const double cosHalf = std::cos(kPi / segments);
  band = inflation / cosHalf - r;
  bounds = {world.bounds.min + Vec2(inflation, inflation), world.bounds.max - Vec2(inflation, inflation)};

  // Grown obstacle pieces, each convex and counter-clockwise, obstacle by obstacle on the thread
  // budget; an obstacle's error is the one of the first bad obstacle, whatever the threads.
  const std::vector<Vec2> kernel = regularPolygon(segments, inflation / cosHalf);
  const std::size_t shapes = world.obstacles.size();
  std::vector<std::vector<std::vector<Vec2>>> grown(shapes);
  std::vector<double> bands(shapes, band);
  std::vector<std::exception_ptr> failures(shapes);
  parallelFor(shapes, threadsFor(shapes), [&](std::size_t i) {
    try {
      grown[i] = grownPieces(world.obstacles[i], kernel, segments, inflation, r, bands[i]);
    } catch (...) {
      failures[i] = std::current_exception();
    }
  });
  std::vector<std::vector<Vec2>> pieces;
  for (std::size_t i = 0; i < shapes; ++i) {
    if (failures[i]) std::rethrow_exception(failures[i]);
    band = std::max(band, bands[i]);
    for (auto& piece : grown[i]) pieces.push_back(std::move(piece));
  }
  pieces.erase(std::remove_if(pieces.begin(), pieces.end(), [](const auto& p) { return p.size() < 3; }),
               pieces.end());
  // Neighbouring pieces meet early in the pairwise union when sorted along x.
  std::stable_sort(pieces.begin(), pieces.end(),
                   [](const auto& a, const auto& b) { return a.front().x() < b.front().x(); });
  std::vector<BgPolygon> bgPieces(pieces.size());
  parallelFor(pieces.size(), threadsFor(pieces.size()),
              [&](std::size_t i) { bgPieces[i] = toBgPolygon(pieces[i]); });
  BgMulti united;
  if (!bgPieces.empty()) united = planning_detail::unite(bgPieces, threadsFor(bgPieces.size()));

  // The obstacles' outlines while the free space is cut out of the bounds.
  BgMulti freeSpace;
  parallelInvoke(
      threadsFor(bgPieces.size()),
      [&] {
        for (const BgPolygon& poly : united) {
          CObstacle c;
          c.outer = cleanRing(poly.outer(), tol);
          if (c.outer.empty()) continue;
          for (const auto& inner : poly.inners()) {
            auto h = cleanRing(inner, tol);
            if (!h.empty()) c.holes.push_back(std::move(h));
          }
          cObstacles.push_back(std::move(c));
        }
      },
      [&] {
        // Free space = shrunk bounds minus the union.
        if (!(bounds.min.x() < bounds.max.x() && bounds.min.y() < bounds.max.y())) return;
        const BgPolygon box = toBgPolygon(
            {bounds.min, {bounds.max.x(), bounds.min.y()}, bounds.max, {bounds.min.x(), bounds.max.y()}});
        if (united.empty()) {
          freeSpace.push_back(box);
          return;
        }
        try {
      // The same g++ 12 warning as in polygon_union.cpp: Boost 1.74's rescale policy leaves
      // `factor` unset only when both inputs are empty, and `united` is not.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
          bg::difference(box, united, freeSpace);
#pragma GCC diagnostic pop
        } catch (const bg::exception& e) {
          throw GeometryError(std::string("free space: subtracting the obstacles failed: ") + e.what());
        }
      });
  for (const BgPolygon& poly : freeSpace) {
    std::vector<Vec2> outer = cleanRing(poly.outer(), tol);
    if (outer.empty()) continue;
    if (signedArea(outer) < 0.0) std::reverse(outer.begin(), outer.end());
    const int comp = componentCount++;
    rings.push_back(std::move(outer));
    hole.push_back(false);
    componentOfRing.push_back(comp);
    for (const auto& inner : poly.inners()) {
      std::vector<Vec2> h = cleanRing(inner, tol);
      if (h.empty()) continue;
      if (signedArea(h) > 0.0) std::reverse(h.begin(), h.end());
      rings.push_back(std::move(h));
      hole.push_back(true);
      componentOfRing.push_back(comp);
    }
  }

  std::size_t edgeCount = 0;
  for (const auto& ring : rings) edgeCount += ring.size();
  std::vector<std::pair<Vec2, Vec2>> segments;
  segments.reserve(edgeCount);
  edgeIds.reserve(edgeCount);
  edgeGeometry.reserve(edgeCount);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const auto& ring = rings[k];
    double length = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Vec2& a = ring[i];
      const Vec2& b = ring[(i + 1) % ring.size()];
      length += (b - a).norm();
      edgeIds.emplace_back(static_cast<int>(k), static_cast<int>(i));
      edgeGeometry.push_back({a, b - a, (b - a).norm()});
      segments.emplace_back(a, b);
    }
    perimeters.push_back(length);
  }
  // Cells of a quarter of the area per edge: Bug's segment walks on the scale maps took 19.5 us a
  // query with cells of 4x that area (the grid's first size), 16.1 us with these.
  grid.emplace(segments, tol, 0.25);
  grid->labelEdgeFreeCells([this](const Vec2& p) { return componentNear(p); });
}

FreeSpace::FreeSpace(const World& world, double robotRadius, int circleSegments)
    : impl_(std::make_unique<Impl>()) {
  if (!std::isfinite(robotRadius) || robotRadius < 0.0) {
    throw GeometryError("free space: robot radius must be finite and >= 0, got " +
                        std::to_string(robotRadius));
  }
  validate(world.bounds);
  impl_->build(world, robotRadius, circleSegments);
}

FreeSpace::~FreeSpace() = default;

double FreeSpace::robotRadius() const { return impl_->radius; }
int FreeSpace::circleSegments() const { return impl_->segments; }
double FreeSpace::inflation() const { return impl_->inflation; }
double FreeSpace::maxBandWidth() const { return impl_->band; }
double FreeSpace::tolerance() const { return impl_->tol; }
const Rect& FreeSpace::bounds() const { return impl_->bounds; }
const std::vector<std::vector<Vec2>>& FreeSpace::rings() const { return impl_->rings; }
bool FreeSpace::isHole(int ring) const { return impl_->hole.at(static_cast<std::size_t>(ring)); }
int FreeSpace::component(int ring) const { return impl_->componentOfRing.at(static_cast<std::size_t>(ring)); }
int FreeSpace::componentCount() const { return impl_->componentCount; }
double FreeSpace::perimeter(int ring) const { return impl_->perimeters.at(static_cast<std::size_t>(ring)); }
const std::vector<CObstacle>& FreeSpace::cObstacles() const { return impl_->cObstacles; }

std::pair<Vec2, Vec2> FreeSpace::edge(int ring, int edge) const {
  return {impl_->vertex(ring, edge), impl_->vertex(ring, edge + 1)};
}

int FreeSpace::componentOf(const Vec2& p) const {
  const Impl& m = *impl_;
  if (!finite(p)) return -1;
  if (const auto known = m.grid->edgeFreeValue(p)) return *known;
  return m.componentNear(p);
}

bool FreeSpace::blocked(const Vec2& p) const { return componentOf(p) < 0; }

std::optional<BoundaryHit> FreeSpace::firstEntry(const Vec2& a, const Vec2& b) const {
  const Impl& m = *impl_;
  const Vec2 s = b - a;
  const double length = s.norm();
  if (!(length > m.tol) || !std::isfinite(length)) return std::nullopt;
  const double tolT = m.tol / length;

  std::optional<BoundaryHit> best;
  int bestId = -1;
  // The least t wins; an exact tie goes to the lower edge id, whatever the order edges come in.
  auto consider = [&](double t, int ring, int index, double u, int id) {
    t = std::max(t, 0.0);
    if (t >= 1.0 - tolT) return;  // at b: reached, not entered
    if (best && (best->t < t || (best->t == t && bestId <= id))) return;
    BoundaryHit hit;
    hit.t = t;
    hit.where.ring = ring;
    hit.where.edge = index;
    hit.where.u = u;
    const auto [p, q] = edge(ring, index);
    hit.where.point = p + u * (q - p);
    best = hit;
    bestId = id;
  };
  auto vertexEvent = [&](double t, int ring, int index, int id) {
    if (!m.inFreeCone(ring, index, s)) {
      const int n = static_cast<int>(m.rings[static_cast<std::size_t>(ring)].size());
      consider(t, ring, ((index % n) + n) % n, 0.0, id);
    }
  };

  // A start on the boundary may lie a few ulps on either side of its edge, where an exact
  // intersection test would miss the edge: edges within the tolerance of `a` decide at t = 0.
  auto atStart = [&](int id) {
    const auto [ring, index] = m.edgeIds[static_cast<std::size_t>(id)];
    const Vec2& p = m.vertex(ring, index);
    const Vec2& q = m.vertex(ring, index + 1);
    if ((a - p).norm() <= m.tol) {
      vertexEvent(0.0, ring, index, id);
    } else if ((a - q).norm() <= m.tol) {
      vertexEvent(0.0, ring, index + 1, id);
    } else if (pointSegmentDistance(a, p, q) <= m.tol && m.intoEdge(ring, index, s)) {
      const Vec2 e = q - p;
      consider(0.0, ring, index, std::clamp((a - p).dot(e) / e.squaredNorm(), 0.0, 1.0), id);
    }
  };
  m.grid->around(a, atStart, [&](double unseen) { return m.tol < unseen; });
  if (best) return best;
  // The edges along the segment, cell by cell from a: once the walk has passed the best hit, no
  // edge met later can be hit earlier. Bug2 walks long m-lines past many obstacles; this keeps each
  // step's search near the robot instead of along the whole remaining line.
  auto along = [&](int id) {
    const Impl::EdgeGeometry& g = m.edgeGeometry[static_cast<std::size_t>(id)];
    const Vec2& p = g.start;
    const Vec2& e = g.direction;
    const double elen = g.length;
    const double denom = cross(s, e);
    if (std::abs(denom) <= kAngleTolerance * length * elen) {
      // Parallel: only a collinear overlap matters, and only at its vertices.
      if (std::abs(cross(s, p - a)) > m.tol * length) return;
      const auto [ring, index] = m.edgeIds[static_cast<std::size_t>(id)];
      for (int k = 0; k < 2; ++k) {
        const Vec2& v = m.vertex(ring, index + k);
        const double t = s.dot(v - a) / (length * length);
        if (t >= -tolT && t <= 1.0 + tolT) vertexEvent(t, ring, index + k, id);
      }
      return;
    }
    const Vec2 w = p - a;
    const double t = cross(w, e) / denom;
    const double u = cross(w, s) / denom;
    const double tolU = m.tol / elen;
    if (t < -tolT || t > 1.0 + tolT || u < -tolU || u > 1.0 + tolU) return;
    const auto [ring, index] = m.edgeIds[static_cast<std::size_t>(id)];
    if (u * elen <= m.tol) {
      vertexEvent(t, ring, index, id);
    } else if ((1.0 - u) * elen <= m.tol) {
      vertexEvent(t, ring, index + 1, id);
    } else if (m.intoEdge(ring, index, s)) {
      consider(t, ring, index, u, id);
    }
  };
  m.grid->walk(a, b, along, [&](double passed) { return best && best->t < passed - 4.0 * tolT; });
  return best;
}

bool FreeSpace::entersObstacle(const BoundaryPoint& at, const Vec2& direction) const {
  const BoundaryPoint p = snap(at);
  if (p.ring < 0) return false;
  if (p.u == 0.0) return !impl_->inFreeCone(p.ring, p.edge, direction);
  return impl_->intoEdge(p.ring, p.edge, direction);
}

BoundaryPoint FreeSpace::snap(const BoundaryPoint& at) const {
  BoundaryPoint p = at;
  if (p.ring < 0) return p;
  const int n = static_cast<int>(impl_->rings[static_cast<std::size_t>(p.ring)].size());
  p.edge = ((p.edge % n) + n) % n;
  const auto [a, b] = edge(p.ring, p.edge);
  const double elen = (b - a).norm();
  if (p.u * elen <= impl_->tol) {
    p.u = 0.0;
    p.point = a;
  } else if ((1.0 - p.u) * elen <= impl_->tol) {
    p.edge = (p.edge + 1) % n;
    p.u = 0.0;
    p.point = b;
  }
  return p;
}

BoundaryPoint FreeSpace::nearestBoundaryPoint(const Vec2& p) const {
  BoundaryPoint out;
  if (!finite(p)) return out;
  const auto nearest = impl_->nearestEdges(p, 0.0);
  if (nearest.empty()) return out;
  const auto [ring, index] = impl_->edgeIds[static_cast<std::size_t>(nearest.front().first)];
  const auto [a, b] = edge(ring, index);
  const Vec2 e = b - a;
  out.ring = ring;
  out.edge = index;
  out.u = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
  out.point = a + out.u * e;
  return out;
}

Vec2 FreeSpace::nearestFreePoint(const Vec2& p) const {
  if (!blocked(p)) return p;
  const BoundaryPoint b = nearestBoundaryPoint(p);
  return b.ring < 0 ? p : b.point;
}

std::vector<std::pair<int, int>> FreeSpace::edgesNear(const Vec2& c, double radius) const {
  auto boxOf = [this](int id) {
    const auto [ring, index] = impl_->edgeIds[static_cast<std::size_t>(id)];
    const Vec2& a = impl_->vertex(ring, index);
    const Vec2& b = impl_->vertex(ring, index + 1);
    return std::pair<Vec2, Vec2>(a.cwiseMin(b), a.cwiseMax(b));
  };
  std::vector<int> ids;
  impl_->grid->meeting(c - Vec2(radius, radius), c + Vec2(radius, radius), boxOf, ids);
  std::vector<std::pair<int, int>> out;
  out.reserve(ids.size());
  for (const int id : ids) out.push_back(impl_->edgeIds[static_cast<std::size_t>(id)]);
  return out;
}

}  // namespace rbso
