#pragma once
/// @file
/// Grouping of the swarm's pbest positions (paper §3.1, Alg. 2; docs/algorithm.md §4): top-down hierarchical
/// clustering on Euclidean distances, by DIANA (divisive analysis; L. Kaufman and P. J. Rousseeuw,
/// "Finding Groups in Data", Wiley 1990, ch. 6) or by the farthest-pair split printed as the paper's
/// Alg. 2, with the two stop rules docs/algorithm.md §4 names; and the choice of group centres (paper §3.2).
///
/// Split order. Groups are kept in a list in the order they were created. Splitting a group removes
/// it from the list and appends its two parts at the end, the part holding the lower robot index
/// first. So the first split produces groups 0 and 1, and after every split the newest two groups
/// are the last two. Members are ascending within a group.
///
/// Ties. Every comparison treats values within 1e-10 x (the diameter of the whole point set) as
/// equal, so that mathematically equal sums computed in different orders tie. Ties break by the
/// lowest robot index: of a member (DIANA's splinter seed and moves, the farthest pair taken as the
/// lexicographically smallest (i, j)) or of a group (the group holding the lowest robot index is
/// selected). Results are deterministic; no random numbers are used.
///
/// All functions are pure and thread-safe.

#include "rbso/core/geometry.hpp"
#include "rbso/core/rng.hpp"

#include <vector>

namespace rbso {

/// When the split loop stops (docs/algorithm.md §4). Both rules make at least 2 groups when N >= 2 and stop
/// at `maxGroups` groups.
enum class StopRule {
  /// Stop as soon as the newest split's mean between-group distance D (paper eq. 3) exceeds
  /// `groupDistance` (the split that exceeded it is kept). The literal text; the default.
  Between,
  /// Split the selected group only while its mean internal distance exceeds `groupDistance`.
  Within,
};

/// Parameters of the grouping functions.
struct GroupingParams {
  /// m_g: the largest number of groups; values below 2 act as 2, values above N as N.
  int maxGroups = 2;
  /// m_d: the distance threshold of the stop rule, units, >= 0.
  double groupDistance = 250.0;
  /// Which stop rule applies.
  StopRule rule = StopRule::Between;
};

/// Why the split loop ended.
enum class GroupingStop {
  TooFewPoints,   ///< N < 2: nothing to split (0 or 1 group)
  MaxGroups,      ///< the number of groups reached min(max(maxGroups, 2), N)
  GroupDistance,  ///< the stop rule's distance test ended the loop
};

/// One split, as diagnostics: enough to replay the whole hierarchy.
struct GroupSplit {
  std::vector<int> first;           ///< the part holding the lower robot index (ascending)
  std::vector<int> second;          ///< the other part (ascending)
  double parentDiameter = 0.0;      ///< largest distance within the split group, units
  double parentMeanDistance = 0.0;  ///< mean pairwise distance within the split group, units
  double betweenDistance = 0.0;     ///< D of paper eq. 3 between `first` and `second`, units
};

/// The result of a grouping.
struct Grouping {
  /// The groups in split order (see the file comment): a partition of {0, ..., N-1}, members
  /// ascending. Empty for N = 0; one group for N = 1.
  std::vector<std::vector<int>> groups;
  /// The splits in the order they were made (groups.size() - 1 of them).
  std::vector<GroupSplit> splits;
  GroupingStop stop = GroupingStop::TooFewPoints;
};

/// DIANA (Kaufman & Rousseeuw 1990, ch. 6) with the stop rules of docs/algorithm.md §4. Each step splits the
/// group of largest diameter among those with >= 2 members: the member with the largest mean
/// distance to the others seeds a splinter group; then, while some remaining member's (mean distance
/// to the rest) - (mean distance to the splinter) is positive, the largest such member moves over.
/// The last remaining member never moves, so both parts are non-empty.
///
/// Complexity: O(N^2) time and memory for the distance matrix, O(g^2) per split of a group of g
/// members (incremental sums), so O(N^3) in the worst case and O(N^2 log N) for balanced splits.
/// @param points the pbest positions by robot, finite.
/// @throws rbso::Error when a point is not finite.
Grouping groupDiana(const std::vector<Vec2>& points, const GroupingParams& params);

/// The paper's Alg. 2 as printed, with the stop rules of docs/algorithm.md §4: split the selected group at
/// its most distant pair (i, j), i < j, every other member joining the nearer of i and j (i on equal
/// distance); then select the group of largest mean internal distance among those with >= 2 members
/// (the first selected group is the whole swarm).
///
/// Complexity: O(N^2) memory, O(g^2) per split of a group of g members, O(N^3) worst case.
/// @param points the pbest positions by robot, finite.
/// @throws rbso::Error when a point is not finite.
Grouping groupFarthestPair(const std::vector<Vec2>& points, const GroupingParams& params);

/// Largest pairwise distance among `members` of `points` (0 for fewer than 2 members). O(g^2).
double groupDiameter(const std::vector<Vec2>& points, const std::vector<int>& members);
/// Mean pairwise distance among `members` (over unordered pairs; 0 for fewer than 2). O(g^2).
double meanInternalDistance(const std::vector<Vec2>& points, const std::vector<int>& members);
/// D of paper eq. 3: mean distance over all pairs (x in a, y in b); 0 when either is empty.
double meanBetweenDistance(const std::vector<Vec2>& points, const std::vector<int>& a,
                           const std::vector<int>& b);

/// Group centres (paper §3.2, docs/algorithm.md §4): per group, the member of highest pbest fitness; among
/// several members sharing the maximum (exactly equal values, e.g. all 0 before any signal), one
/// drawn uniformly with `rng` (one rng.index() call per such group, none for a unique maximum).
/// @param groups non-empty groups of robot indices into `fitness`.
/// @param fitness pbest fitness by robot.
/// @return the centre's robot index, by group.
/// @throws rbso::Error when a group is empty or names a robot outside `fitness`.
std::vector<int> groupCenters(const std::vector<std::vector<int>>& groups, const std::vector<double>& fitness,
                              Rng& rng);

}  // namespace rbso
