// DIANA and farthest-pair grouping with the docs/algorithm.md §4 stop rules, and group centres.

#include "rbso/strategy/grouping.hpp"

#include "rbso/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>

namespace rbso {
namespace {

/// Relative tolerance of every tie comparison, times the diameter of the whole point set.
constexpr double kRelativeTieTolerance = 1e-10;

/// The pairwise distance matrix of one point set and its tie tolerance.
class Distances {
 public:
  explicit Distances(const std::vector<Vec2>& points) : n_(points.size()), d_(n_ * n_, 0.0) {
    double largest = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      if (!points[i].allFinite()) {
        throw Error("grouping: point " + std::to_string(i) + " is not finite");
      }
      for (std::size_t j = 0; j < i; ++j) {
        const double dij = (points[i] - points[j]).norm();
        d_[i * n_ + j] = d_[j * n_ + i] = dij;
        largest = std::max(largest, dij);
      }
    }
    tolerance_ = kRelativeTieTolerance * largest;
  }
  double operator()(int i, int j) const { return d_[static_cast<std::size_t>(i) * n_ + j]; }
  double tolerance() const { return tolerance_; }
  std::size_t size() const { return n_; }

 private:
  std::size_t n_;
  std::vector<double> d_;
  double tolerance_ = 0.0;
};

/// A group with its cached statistics.
struct Group {
  std::vector<int> members;  // ascending
  double diameter = 0.0;
  double meanDistance = 0.0;
};

Group makeGroup(std::vector<int> members, const Distances& d) {
  Group g;
  g.members = std::move(members);
  double sum = 0.0;
  const std::size_t m = g.members.size();
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      const double dab = d(g.members[a], g.members[b]);
      sum += dab;
      g.diameter = std::max(g.diameter, dab);
    }
  }
  g.meanDistance = m >= 2 ? sum / (static_cast<double>(m) * (m - 1) / 2.0) : 0.0;
  return g;
}

double between(const Distances& d, const std::vector<int>& a, const std::vector<int>& b) {
  if (a.empty() || b.empty()) return 0.0;
  double sum = 0.0;
  for (int x : a) {
    for (int y : b) sum += d(x, y);
  }
  return sum / (static_cast<double>(a.size()) * b.size());
}

/// Index into `groups` of the splittable group (>= 2 members) with the largest key; ties (within
/// `tol`) go to the group holding the lowest robot index. -1 when none is splittable.
int selectGroup(const std::vector<Group>& groups, double Group::*key, double tol) {
  int best = -1;
  for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
    if (groups[g].members.size() < 2) continue;
    if (best < 0) {
      best = g;
      continue;
    }
    const double v = groups[g].*key;
    const double bv = groups[best].*key;
    if (v > bv + tol || (v >= bv - tol && groups[g].members.front() < groups[best].members.front())) best = g;
  }
  return best;
}

using Parts = std::pair<std::vector<int>, std::vector<int>>;

/// DIANA's split of one group (>= 2 members, ascending). O(g^2).
Parts splitDiana(const std::vector<int>& members, const Distances& d) {
  const double tol = d.tolerance();
  const std::size_t m = members.size();
  std::vector<double> sumRest(m, 0.0), sumSplinter(m, 0.0);
  std::vector<bool> inSplinter(m, false);
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) sumRest[a] += d(members[a], members[b]);
  }
  // The splinter's seed: the largest mean distance to the others (all have m - 1 others, so the
  // largest sum), lowest index on ties (members are ascending).
  std::size_t seed = 0;
  for (std::size_t a = 1; a < m; ++a) {
    if (sumRest[a] > sumRest[seed] + tol * static_cast<double>(m - 1)) seed = a;
  }
  auto move = [&](std::size_t s) {
    inSplinter[s] = true;
    for (std::size_t a = 0; a < m; ++a) {
      const double das = d(members[a], members[s]);
      sumRest[a] -= das;
      sumSplinter[a] += das;
    }
  };
  move(seed);
  std::size_t nRest = m - 1, nSplinter = 1;
  while (nRest >= 2) {
    std::size_t best = m;
    double bestGain = 0.0;
    for (std::size_t a = 0; a < m; ++a) {
      if (inSplinter[a]) continue;
      const double gain =
          sumRest[a] / static_cast<double>(nRest - 1) - sumSplinter[a] / static_cast<double>(nSplinter);
      if (gain > tol && (best == m || gain > bestGain + tol)) {
        best = a;
        bestGain = gain;
      }
    }
    if (best == m) break;
    move(best);
    --nRest;
    ++nSplinter;
  }
  Parts parts;
  for (std::size_t a = 0; a < m; ++a) (inSplinter[a] ? parts.second : parts.first).push_back(members[a]);
  return parts;
}

/// Alg. 2's split of one group (>= 2 members, ascending) at its most distant pair. O(g^2).
Parts splitFarthestPair(const std::vector<int>& members, const Distances& d) {
  const double tol = d.tolerance();
  const std::size_t m = members.size();
  int i = members[0], j = members[1];
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) {
      if (d(members[a], members[b]) > d(i, j) + tol) {
        i = members[a];
        j = members[b];
      }
    }
  }
  Parts parts;
  for (int k : members) {
    const bool toI = k == i || (k != j && d(k, i) <= d(k, j) + tol);
    (toI ? parts.first : parts.second).push_back(k);
  }
  return parts;
}

/// The split loop shared by both methods (docs/algorithm.md §4).
Grouping divisive(const std::vector<Vec2>& points, const GroupingParams& params, double Group::*selectionKey,
                  const std::function<Parts(const std::vector<int>&, const Distances&)>& split) {
  const Distances d(points);
  const int n = static_cast<int>(points.size());
  Grouping out;
  if (n == 0) return out;
  if (n == 1) {
    out.groups = {{0}};
    return out;
  }
  const int cap = std::clamp(params.maxGroups, 2, n);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  std::vector<Group> groups{makeGroup(std::move(all), d)};
  for (;;) {
    if (static_cast<int>(groups.size()) >= cap) {
      out.stop = GroupingStop::MaxGroups;
      break;
    }
    // Fewer than n groups, so some group has >= 2 members.
    const int sel = selectGroup(groups, selectionKey, d.tolerance());
    const Group parent = groups[sel];
    if (params.rule == StopRule::Within && groups.size() >= 2 &&
        !(parent.meanDistance > params.groupDistance)) {
      out.stop = GroupingStop::GroupDistance;
      break;
    }
    Parts parts = split(parent.members, d);
    if (parts.second.front() < parts.first.front()) std::swap(parts.first, parts.second);
    GroupSplit record;
    record.first = parts.first;
    record.second = parts.second;
    record.parentDiameter = parent.diameter;
    record.parentMeanDistance = parent.meanDistance;
    record.betweenDistance = between(d, parts.first, parts.second);
    groups.erase(groups.begin() + sel);
    groups.push_back(makeGroup(std::move(parts.first), d));
    groups.push_back(makeGroup(std::move(parts.second), d));
    out.splits.push_back(std::move(record));
    if (params.rule == StopRule::Between && out.splits.back().betweenDistance > params.groupDistance) {
      out.stop = GroupingStop::GroupDistance;
      break;
    }
  }
  for (Group& g : groups) out.groups.push_back(std::move(g.members));
  return out;
}

}  // namespace

Grouping groupDiana(const std::vector<Vec2>& points, const GroupingParams& params) {
  return divisive(points, params, &Group::diameter, splitDiana);
}

Grouping groupFarthestPair(const std::vector<Vec2>& points, const GroupingParams& params) {
  return divisive(points, params, &Group::meanDistance, splitFarthestPair);
}

double groupDiameter(const std::vector<Vec2>& points, const std::vector<int>& members) {
  double best = 0.0;
  for (std::size_t a = 0; a < members.size(); ++a) {
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      best = std::max(best, (points[members[a]] - points[members[b]]).norm());
    }
  }
  return best;
}

double meanInternalDistance(const std::vector<Vec2>& points, const std::vector<int>& members) {
  const std::size_t m = members.size();
  if (m < 2) return 0.0;
  double sum = 0.0;
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = a + 1; b < m; ++b) sum += (points[members[a]] - points[members[b]]).norm();
  }
  return sum / (static_cast<double>(m) * (m - 1) / 2.0);
}

double meanBetweenDistance(const std::vector<Vec2>& points, const std::vector<int>& a,
                           const std::vector<int>& b) {
  if (a.empty() || b.empty()) return 0.0;
  double sum = 0.0;
  for (int x : a) {
    for (int y : b) sum += (points[x] - points[y]).norm();
  }
  return sum / (static_cast<double>(a.size()) * b.size());
}

std::vector<int> groupCenters(const std::vector<std::vector<int>>& groups, const std::vector<double>& fitness,
                              Rng& rng) {
  std::vector<int> centers;
  centers.reserve(groups.size());
  std::vector<int> best;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (groups[g].empty()) throw Error("groupCenters: group " + std::to_string(g) + " is empty");
    best.clear();
    for (int i : groups[g]) {
      if (i < 0 || i >= static_cast<int>(fitness.size())) {
        throw Error("groupCenters: robot " + std::to_string(i) + " has no fitness");
      }
      if (best.empty() || fitness[i] > fitness[best.front()]) {
        best.assign(1, i);
      } else if (fitness[i] == fitness[best.front()]) {
        best.push_back(i);
      }
    }
    centers.push_back(best.size() == 1 ? best.front() : best[rng.index(best.size())]);
  }
  return centers;
}

}  // namespace rbso
