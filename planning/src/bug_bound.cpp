#include "bug_bound.hpp"

#include <algorithm>
#include <atomic>
#include <array>
#include <cmath>
#include <limits>

namespace rbso::planning_detail {
namespace {

std::atomic<std::uint64_t> nextBoundId{1};  // Bug2Bound::id()

constexpr double kNone = 2.0;  // a segment parameter beyond the segment: no contact
// Edges per chunk of a ring that is not convex: the boxes stay small, so the m-lines that pass a
// cluster of obstacles without touching it keep counting the convex obstacles beyond it.
constexpr int kChunkEdges = 8;
// Most convex obstacles kept per bound; the ones met after it are not counted.
constexpr int kMaxCrossings = 128;
// Most convex obstacles taken from one grid cell; a cell with more counts none from there on.
constexpr int kMaxCellItems = 256;

// The segment s + t d, t in [0, 1], with the reciprocals its box tests use.
struct Segment {
  Vec2 s, d, inv;
  Segment(const Vec2& start, const Vec2& direction)
      : s(start), d(direction), inv(1.0 / direction.x(), 1.0 / direction.y()) {}

  // Where it first meets the closed box [lo, hi] grown by pad; kNone when it does not.
  double boxEntry(const Vec2& lo, const Vec2& hi, double pad) const {
    double t0 = 0.0, t1 = 1.0;
    for (int axis = 0; axis < 2; ++axis) {
      const double a = lo[axis] - pad - s[axis], b = hi[axis] + pad - s[axis];
      if (d[axis] == 0.0) {
        if (a > 0.0 || b < 0.0) return kNone;
        continue;
      }
      double ta = a * inv[axis], tb = b * inv[axis];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return kNone;
    }
    return t0;
  }
};

bool inBox(const Vec2& p, const Vec2& lo, const Vec2& hi, double pad) {
  return p.x() >= lo.x() - pad && p.x() <= hi.x() + pad && p.y() >= lo.y() - pad && p.y() <= hi.y() + pad;
}

bool isConvexHole(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = ring[(i + 1) % n] - ring[i];
    const Vec2 e2 = ring[(i + 2) % n] - ring[(i + 1) % n];
    // A hole runs clockwise: every turn is to the right (or straight on).
    if (cross(e1, e2) > 1e-9 * e1.norm() * e2.norm()) return false;
  }
  return true;
}

}  // namespace

bool lineCrossesConvexRing(const Vec2* ring, int n, const Vec2& from, const Vec2& d, double clear,
                           int edges[2], double us[2]) {
  const auto side = [&](int k) { return cross(d, ring[k] - from); };
  int found = 0;
  // Every change from vertex k - 1 to vertex k for k in (first, last], with `prev` the side of
  // vertex `first` (k = n is vertex 0); false when there are more than two in all.
  const auto scan = [&](int first, int last, double prev) {
    for (int k = first + 1; k <= last; ++k) {
      const double cur = side(k == n ? 0 : k);
      if ((prev >= 0.0) != (cur >= 0.0)) {
        if (found == 2) return false;
        edges[found] = k - 1;
        us[found] = prev / (prev - cur);
        ++found;
      }
      prev = cur;
    }
    return true;
  };
  // Every vertex, starting from vertex 0 with n - 1 before it: the order edges are reported in.
  const auto everyVertex = [&] {
    found = 0;
    const double last = side(n - 1);
    const double zero = side(0);
    if ((last >= 0.0) != (zero >= 0.0)) {
      edges[0] = n - 1;
      us[0] = last / (last - zero);
      found = 1;
    }
    return scan(0, n - 1, zero) && found == 2;
  };
  constexpr int kMaxSamples = 64;
  int step = 3;  // about sqrt(n / 2), which makes n / step + 2 step least
  while (2 * step * step < n) ++step;
  const int samples = (n + step - 1) / step;  // vertices 0, step, 2 step, ...; then vertex n = 0
  if (n < 16 || samples + 1 > kMaxSamples) return everyVertex();
  double at[kMaxSamples];
  for (int j = 0; j < samples; ++j) {
    at[j] = side(j * step);
    if (std::abs(at[j]) <= clear) return everyVertex();
  }
  at[samples] = at[0];
  int runs[2];
  int changes = 0;
  for (int j = 0; j < samples; ++j) {
    if ((at[j] >= 0.0) != (at[j + 1] >= 0.0)) {
      if (changes == 2) return everyVertex();
      runs[changes++] = j;
    }
  }
  if (changes != 2) return everyVertex();  // none seen: both may lie between two samples
  for (const int j : runs) {
    if (!scan(j * step, std::min((j + 1) * step, n), at[j])) return everyVertex();
  }
  if (found != 2) return everyVertex();
  // The full scan meets edge n - 1 (vertex n - 1 to 0) first.
  if (edges[1] == n - 1) {
    std::swap(edges[0], edges[1]);
    std::swap(us[0], us[1]);
  }
  return true;
}

Bug2Bound::Bug2Bound(const FreeSpace& space, double sensorRange, double goalTolerance, int direction)
    : id_(nextBoundId.fetch_add(1, std::memory_order_relaxed)),
      space_(space),
      sensorRange_(sensorRange),
      goalTolerance_(std::max(goalTolerance, space.tolerance())),
      direction_(direction),
      tol_(space.tolerance()) {
  const auto& rings = space.rings();
  std::vector<std::pair<Vec2, Vec2>> items;
  std::vector<std::pair<Vec2, Vec2>> chunkItems;
  std::vector<int> pending;  // rings that are not convex holes
  for (int r = 0; r < static_cast<int>(rings.size()); ++r) {
    const std::vector<Vec2>& ring = rings[static_cast<std::size_t>(r)];
    if (ring.empty()) continue;
    if (space.isHole(r) && isConvexHole(ring)) {
      Convex c;
      c.first = static_cast<int>(vertices_.size());
      c.count = static_cast<int>(ring.size());
      c.lo = c.hi = ring.front();
      double along = 0.0;
      for (std::size_t k = 0; k < ring.size(); ++k) {
        c.lo = c.lo.cwiseMin(ring[k]);
        c.hi = c.hi.cwiseMax(ring[k]);
        const Vec2 e = ring[(k + 1) % ring.size()] - ring[k];
        const double length = e.norm();
        vertices_.push_back(ring[k]);
        edges_.push_back({along, length, length > 0.0 ? Vec2(e / length) : Vec2::Zero()});
        along += length;
      }
      c.perimeter = along;
      items.emplace_back(c.lo, c.hi);
      convex_.push_back(c);
      continue;
    }
    pending.push_back(r);
  }
  // Chunks of at most kChunkEdges edges whose box spans at most the typical convex obstacle's
  // (a long wall edge is a chunk of its own, a thin box along the wall).
  std::vector<double> extents;
  for (const Convex& c : convex_) extents.push_back((c.hi - c.lo).maxCoeff());
  double most = (space.bounds().max - space.bounds().min).cwiseAbs().maxCoeff() / 64.0;
  if (!extents.empty()) {
    std::nth_element(extents.begin(), extents.begin() + static_cast<std::ptrdiff_t>(extents.size() / 2),
                     extents.end());
    most = extents[extents.size() / 2];
  }
  for (const int r : pending) {
    const std::vector<Vec2>& ring = rings[static_cast<std::size_t>(r)];
    const int n = static_cast<int>(ring.size());
    for (int first = 0; first < n;) {
      Chunk chunk;
      chunk.ring = r;
      chunk.first = first;
      chunk.lo = chunk.hi = ring[static_cast<std::size_t>(first)];
      do {
        const Vec2& v = ring[static_cast<std::size_t>((first + chunk.count + 1) % n)];
        const Vec2 lo = chunk.lo.cwiseMin(v), hi = chunk.hi.cwiseMax(v);
        if (chunk.count > 0 && (hi - lo).maxCoeff() > most) break;
        chunk.lo = lo;
        chunk.hi = hi;
        ++chunk.count;
      } while (chunk.count < kChunkEdges && first + chunk.count < n);
      first += chunk.count;
      chunkItems.emplace_back(chunk.lo, chunk.hi);
      chunks_.push_back(chunk);
    }
  }
  items.insert(items.end(), chunkItems.begin(), chunkItems.end());
  // Cells of the area per item: on 331,000 m-lines of the 1,000-robot map a bound took 1.58 us
  // with these, 1.74 us with cells of a quarter of it and 1.72 us with 16 times it (the same
  // bounds, bit for bit).
  if (!items.empty()) grid_.emplace(items, 16.0 * tol_, 1.0);
}

double Bug2Bound::firstContact(const Chunk& chunk, const Vec2& s, const Vec2& d) const {
  const double pad = 16.0 * tol_;
  const Segment segment(s, d);
  if (segment.boxEntry(chunk.lo, chunk.hi, pad) == kNone) return kNone;
  const double dLen = d.norm();
  double best = kNone;
  for (int k = 0; k < chunk.count; ++k) {
    const auto [a, b] = space_.edge(chunk.ring, chunk.first + k);
    const Vec2 e = b - a;
    const double eLen = e.norm();
    const double denom = cross(d, e);
    if (std::abs(denom) <= 1e-12 * dLen * eLen) {
      // Parallel (or a point): the edge's box decides, conservatively.
      best = std::min(best, segment.boxEntry(a.cwiseMin(b), a.cwiseMax(b), pad));
      continue;
    }
    const Vec2 w = a - s;
    const double t = cross(w, e) / denom;  // along the segment
    const double u = cross(w, d) / denom;  // along the edge
    const double dt = pad / dLen, du = eLen > 0.0 ? pad / eLen : 1.0;
    if (t >= -dt && t <= 1.0 + dt && u >= -du && u <= 1.0 + du) best = std::min(best, std::max(0.0, t - dt));
  }
  return best;
}

Bug2Bound::Start Bug2Bound::start(const Vec2& point) const {
  Start out;
  out.point = point;
  out.blocked = space_.blocked(point);
  if (out.blocked) out.onBoundary = space_.nearestBoundaryPoint(point);
  return out;
}

Vec2 Bug2Bound::target(const Vec2& goal) const { return space_.nearestFreePoint(goal); }

double Bug2Bound::operator()(const Vec2& start, const Vec2& goal) const {
  return (*this)(this->start(start), goal, target(goal));
}

double Bug2Bound::operator()(const Start& begin, const Vec2& goal, const Vec2& target) const {
  const Vec2& start = begin.point;
  const double straight = (goal - start).norm();
  if (!grid_ || !(straight > 0.0) || !std::isfinite(straight)) return straight;
  // BugRun::run: a goal in the blocked band is aimed at through its nearest free point (target),
  // which the path ends at before its last step; a start there first steps onto its nearest
  // boundary point.
  Vec2 from = start;
  int startRing = -1;  // the ring the m-line starts on, when it starts on one
  if (begin.blocked) {
    const BoundaryPoint& b = begin.onBoundary;
    if (b.ring < 0 || space_.entersObstacle(b, target - b.point)) return straight;
    from = b.point;
    startRing = b.ring;
  }
  const Vec2 d = target - from;
  const double length = d.norm();
  const Segment segment(from, d);
  // Within the sensor range of the goal from a motion start, the robot may drive straight to it.
  if (!(length > 0.0) || std::min(straight, (goal - from).norm()) <= sensorRange_) return straight;

  struct Crossing {
    double tIn, tOut, detour;
  };
  std::array<Crossing, kMaxCrossings> crossings;
  int count = 0;
  double danger = kNone;  // where the m-line first meets a ring that is not convex
  const int convexCount = static_cast<int>(convex_.size());
  // A contact with the start's own ring right at the start is the m-line leaving it.
  const double leaving = 64.0 * tol_ / length;
  // The convex obstacles of the cell being walked: each is taken in the cell where the segment
  // enters its box (so once, without a list of those seen; one whose entry rounding puts in a
  // cell that does not hold it is missed, which only loosens the bound).
  std::array<int, kMaxCellItems> cell;
  int cellCount = 0;
  double cellIn = 0.0;

  auto visit = [&](int id) {
    if (id >= convexCount) {
      const Chunk& chunk = chunks_[static_cast<std::size_t>(id - convexCount)];
      const double t = firstContact(chunk, from, d);
      if (chunk.ring == startRing && t <= leaving) return;
      danger = std::min(danger, t);
      return;
    }
    if (cellCount == kMaxCellItems) {  // too many to keep: count none from this cell on
      danger = std::min(danger, cellIn);
      return;
    }
    cell[static_cast<std::size_t>(cellCount++)] = id;
  };
  auto crossing = [&](int id, double cellOut) {
    const Convex& c = convex_[static_cast<std::size_t>(id)];
    const double entry = segment.boxEntry(c.lo, c.hi, 0.0);
    if (entry == kNone || entry < cellIn || entry >= cellOut) return;
    if (count == kMaxCrossings) {  // too many to keep: count none from here on
      danger = std::min(danger, entry);
      return;
    }
    const Vec2* ring = vertices_.data() + c.first;
    const Edge* edgeOf = edges_.data() + c.first;
    const int n = c.count;
    // The edges where the line through the m-line changes side (0 or 2 for a convex ring; more
    // only by rounding, and then nothing is counted).
    int edges[2];
    double us[2];
    const double clear = 1e-8 * length * (length + (c.hi - c.lo).sum() + from.cwiseAbs().sum());
    if (!lineCrossesConvexRing(ring, n, from, d, clear, edges, us)) return;
    double ts[2], pos[2];
    Vec2 points[2];
    for (int k = 0; k < 2; ++k) {
      const Vec2& a = ring[edges[k]];
      // The edge's other end (no modulo: a division, in this loop of every bound).
      const Vec2& b = ring[edges[k] + 1 < n ? edges[k] + 1 : 0];
      points[k] = a + us[k] * (b - a);
      ts[k] = (points[k] - from).dot(d) / (length * length);
      pos[k] = edgeOf[edges[k]].along + us[k] * edgeOf[edges[k]].length;
    }
    const int in = ts[0] <= ts[1] ? 0 : 1, out = 1 - in;
    if (ts[in] < 0.0 || ts[out] > 1.0) return;
    // The target next to this obstacle: the walk may end at it.
    if (inBox(target, c.lo, c.hi, 2.0 * goalTolerance_)) return;
    const double perimeter = c.perimeter;
    double forward = pos[out] - pos[in];  // ring order (+1) from entry to exit
    if (forward < 0.0) forward += perimeter;
    const double backward = perimeter - forward;
    double walk = std::min(forward, backward);
    int dir = direction_;
    if (dir == 0) {
      // BugRun::chooseDirection at the entry, where it is clear: inside an edge, away from its ends.
      const Edge& entered = edgeOf[edges[in]];
      const double fromEnds = std::min(us[in], 1.0 - us[in]) * entered.length;
      const Vec2 want = target - points[in];
      if (fromEnds > 1e3 * tol_ && want.norm() > 0.0) {
        const double f = entered.direction.dot(want.normalized());
        if (std::abs(f) > 1e-6) dir = f < 0.0 ? -1 : 1;
      }
    }
    const double chord = (points[out] - points[in]).norm();
    // Where the m-line only grazes the obstacle, whether Bug2 hits it at all is a question of
    // rounding: then no more than the shorter way round.
    if (chord <= 1e3 * tol_) dir = 0;
    if (dir > 0) walk = forward;
    if (dir < 0) walk = backward;
    const double rounding = (2.0 * n + 8.0) * tol_;
    crossings[static_cast<std::size_t>(count++)] = {ts[in], ts[out], std::max(0.0, walk - chord - rounding)};
  };
  grid_->walk(from, target, visit, [&](double cellOut) {
    for (int k = 0; k < cellCount; ++k) crossing(cell[static_cast<std::size_t>(k)], cellOut);
    cellCount = 0;
    cellIn = cellOut;
    return cellOut >= danger;
  });

  // In the order Bug2 meets them, up to the first other ring, while each motion start (where the
  // robot may sense the way to the goal open) is beyond the sensor range.
  std::sort(crossings.begin(), crossings.begin() + count,
            [](const Crossing& a, const Crossing& b) { return a.tIn < b.tIn; });
  // The path up to the exit of the last obstacle counted is the m-line with those detours; from
  // there it reaches the goal somehow (straight from within the sensor range, or through the
  // target), so by at least the distance.
  double along = 0.0, detours = 0.0;
  for (int k = 0; k < count; ++k) {
    const Crossing& c = crossings[static_cast<std::size_t>(k)];
    if (c.tOut >= danger) break;
    along = c.tOut;
    detours += c.detour;
    if ((goal - (from + c.tOut * d)).norm() <= sensorRange_) break;
  }
  const double bound = (from - start).norm() + along * length + detours + (goal - (from + along * d)).norm();
  return std::max(straight, bound);
}

}  // namespace rbso::planning_detail
