#include "rbso/planning/ompl_planner.hpp"

#include "ompl_catalog.hpp"
#include "ompl_params.hpp"
#include "ompl_space.hpp"
#include "ompl_graph.hpp"
#include "rbso/core/parallel.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/rng.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>
#include <utility>

namespace rbso {
namespace {

using planning_detail::displayValue;
using planning_detail::inferType;
using planning_detail::normalise;
using planning_detail::OmplParamType;
using planning_detail::rangeText;

namespace ob = ompl::base;
namespace og = ompl::geometric;
// The catalog, the exported graph and the problem's pieces (ompl_catalog, ompl_graph, ompl_space).
using namespace ompl_detail;

}  // namespace

// ---------------------------------------------------------------------------------------------

const std::vector<std::string>& omplPlannerNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const PlannerSpec& s : ompl_detail::catalog()) out.push_back(s.name);
    return out;
  }();
  return names;
}

namespace {

UnknownNameError unknownPlanner(const std::string& name) {
  std::string known;
  for (const std::string& n : omplPlannerNames()) known += (known.empty() ? "" : ", ") + n;
  return UnknownNameError({}, "planner.name", "unknown OMPL planner '" + name + "' (known: " + known + ")");
}

}  // namespace

std::string omplPlannerSummary(const std::string& name) {
  const PlannerSpec* spec = findSpec(name);
  if (spec == nullptr) throw unknownPlanner(name);
  return spec->summary;
}

struct OmplPlanner::Impl {
  const CollisionChecker* checker = nullptr;
  const PlannerSpec* spec = nullptr;
  std::uint64_t seed = 1;
  OmplParams params;
  ParamSet paramSet{"planner"};
  std::vector<std::pair<std::string, std::string>> omplValues;  // the user's, normalised, in order
  std::vector<ParamInfo> omplInfo;                              // every OMPL parameter, current values
  RowKind rowKind = RowKind::Pairs;

  struct Roadmap {
    Run run;
    std::unique_ptr<LazyGraph> graph;
    double buildSeconds = 0.0;
    bool complete = false;
  };
  std::map<double, Roadmap> roadmaps;  // by robot radius

  const World& world() const { return checker->world(); }

  // Everything for one run, under the seeding lock. `radius` 0 gives the unshrunk bounds (the probe).
  Run makeRun(double radius, std::uint64_t seedBase, const Vec2* start,
              const std::function<ob::GoalPtr(const ob::SpaceInformationPtr&)>& goal) const {
    Run run;
    run.seeds = std::make_shared<SeedStream>(seedBase);
    seeded(*run.seeds, [&] {
      const Rect& b = world().bounds;
      auto space = std::make_shared<PlaneSpace>(run.seeds);
      ob::RealVectorBounds bounds(2);
      bounds.setLow(0, b.min.x() + radius);
      bounds.setLow(1, b.min.y() + radius);
      bounds.setHigh(0, b.max.x() - radius);
      bounds.setHigh(1, b.max.y() - radius);
      space->setBounds(bounds);
      run.si = std::make_shared<ob::SpaceInformation>(space);
      run.si->setStateValidityChecker(std::make_shared<DiscValidity>(run.si, checker, radius));
      run.si->setMotionValidator(std::make_shared<SweptDiscMotion>(run.si, checker, radius));
      SeedStreamPtr seeds = run.seeds;
      run.si->setValidStateSamplerAllocator(
          [seeds](const ob::SpaceInformation* si) -> ob::ValidStateSamplerPtr {
            return seeded(*seeds, [si] { return std::make_shared<ob::UniformValidStateSampler>(si); });
          });
      run.si->setup();
      auto projection = std::make_shared<PlaneProjection>(space.get());
      const double cell = std::max(b.width(), b.height()) / 20.0;
      projection->setCellSizes({cell, cell});
      projection->setBounds(bounds);
      projection->setup();
      space->registerDefaultProjection(projection);
      run.pdef = std::make_shared<ob::ProblemDefinition>(run.si);
      run.pdef->setOptimizationObjective(std::make_shared<LengthObjective>(run.si, run.seeds));
      if (start != nullptr) {
        ob::ScopedState<> s(space);
        fromVec(*start, s.get());
        run.pdef->addStartState(s);
      }
      if (goal) run.pdef->setGoal(goal(run.si));
      run.planner = spec->make(run.si);
      for (const auto& [key, value] : omplValues) run.planner->params().setParam(key, value);
      if (start != nullptr || spec->kind == RowKind::Roadmap) {  // not for the probe (QRRT needs a start)
        run.planner->setProblemDefinition(run.pdef);
        run.planner->setup();
      }
    });
    return run;
  }

  // ---- results ----

  // A path made honest: from exactly the start, every segment sweptDiscFree (cut at the first that
  // is not), ending exactly at the goal when it reaches or sees it.
  PlanResult finish(std::vector<Vec2> points, const Vec2& start, const Vec2& goal, double r,
                    Clock::time_point t0) const {
    PlanResult result;
    std::vector<Vec2> path{start};
    for (const Vec2& p : points) {
      if (p != path.back()) path.push_back(p);
    }
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (!checker->sweptDiscFree(path[i - 1], path[i], r)) {
        path.resize(i);
        break;
      }
    }
    bool reached = path.back() == goal;
    if (!reached && checker->sweptDiscFree(path.back(), goal, r)) {
      const double scale = std::max(world().bounds.width(), world().bounds.height());
      if (path.size() >= 2 && (path.back() - goal).norm() <= 1e-9 * scale &&
          checker->sweptDiscFree(path[path.size() - 2], goal, r)) {
        path.back() = goal;
      } else {
        path.push_back(goal);
      }
      reached = true;
    }
    result.status = reached ? PlanStatus::ExactSolution
                            : (path.size() > 1 ? PlanStatus::ApproximateSolution : PlanStatus::Timeout);
    result.path = std::move(path);
    result.length = pathLength(result.path);
    result.planningTime = seconds(t0);
    return result;
  }

  // One round of OMPL's PathSimplifier (deterministic for a seed: a fixed amount of work).
  std::vector<Vec2> simplified(const ob::SpaceInformationPtr& si, const std::vector<Vec2>& points,
                               std::uint64_t seedBase) const {
    if (!params.simplify || points.size() < 3) return points;
    og::PathGeometric path(si);
    ob::State* s = si->allocState();
    for (const Vec2& p : points) {
      fromVec(p, s);
      path.append(s);
    }
    si->freeState(s);
    SeedStream seeds(seedBase);
    auto simplifier = seeded(seeds, [&] { return std::make_shared<og::PathSimplifier>(si); });
    simplifier->simplify(path, ob::PlannerTerminationCondition([] { return true; }), true);
    std::vector<Vec2> out;
    out.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toVec(path.getState(i)));
    return out;
  }

  static std::vector<Vec2> points(const og::PathGeometric& path) {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(toVec(path.getState(i)));
    return out;
  }

  // ---- one pair: the ordinary OMPL solve ----

  PlanResult solvePair(const Vec2& start, const Vec2& goal, double r, const StopCondition& stop) const {
    const auto t0 = Clock::now();
    // Already there: informed planners (aitstar, informedrrtstar, sorrtstar) throw on a zero-size
    // informed set instead of answering.
    if (start == goal) return finish({}, start, goal, r, t0);
    const std::uint64_t seedBase = mixSeed(mixPoint(mixPoint(mixSeed(seed, 0x70a1), start), goal), bits(r));
    const double scale = std::max(world().bounds.width(), world().bounds.height());
    Run run = makeRun(r, seedBase, &start, [&](const ob::SpaceInformationPtr& si) {
      auto g = std::make_shared<ob::GoalState>(si);
      ob::ScopedState<> s(si->getStateSpace());
      fromVec(goal, s.get());
      g->setState(s);
      g->setThreshold(1e-9 * scale);
      return g;
    });
    const Clock::time_point deadline = std::min(stop.deadline, t0 + toDuration(params.timeLimit));
    const ob::PlannerStatus status = solve(run, makePtc(stop, deadline, params.iterations));
    std::vector<Vec2> pts;
    if (status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      auto path = std::dynamic_pointer_cast<og::PathGeometric>(run.pdef->getSolutionPath());
      if (path) pts = simplified(run.si, points(*path), mixSeed(seedBase, 1));
    }
    return finish(std::move(pts), start, goal, r, t0);
  }

  ob::PlannerStatus solve(Run& run, const ob::PlannerTerminationCondition& ptc) const {
    try {
      return run.planner->solve(ptc);
    } catch (const ompl::Exception& e) {
      throw Error("ompl planner " + spec->name + ": " + e.what());
    }
  }

  static Clock::duration toDuration(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(std::min(s, 1e9)));
  }

  // ---- rows by graph search ----

  LazyGraph exportGraph(const ob::Planner& planner, const ob::SpaceInformationPtr& si, const Vec2* root,
                        int* rootIndex) const {
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    std::vector<Vec2> vertices(data.numVertices());
    std::vector<std::pair<int, int>> edges;
    std::vector<unsigned int> out;
    for (unsigned int i = 0; i < data.numVertices(); ++i) {
      vertices[i] = toVec(data.getVertex(i).getState());
      data.getEdges(i, out);
      for (unsigned int j : out) edges.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
    if (rootIndex != nullptr) {
      *rootIndex = -1;
      for (std::size_t i = 0; i < vertices.size() && root != nullptr; ++i) {
        if (vertices[i] == *root) {
          *rootIndex = static_cast<int>(i);
          break;
        }
      }
    }
    return LazyGraph(std::move(vertices), edges, !spec->lazyEdges);
  }

  std::vector<PlanResult> fromRoutes(const std::vector<Route>& routes, const ob::SpaceInformationPtr& si,
                                     const Vec2& start, const std::vector<Vec2>& goals, double r,
                                     std::uint64_t seedBase, Clock::time_point t0) const {
    std::vector<PlanResult> results(goals.size());
    for (std::size_t g = 0; g < goals.size(); ++g) {
      std::vector<Vec2> pts = routes[g].path;
      if (routes[g].kind != RouteKind::None) pts = simplified(si, pts, mixPoint(seedBase, goals[g]));
      results[g] = finish(std::move(pts), start, goals[g], r, t0);
    }
    const double shared = seconds(t0) / static_cast<double>(std::max<std::size_t>(goals.size(), 1));
    for (PlanResult& res : results) res.planningTime = shared;
    return results;
  }

  Roadmap& roadmap(double r, const StopCondition& stop) {
    auto it = roadmaps.find(r);
    if (it == roadmaps.end()) {
      Roadmap fresh;
      fresh.run = makeRun(r, mixSeed(mixSeed(seed, 0x4d4d), bits(r)), nullptr, nullptr);
      it = roadmaps.emplace(r, std::move(fresh)).first;
    }
    Roadmap& rm = it->second;
    if (!rm.complete) {
      const auto t0 = Clock::now();
      const std::size_t target = static_cast<std::size_t>(params.roadmapVertices);
      const Clock::time_point deadline =
          std::min(stop.deadline, t0 + toDuration(params.roadmapTime - rm.buildSeconds));
      ob::Planner& planner = *rm.run.planner;
      const ob::PlannerTerminationCondition ptc([&] {
        return spec->milestones(planner) >= target || stop.cancelled() || Clock::now() >= deadline;
      });
      try {
        spec->grow(planner, ptc);
      } catch (const ompl::Exception& e) {
        throw Error("ompl planner " + spec->name + ": " + e.what());
      }
      const bool gaveUp = !ptc();  // the planner stopped on its own (SPARS: max_failures)
      rm.buildSeconds += seconds(t0);
      rm.complete = gaveUp || spec->milestones(planner) >= target || rm.buildSeconds >= params.roadmapTime;
      rm.graph = std::make_unique<LazyGraph>(exportGraph(planner, rm.run.si, nullptr, nullptr));
    }
    return rm;
  }

  // A single query with grow_until_solved: as OMPL's PRM::solve does, the roadmap keeps growing
  // (its milestone target doubling each round) until the query is solved, time_limit has passed,
  // the stop condition ends it, or the planner stops adding milestones.
  PlanResult roadmapQuery(const Vec2& start, const Vec2& goal, double r, const StopCondition& stop) {
    const auto t0 = Clock::now();
    PlanResult result = roadmapRow(start, {goal}, r, stop).front();
    if (!params.growUntilSolved) return result;
    const Clock::time_point deadline = std::min(stop.deadline, t0 + toDuration(params.timeLimit));
    Roadmap& rm = roadmaps.at(r);
    ob::Planner& planner = *rm.run.planner;
    while (!result.solved() && !stop.cancelled() && Clock::now() < deadline) {
      const std::size_t before = spec->milestones(planner);
      const std::size_t target = 2 * std::max<std::size_t>(before, 1);
      const ob::PlannerTerminationCondition ptc([&] {
        return spec->milestones(planner) >= target || stop.cancelled() || Clock::now() >= deadline;
      });
      const auto grown = Clock::now();
      try {
        spec->grow(planner, ptc);
      } catch (const ompl::Exception& e) {
        throw Error("ompl planner " + spec->name + ": " + e.what());
      }
      rm.buildSeconds += seconds(grown);
      if (spec->milestones(planner) == before) break;  // nothing added (e.g. SPARS gave up)
      rm.graph = std::make_unique<LazyGraph>(exportGraph(planner, rm.run.si, nullptr, nullptr));
      result = roadmapRow(start, {goal}, r, stop).front();
    }
    return result;
  }

  std::vector<PlanResult> roadmapRow(const Vec2& start, const std::vector<Vec2>& goals, double r,
                                     const StopCondition& stop) {
    const auto t0 = Clock::now();
    Roadmap& rm = roadmap(r, stop);
    const std::vector<Route> routes =
        rm.graph->routes(*checker, r, start, -1, goals, params.connectNeighbors);
    const std::uint64_t seedBase = mixSeed(mixPoint(mixSeed(seed, 0x726f), start), bits(r));
    return fromRoutes(routes, rm.run.si, start, goals, r, seedBase, t0);
  }

  std::vector<PlanResult> treeRow(const Vec2& start, const std::vector<Vec2>& goals, double r,
                                  const StopCondition& stop) const {
    const auto t0 = Clock::now();
    std::uint64_t seedBase = mixSeed(mixPoint(mixSeed(seed, 0x7472), start), bits(r));
    for (const Vec2& g : goals) seedBase = mixPoint(seedBase, g);
    Run run = makeRun(r, seedBase, &start, [&](const ob::SpaceInformationPtr& si) {
      return std::make_shared<RowGoal>(si, goals);
    });
    const Clock::time_point deadline = std::min(stop.deadline, t0 + toDuration(params.timeLimit));
    solve(run, makePtc(stop, deadline, params.iterations));
    int root = -1;
    LazyGraph graph = exportGraph(*run.planner, run.si, &start, &root);
    const std::vector<Route> routes = graph.routes(*checker, r, start, root, goals, params.connectNeighbors);
    return fromRoutes(routes, run.si, start, goals, r, seedBase, t0);
  }

  // Worker threads for pairs and rows: `threads` within the thread budget (rbso/core/parallel.hpp);
  // multi-threaded OMPL planners run alone.
  std::size_t workers() const { return spec->multiThreaded ? 1 : workerCount(params.threads); }

  std::vector<PlanResult> pairsRow(const Vec2& start, const std::vector<Vec2>& goals, double r,
                                   const StopCondition& stop, std::size_t threads) const {
    std::vector<PlanResult> results(goals.size());
    parallelFor(goals.size(), threads,
                [&](std::size_t i) { results[i] = solvePair(start, goals[i], r, stop); });
    return results;
  }

  // One row of valid queries (the base class has refused invalid ones), by the row strategy.
  // Roadmap rows grow the shared roadmap, so only tree and pairs rows may run concurrently.
  std::vector<PlanResult> row(const Vec2& start, const std::vector<Vec2>& goals, double r,
                              const StopCondition& stop, std::size_t pairThreads) {
    switch (rowKind) {
      case RowKind::Roadmap:
        return roadmapRow(start, goals, r, stop);
      case RowKind::Tree:
        return treeRow(start, goals, r, stop);
      case RowKind::Pairs:
        break;
    }
    return pairsRow(start, goals, r, stop, pairThreads);
  }
};

OmplPlanner::OmplPlanner(const PlannerContext& context, const std::string& name)
    : Planner(context.collision, "ompl planner " + name), impl_(std::make_unique<Impl>()) {
  silenceOmpl();
  Impl& m = *impl_;
  m.spec = findSpec(name);
  if (m.spec == nullptr) throw unknownPlanner(name);
  m.checker = context.collision;
  m.seed = context.seed;
  const PlannerSpec& spec = *m.spec;
  const bool roadmap = spec.kind == RowKind::Roadmap;
  m.params.rowStrategy = spec.kind == RowKind::Tree ? "tree" : "pairs";
  m.params.iterations = spec.defaultIterations;
  ParamSet& ps = m.paramSet;
  ps.add("time_limit", m.params.timeLimit, Interval::positive(),
         roadmap ? "s per query: the most a grow_until_solved query grows the roadmap (graph searches take "
                   "milliseconds)"
                 : "s per query: one solve, one pair of a pairs row, or the tree of a tree row")
      .add("simplify", m.params.simplify, "run one round of OMPL's PathSimplifier on every path")
      .add("objective", m.params.objective, {"path_length"}, "optimisation objective");
  if (roadmap) {
    ps.add("roadmap_vertices", m.params.roadmapVertices, Interval::closed(1, 1e8),
           "milestones the roadmap is grown to, once per robot radius (deterministic)")
        .add("roadmap_time", m.params.roadmapTime, Interval::positive(),
             "s, most time spent growing the roadmap, over all queries")
        .add("grow_until_solved", m.params.growUntilSolved,
             "single queries: keep growing the roadmap (doubling it) until solved or time_limit, as OMPL's "
             "PRM::solve; off in missions (a fixed roadmap is reproducible); rbso plan turns it on");
  } else {
    ps.add("iterations", m.params.iterations, Interval::closed(0, 2e9),
           "stop a run after this many termination checks (~iterations), 0: time_limit only; deterministic")
        .add("threads", m.params.threads, Interval::closed(0, 1024),
             "worker threads for pairs and matrix rows, 0: one per hardware thread; results do not depend on "
             "it");
  }
  if (roadmap || spec.treeCapable) {
    ps.add("connect_neighbors", m.params.connectNeighbors, Interval::closed(1, 1e6),
           "nearest graph vertices a start or goal is joined to in graph searches");
  }
  if (spec.treeCapable) {
    ps.add("row_strategy", m.params.rowStrategy, {"tree", "pairs"},
           "planRows: one tree per row (tree) or one solve per pair (pairs)");
  }
  ParamEntries own, ompl;
  for (const ParamEntry& e : context.params) (ps.has(e.key) ? own : ompl).push_back(e);
  ps.bind(own);
  m.rowKind = roadmap ? RowKind::Roadmap : (m.params.rowStrategy == "tree" ? RowKind::Tree : RowKind::Pairs);

  // The OMPL parameters, checked on a probe planner.
  Run probe = m.makeRun(0.0, m.seed, nullptr, nullptr);
  ob::ParamSet& ops = probe.planner->params();
  std::map<std::string, OmplParamType> types;
  for (const auto& [key, param] : ops.getParams())
    types[key] = inferType(param->getRangeSuggestion(), param->getValue());
  for (const ParamEntry& e : ompl) {
    const std::string key = "planner." + e.key;
    if (!ops.hasParam(e.key)) {
      std::string valid;
      for (const ParamInfo& info : ps.describe()) valid += (valid.empty() ? "" : ", ") + info.key;
      for (const auto& kv : ops.getParams()) valid += ", " + kv.first;
      throw ConfigError(e.where, key, "unknown parameter of " + name + " (valid: " + valid + ")");
    }
    std::string value, why;
    if (!normalise(types[e.key], e.value, value, why)) throw ConfigError(e.where, key, why);
    bool ok = false;
    try {
      ok = ops.setParam(e.key, value);
    } catch (const std::exception& ex) {
      throw ConfigError(e.where, key, std::string("OMPL rejects '") + e.value + "': " + ex.what());
    }
    if (!ok) throw ConfigError(e.where, key, "OMPL rejects '" + e.value + "'");
    m.omplValues.emplace_back(e.key, value);
  }
  for (const auto& [key, param] : ops.getParams()) {
    const OmplParamType& t = types[key];
    m.omplInfo.push_back({key, t.type, rangeText(t, param->getRangeSuggestion()),
                          displayValue(t, param->getValue()),
                          "OMPL " + probe.planner->getName() + " parameter"});
  }
}

OmplPlanner::~OmplPlanner() = default;

const std::string& OmplPlanner::name() const { return impl_->spec->name; }
const OmplParams& OmplPlanner::settings() const { return impl_->params; }

std::string OmplPlanner::rowStrategy() const {
  switch (impl_->rowKind) {
    case RowKind::Roadmap:
      return "roadmap";
    case RowKind::Tree:
      return "tree";
    case RowKind::Pairs:
      break;
  }
  return "pairs";
}

PlannerCaps OmplPlanner::caps() const {
  PlannerCaps caps;
  caps.multiQuery = impl_->rowKind == RowKind::Roadmap;
  caps.reactive = false;
  caps.optimizing = impl_->spec->optimizing;
  caps.deterministic =
      !impl_->spec->multiThreaded && (impl_->rowKind == RowKind::Roadmap || impl_->params.iterations > 0);
  caps.rowSearch = impl_->rowKind != RowKind::Pairs;
  return caps;
}

std::vector<ParamInfo> OmplPlanner::params() const {
  std::vector<ParamInfo> out = impl_->paramSet.describe();
  out.insert(out.end(), impl_->omplInfo.begin(), impl_->omplInfo.end());
  return out;
}

PlanResult OmplPlanner::solve(const PlanRequest& request, const StopCondition& stop) {
  Impl& m = *impl_;
  if (m.rowKind == RowKind::Roadmap)
    return m.roadmapQuery(request.start, request.goal, request.robotRadius, stop);
  return m.solvePair(request.start, request.goal, request.robotRadius, stop);
}

std::vector<PlanResult> OmplPlanner::solvePairs(const std::vector<PlanRequest>& requests,
                                                const StopCondition& stop) {
  Impl& m = *impl_;
  if (m.rowKind != RowKind::Pairs) return Planner::solvePairs(requests, stop);
  // Each pair is seeded by its query, so the answers equal solve()'s whatever the thread count.
  std::vector<PlanResult> results(requests.size());
  parallelFor(requests.size(), m.workers(), [&](std::size_t i) { results[i] = solve(requests[i], stop); });
  return results;
}

std::vector<std::vector<PlanResult>> OmplPlanner::solveRows(const RowsRequest& request,
                                                            const StopCondition& stop) {
  Impl& m = *impl_;
  const double r = request.robotRadius;
  std::vector<std::vector<PlanResult>> rows(request.starts.size());
  if (request.starts.size() == 1) {  // one row: its pairs may use the workers
    rows[0] = m.row(request.starts[0], request.goals, r, stop, m.workers());
  } else if (m.rowKind == RowKind::Roadmap) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      rows[i] = m.row(request.starts[i], request.goals, r, stop, 1);
  } else {
    // Tree rows and pairs rows are independent and seeded by their query: one row per worker.
    parallelFor(rows.size(), m.workers(),
                [&](std::size_t i) { rows[i] = m.row(request.starts[i], request.goals, r, stop, 1); });
  }
  return rows;
}

}  // namespace rbso
