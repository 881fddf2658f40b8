#pragma once
// The union of many polygons with Boost.Geometry, as FreeSpace builds it from the grown obstacles
// (private header).

#include <boost/geometry.hpp>

#include <cstddef>
#include <vector>

namespace rbso::planning_detail {

using BgPoint = boost::geometry::model::point<double, 2, boost::geometry::cs::cartesian>;
using BgPolygon = boost::geometry::model::polygon<BgPoint, /*ClockWise=*/false, /*Closed=*/true>;
using BgMulti = boost::geometry::model::multi_polygon<BgPolygon>;

/// The union of `pieces`, merged pairwise (halves of the list, recursively: O(total log count)
/// merges instead of a quadratic fold). Two halves whose polygons' bounding boxes neither meet nor
/// touch are put one after the other without Boost's union: that is what Boost returns for them
/// (tests compare the two on random and shipped maps' pieces), and it skips the union's
/// containment tests, which are quadratic in the polygons (0.54 s -> 0.04 s for the 2,000
/// obstacles of the 1,000-robot map). `shortcut` false always calls Boost (for those tests).
/// Halves run on up to `threads` threads (the same merges in the same order, so the same result).
/// @throws GeometryError when Boost's union fails.
BgMulti unite(const std::vector<BgPolygon>& pieces, std::size_t threads, bool shortcut = true);

}  // namespace rbso::planning_detail
