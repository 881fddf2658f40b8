#include "polygon_union.hpp"

#include "rbso/core/error.hpp"
#include "rbso/core/parallel.hpp"

#include <algorithm>
#include <iterator>
#include <string>

namespace rbso::planning_detail {
namespace {

namespace bg = boost::geometry;

struct Box {
  double x0, x1, y0, y1;
};

Box boxOf(const BgPolygon& p) {
  const auto box = bg::return_envelope<bg::model::box<BgPoint>>(p);
  return {bg::get<0>(box.min_corner()), bg::get<0>(box.max_corner()), bg::get<1>(box.min_corner()),
          bg::get<1>(box.max_corner())};
}

bool meet(const Box& a, const Box& b) { return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1; }

// Whether no box of a meets (or touches) one of b's. Only the boxes inside the other side's
// envelope can; those are swept along x.
bool disjoint(const std::vector<Box>& a, const std::vector<Box>& b) {
  if (a.empty() || b.empty()) return true;
  const auto envelope = [](const std::vector<Box>& boxes) {
    Box e = boxes.front();
    for (const Box& x : boxes)
      e = {std::min(e.x0, x.x0), std::max(e.x1, x.x1), std::min(e.y0, x.y0), std::max(e.y1, x.y1)};
    return e;
  };
  const Box ea = envelope(a), eb = envelope(b);
  if (!meet(ea, eb)) return true;
  struct Item {
    Box box;
    int side;
  };
  std::vector<Item> items;
  for (const Box& x : a) {
    if (meet(x, eb)) items.push_back({x, 0});
  }
  for (const Box& x : b) {
    if (meet(x, ea)) items.push_back({x, 1});
  }
  std::sort(items.begin(), items.end(), [](const Item& p, const Item& q) { return p.box.x0 < q.box.x0; });
  std::vector<Box> open[2];  // per side, the boxes the sweep line is still within
  for (const Item& it : items) {
    std::vector<Box>& others = open[1 - it.side];
    others.erase(std::remove_if(others.begin(), others.end(), [&](const Box& o) { return o.x1 < it.box.x0; }),
                 others.end());
    for (const Box& o : others) {
      if (meet(o, it.box)) return false;
    }
    open[it.side].push_back(it.box);
  }
  return true;
}

struct Part {
  BgMulti polygons;
  std::vector<Box> boxes;  // one per polygon
};

Part uniteRange(const std::vector<BgPolygon>& pieces, std::size_t lo, std::size_t hi, std::size_t threads,
                bool shortcut) {
  if (hi - lo == 1) return {BgMulti{pieces[lo]}, {boxOf(pieces[lo])}};
  const std::size_t mid = lo + (hi - lo) / 2;
  Part a, b;
  parallelInvoke(
      hi - lo >= 64 ? threads : 1, [&] { a = uniteRange(pieces, lo, mid, threads, shortcut); },
      [&] { b = uniteRange(pieces, mid, hi, threads, shortcut); });
  if (shortcut && disjoint(a.boxes, b.boxes)) {
    a.polygons.insert(a.polygons.end(), std::make_move_iterator(b.polygons.begin()),
                      std::make_move_iterator(b.polygons.end()));
    a.boxes.insert(a.boxes.end(), b.boxes.begin(), b.boxes.end());
    return a;
  }
  Part out;
  try {
    // g++ 12 warns, once this call is inlined here, that Boost 1.74's rescale policy may copy an
    // unset `factor`: get_rescale_policy.hpp leaves it unset only when both inputs are empty, and
    // then nothing is rescaled.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
    bg::union_(a.polygons, b.polygons, out.polygons);
#pragma GCC diagnostic pop
  } catch (const bg::exception& e) {
    throw GeometryError(std::string("free space: union of grown obstacles failed: ") + e.what());
  }
  out.boxes.reserve(out.polygons.size());
  for (const BgPolygon& p : out.polygons) out.boxes.push_back(boxOf(p));
  return out;
}

}  // namespace

BgMulti unite(const std::vector<BgPolygon>& pieces, std::size_t threads, bool shortcut) {
  if (pieces.empty()) return {};
  return uniteRange(pieces, 0, pieces.size(), std::max<std::size_t>(1, threads), shortcut).polygons;
}

}  // namespace rbso::planning_detail
