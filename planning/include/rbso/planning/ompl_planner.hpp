#pragma once
/// @file
/// The geometric planners of OMPL 1.5 (I. A. Sucan, M. Moll and L. E. Kavraki, "The Open Motion
/// Planning Library", IEEE Robotics & Automation Magazine 19(4), 2012) behind rbso::Planner
/// (docs/algorithm.md §7): one adapter, OmplPlanner, parameterised by the OMPL planner's lowercase name
/// (omplPlannerNames()). OMPL types stay in planning/src; this header names none of them.
///
/// The problem: the centre of a disc robot of radius r in the plane (RealVectorStateSpace(2), bounds
/// the map's shrunk by r). A state is valid when CollisionChecker::discFree(p, r); a motion when
/// CollisionChecker::sweptDiscFree(a, b, r) (a custom MotionValidator, exact for any segment length,
/// so no returned path penetrates an obstacle whatever OMPL's validity resolution). The adapter checks
/// every segment of every returned path once more and cuts a path at the first invalid one (never seen
/// in practice; the result is then approximate). Objective: path length.
///
/// How a query is answered depends on the planner's kind (rowStrategy()):
/// - roadmap (prm, prmstar, lazyprm, lazyprmstar, spars, spars2): the roadmap is grown ONCE per robot
///   radius, on the first query, to `roadmap_vertices` milestones (or `roadmap_time` seconds; SPARS and
///   SPARS2 stop earlier at their own max_failures), and kept for the planner's lifetime (obstacles
///   are static). plan() and planRows() are graph searches on a copy of it: a goal in straight sight
///   of the start gets the segment; otherwise the start is joined to its `connect_neighbors` nearest
///   milestones, ONE Dijkstra from the start serves the whole row, and each goal takes the best of
///   its nearest milestones it can be joined to. PRM(*) and SPARS(2) edges were checked by OMPL with
///   the same motion validator; LazyPRM(*) leave theirs unchecked and Dijkstra checks an edge when it
///   would settle a vertex (cached for the planner's lifetime). plan() gives the same path as the row
///   entry for that goal.
/// - tree (default for the asymptotically (near-)optimal tree planners rrtstar, informedrrtstar,
///   sorrtstar, rrtsharp, rrtxstatic, lbtrrt, sst, fmt; optional for rrt, lazyrrt, trrt, est,
///   projest, kpiece1, stride, pdst, rlrt, prrt): plan() is the ordinary OMPL solve with the real
///   goal; planRows() grows ONE tree from the robot's start for `iterations` (default 500 for these
///   planners but fmt, which ends on its own, so missions repeat exactly) or `time_limit`, whichever
///   ends first, towards a goal that is
///   never satisfied but samples the row's goals (so goal-biased planners grow towards them), then
///   searches that tree like a roadmap (one Dijkstra, each goal joined to its nearest tree vertices).
/// - pairs (all other planners; optional for the tree-capable ones above): plan() is the ordinary OMPL
///   solve; planRows() solves each (start, goal) pair with a fresh planner and the pair's own seed, on
///   `threads` threads. Planners that stop at their first solution (rrtconnect, ...) answer a pair in
///   milliseconds; anytime planners (bitstar, abitstar, aitstar, cforest, aps) use their whole
///   `time_limit` per pair.
/// planRows() (a whole matrix, what the path_length cost model calls) computes tree and pairs rows one
/// per worker thread (`threads`); roadmap rows run one after the other on the shared roadmap.
/// Lazy allocation (rbso::LazyAllocator): roadmap and tree planners report caps().rowSearch, so a
/// robot's whole row is planned on its first need, exactly the row the full evaluation computes (a
/// tree row is seeded by its start, radius and goals, a roadmap row searches the mission's roadmap):
/// lazy and full see the same costs. Pairs planners plan only the asked pairs (planPairs(), on
/// `threads` threads, each seeded by its query as plan() is).
/// With `simplify` every path gets one round of OMPL's PathSimplifier::simplify (shortcuts, B-spline
/// smoothing, vertex reduction; a fixed amount of work, so deterministic for a seed); the cost
/// reported is the length of the simplified path, which is the path returned, i.e. the one the
/// robot drives. Graph-search rows report the row's time shared equally as each planningTime.
///
/// Results: ExactSolution (the path ends exactly at the goal); ApproximateSolution (OMPL's approximate
/// solution, or for graph searches the reachable vertex closest to the goal); Timeout (nothing); the
/// start and goal are checked with discFree before OMPL is called (InvalidStart, InvalidGoal). An
/// approximate path whose end sees the goal (sweptDiscFree) is completed to an exact one.
///
/// Determinism: OMPL seeds every ompl::RNG from one process-wide generator (ompl::RNG::setSeed). The
/// adapter builds each run's planner, samplers, informed samplers and path simplifier under one
/// process-wide lock after seeding that generator from the run's own seed, derived from the planner
/// seed and the query (start, goal(s), radius); state samplers get local seeds as well. So the same
/// seed and query give the same result, independent of the call history, of `threads` and of other
/// planners running concurrently, PROVIDED the run ends by a deterministic criterion: a roadmap grown
/// to `roadmap_vertices` (the default), a planner that finds its solution before `time_limit`, or an
/// `iterations` limit. A run ended by `time_limit` depends on machine speed; multi-threaded OMPL
/// planners (prrt, psbl, cforest, aps) are never deterministic. caps().deterministic says which case
/// holds for the configuration. OMPL's console output is switched off (libraries do not print).
///
/// Cost, measured with bench/ompl_bench.cpp (paper map 1000 x 1000, 20 rectangles, r = 5, 2 cores,
/// time_limit 0.04): one 20 x 20 path-length matrix (20 planRows rows) takes 70-120 ms for prm,
/// prmstar and lazyprmstar once the 2000-milestone roadmap exists (the first matrix, which builds it,
/// 0.2-0.4 s), at 1.004 x the geodesic optimum; about 0.9 s for rrtstar (20 trees of 0.04 s, 1.007-1.01
/// x); 35-85 ms for rrtconnect (pairs on 2 threads, 1.22 x). A graph-search row costs O(E log E) for
/// Dijkstra plus O(V) per start or goal for its nearest vertices; exporting a roadmap or tree from OMPL
/// (PlannerData) about 10 us per vertex.
///
/// Not offered from OMPL 1.5.2's geometric planners: VFRRT (needs a vector field over the space),
/// ThunderRetrieveRepair and LightningRetrieveRepair (parts of the experience frameworks, they repair
/// paths from an experience database) and LazyLBTRRT (aborts the process: an assertion in
/// LPAstarOnGraph::removeEdge fails when an edge at the start is invalid; Debian's libompl keeps
/// assertions) and XXL (OMPL 1.5.2's decomposition throws "Region out of bounds" during paper
/// missions). TSRRT runs with the plane as its task space.

#include "rbso/core/params.hpp"
#include "rbso/core/planner.hpp"

#include <memory>
#include <string>
#include <vector>

namespace rbso {

/// The adapter's own parameters (section "planner"); the OMPL planner's parameters come on top, by
/// their OMPL names (`range`, `goal_bias`, `max_nearest_neighbors`, ...).
struct OmplParams {
  /// Seconds per query, > 0: one plan(), one pair of a pairs row, or the tree growth of a tree row
  /// (roadmap planners accept the key but do not need it). Also caps iteration-limited runs.
  /// Longer: better paths from anytime planners, slower queries.
  double timeLimit = 0.05;
  /// Run OMPL's PathSimplifier on every path (the simplified path is the one returned and costed).
  bool simplify = true;
  /// Optimisation objective: path_length (the only one so far).
  std::string objective = "path_length";
  /// Checks of OMPL's termination condition after which a run stops (about one per planner
  /// iteration), >= 0; 0: off. With a limit reached before `time_limit`, results repeat exactly for
  /// a seed. Not a key of roadmap planners (their roadmap stops at roadmapVertices). Default 500 for
  /// the anytime tree planners (rrtstar, informedrrtstar, sorrtstar, rrtsharp, rrtxstatic, lbtrrt,
  /// sst), 0 for the others (they stop at their first solution or, fmt, their sample set's end).
  int iterations = 0;
  /// Roadmap planners: milestones to grow the roadmap to, >= 1 (deterministic). More: shorter paths,
  /// longer construction (PRM* with 2000 milestones: ~0.1 s on the 1000 x 1000 paper map).
  int roadmapVertices = 2000;
  /// Roadmap planners: most seconds spent growing the roadmap, over all queries, > 0; a roadmap cut
  /// by this cap (or by a query's stop condition) depends on timing. SPARS/SPARS2 usually stop on
  /// their own max_failures before either limit.
  double roadmapTime = 2.0;
  /// Roadmap planners, single queries (plan()): keep growing the roadmap, its milestones doubling
  /// each round, until the query is solved or timeLimit (or the stop condition) ends it, as OMPL's
  /// PRM::solve does. Off by default (missions keep a fixed, reproducible roadmap); `rbso plan`
  /// turns it on unless given. Rows (planRows) never grow past roadmapVertices.
  bool growUntilSolved = false;
  /// Roadmap and tree rows: nearest graph vertices a start or goal is joined to, >= 1 (when none of
  /// them can be joined, up to 8 times as many are tried). More: slightly shorter paths, more checks.
  int connectNeighbors = 10;
  /// Worker threads for the pairs of a row and the rows of a matrix, >= 0; 0: one per hardware
  /// thread. Results do not depend on it.
  /// Multi-threaded OMPL planners (prrt, psbl, cforest, aps) solve their pairs one at a time.
  int threads = 0;
  /// Tree-capable planners: how planRows answers a row, tree | pairs (see the file comment). The
  /// default depends on the planner: tree for the optimizing ones, pairs for the others.
  std::string rowStrategy = "pairs";
};

/// The lowercase names of the OMPL planners the adapter offers, alphabetically.
const std::vector<std::string>& omplPlannerNames();
/// One-line summary of an OMPL planner (algorithm, reference, what planRows does).
/// @throws UnknownNameError for a name not in omplPlannerNames().
std::string omplPlannerSummary(const std::string& name);

/// An OMPL geometric planner for a disc robot (see the file comment). Not thread-safe: one instance
/// per thread (pairs rows use worker threads internally). Robot radii are cached: the first query of a
/// radius builds its structures (roadmaps), later ones reuse them.
class OmplPlanner : public Planner {
 public:
  /// @param context collision checker (must be set and outlive the planner), planner.* entries and
  ///        the seed.
  /// @param name an entry of omplPlannerNames().
  /// @throws ConfigError at the entry's location with key "planner.<key>" for an unknown key (listing
  ///         the valid ones: the adapter's and the OMPL planner's) or a value that does not parse, is
  ///         out of range, or that OMPL rejects; UnknownNameError for an unknown planner name; Error
  ///         when context.collision is null.
  OmplPlanner(const PlannerContext& context, const std::string& name);
  ~OmplPlanner() override;

  /// multiQuery for roadmaps; optimizing for asymptotically (near-)optimal planners; deterministic as
  /// explained in the file comment.
  PlannerCaps caps() const override;
  /// The adapter's parameters, then the OMPL planner's (current values; OMPL's suggested ranges, whose
  /// lower end is enforced).
  std::vector<ParamInfo> params() const override;

  /// The OMPL planner's lowercase name.
  const std::string& name() const;
  /// The bound adapter parameters.
  const OmplParams& settings() const;
  /// How a row is answered: "roadmap", "tree" or "pairs".
  std::string rowStrategy() const;

 protected:
  /// One query (see the file comment). OMPL runs get time_limit and roadmap growth roadmap_time,
  /// both ending at `stop` at the latest; graph searches and the simplification round are not
  /// interrupted (milliseconds).
  /// @throws Error when OMPL throws (e.g. a combination of its parameters it refuses at run time).
  PlanResult solve(const PlanRequest& request, const StopCondition& stop) override;
  /// Pairs planners: the pairs on `threads` worker threads, each as solve() answers it. Roadmap and
  /// tree planners answer rows (caps().rowSearch): solve() per request.
  std::vector<PlanResult> solvePairs(const std::vector<PlanRequest>& requests,
                                     const StopCondition& stop) override;
  /// By graph search (roadmap, tree) or per pair (pairs); see the file comment. Roadmap rows one
  /// after the other (they share the roadmap), tree and pairs rows one per worker thread; a single
  /// pairs row spreads its pairs over the workers. The same answers whatever the thread count.
  std::vector<std::vector<PlanResult>> solveRows(const RowsRequest& request,
                                                 const StopCondition& stop) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rbso
