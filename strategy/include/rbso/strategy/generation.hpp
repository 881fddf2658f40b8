#pragma once
/// @file
/// BSO new-position generation (Y. Shi, "Brain Storm Optimization Algorithm", ICSI 2011; paper
/// §3.2; docs/algorithm.md §5), with every draw exposed as a GoalDraw so that the mission trace and the tests
/// can see which base each goal came from.
///
/// The random draws of one goal, in this order, all from the Rng passed in:
///  1. u = uniform(): one group when u < p_one, else two groups. With a single group the two-group
///     branch falls back to the one-group branch (the draw is still made).
///  2. The first group, with probability proportional to its size: t = index(total members); the
///     group holding position t when the groups' members are laid end to end in list order.
///  3. Two groups only: the second group among the others, proportional to size, the same way:
///     t = index(total members - size of the first group), skipping the first group.
///  4. v = uniform(): centres when v < p_center, else members. One draw serves both groups.
///  5. Members only: index(size) per chosen group, in group order (first, then second).
///  6. Two groups only: w = uniform(); base = w x1 + (1 - w) x2.
///  7. The step: xi = stepFactor(k, K, slope) * uniform(), then normal() for x and for y;
///     candidate = base + xi * step_scale * (nx, ny), brought into the bounds shrunk by the radius:
///     clamped onto their edge (the paper's rule), or reflected off it (GenerationParams::boundary).
///  8. While the candidate is not free (CollisionChecker::discFree(candidate, radius)) and fewer than
///     `redraws` redraws were made, step 7 is repeated (xi's uniform and the normal pair are drawn
///     anew; the base stays).
///  9. If still not free: the candidate moves to the nearest free point (nearestFreePoint(); no
///     random numbers).

#include "rbso/core/collision_checker.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/rng.hpp"

#include <optional>
#include <vector>

namespace rbso {

/// How a candidate outside the bounds (shrunk by the robot radius) is brought back in.
enum class BoundaryRule {
  Clamp,    ///< onto the nearest point of the bounds (the paper's rule: such goals sit on the edge)
  Reflect,  ///< mirrored off the edge it crossed, repeatedly until inside (a step keeps its length)
};

/// Parameters of new-position generation (docs/algorithm.md §5).
struct GenerationParams {
  double pOne = 0.4;       ///< probability of a one-group base, [0, 1]
  double pCenter = 0.8;    ///< probability of centres rather than random members, [0, 1]
  double stepScale = 500;  ///< step_scale: the noise's standard deviation at xi = 1, units, >= 0
  double slope = 20;       ///< the logsig's slope (BSO's k), iterations, > 0
  int redraws = 20;        ///< noise redraws for a goal that is not free, >= 0
  BoundaryRule boundary = BoundaryRule::Clamp;  ///< candidates outside the bounds
};

/// Where a goal's base came from.
enum class BaseKind {
  OneCenter,   ///< one group's centre
  OneMember,   ///< a uniformly drawn member of one group
  TwoCenters,  ///< w x1 + (1 - w) x2 of two groups' centres
  TwoMembers,  ///< w x1 + (1 - w) x2 of one random member of each of two groups
};

/// True for OneCenter and TwoCenters.
inline bool isCenterBase(BaseKind kind) {
  return kind == BaseKind::OneCenter || kind == BaseKind::TwoCenters;
}
/// True for OneCenter and OneMember.
inline bool isOneGroupBase(BaseKind kind) {
  return kind == BaseKind::OneCenter || kind == BaseKind::OneMember;
}

/// Everything about one generated goal.
struct GoalDraw {
  BaseKind kind = BaseKind::OneCenter;  ///< where the base came from
  int firstGroup = -1;                  ///< index into the groups
  int secondGroup = -1;                 ///< -1 for one-group bases
  int firstRobot = -1;                  ///< robot whose point is x1
  int secondRobot = -1;                 ///< robot whose point is x2; -1 for one-group bases
  double weight = 1.0;                  ///< w, the weight of x1 (1 for one-group bases)
  Vec2 base{0.0, 0.0};                  ///< the base before the step
  double xi = 0.0;                      ///< xi of the last step drawn
  Vec2 step{0.0, 0.0};                  ///< the last step drawn, xi * step_scale * N(0, I), before clamping
  Vec2 goal{0.0, 0.0};                  ///< the final goal: inside the bounds and free for the radius
  int redraws = 0;                      ///< how many times the step was redrawn
  bool repaired = false;                ///< the goal was moved to the nearest free point
};

/// logsig((0.5 K - k) / slope) with logsig(x) = 1 / (1 + e^-x): the step-size factor of BSO.
/// @param iteration k >= 0; @param budget K = T_g / m_s; @param slope > 0.
double stepFactor(int iteration, int budget, double slope);

/// Generates goals from groups, their centres and the robots' points (docs/algorithm.md §5) against one
/// collision checker. Stateless apart from its configuration; draw() is const and thread-safe for
/// distinct Rngs.
class GoalGenerator {
 public:
  /// @param collision the free-space test (discFree); must outlive the generator.
  /// @param robotRadius r >= 0, units: goals are free for a disc of this radius.
  /// @param params see GenerationParams.
  /// @throws rbso::Error when a parameter is out of range.
  GoalGenerator(const CollisionChecker& collision, double robotRadius, GenerationParams params);

  /// Draws one goal (the draw order is in the file comment). O(M) for M group members, plus at most
  /// redraws + 1 discFree() calls, plus nearestFreePoint() when those all fail.
  /// @param groups non-empty groups of robot indices into `points`, at least one.
  /// @param centers the centre robot of each group.
  /// @param points the points the groups refer to (pbest positions).
  /// @param iteration k; @param budget K (see stepFactor()).
  /// @param rng the mission's generator; the only source of randomness.
  /// @throws rbso::Error when groups/centres are malformed or no free point exists in the map.
  GoalDraw draw(const std::vector<std::vector<int>>& groups, const std::vector<int>& centers,
                const std::vector<Vec2>& points, int iteration, int budget, Rng& rng) const;

  /// `p` clamped to the bounds shrunk by the robot radius (to their middle on an axis narrower
  /// than the robot's diameter).
  Vec2 clamp(const Vec2& p) const;
  /// `p` brought into the bounds shrunk by the robot radius by params().boundary: clamp(), or per
  /// axis the mirror image folded into [lo, hi] (x -> lo + f, f = (x - lo) mod 2w folded back past
  /// w = hi - lo), so a point inside is unchanged and one just outside lands just inside.
  Vec2 intoBounds(const Vec2& p) const;

  /// The nearest free point to `p`, by a bounded search: `p` itself, then rings of radius m h
  /// (m = 1, 2, ...; h = r / 4, or 1/4000 of the larger map side when r = 0) around it, each with
  /// ceil(2 pi m) candidates evenly spaced counter-clockwise from +x, nearest ring first, first free
  /// candidate wins; rings stop beyond the farthest corner of the shrunk bounds. Candidates on a ring
  /// are at most h apart, so for free regions wider than h the result is no more than about 2 h
  /// farther than the true nearest free point. Always terminates, after O((D / h)^2) discFree()
  /// calls at most, D the map diagonal (a goal deep inside a large obstacle costs (depth / h)^2).
  /// @return nullopt when no candidate is free (no free space for the radius).
  std::optional<Vec2> nearestFreePoint(const Vec2& p) const;

  const GenerationParams& params() const { return params_; }

 private:
  const CollisionChecker* collision_;
  double radius_;
  GenerationParams params_;
};

}  // namespace rbso
