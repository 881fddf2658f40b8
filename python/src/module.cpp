// The Python module rbso._rbso (pybind11): the C++ library as the `rbso` package wraps it
// (python/rbso/__init__.py holds the Python-side API: names, dicts, numpy and pandas).
//
// The GIL is released while C++ runs a mission, a query, a matrix or an experiment; strategies
// and planners written in Python take it back for each call. Ctrl-C (SIGINT, as Jupyter's
// "interrupt") is noticed within a few steps: the mission stops (rbso::Interrupted) and
// KeyboardInterrupt is raised, with nothing written.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/format.hpp"
#include "rbso/experiments/bench.hpp"
#include "rbso/formats/experiment.hpp"
#include "rbso/formats/grid_formats.hpp"
#include "rbso/formats/map_io.hpp"
#include "rbso/formats/scenario.hpp"
#include "rbso/reports/json.hpp"
#include "rbso/reports/run_output.hpp"
#include "rbso/reports/run_render.hpp"
#include "rbso/reports/svg.hpp"
#include "rbso/setup/mission_setup.hpp"
#include "rbso/setup/query_planner.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

namespace py = pybind11;

namespace rbso::python {
namespace {

// ---- numpy <-> points ------------------------------------------------------------------------

py::array_t<double> pointsArray(const std::vector<Vec2>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    m(static_cast<py::ssize_t>(i), 0) = points[i].x();
    m(static_cast<py::ssize_t>(i), 1) = points[i].y();
  }
  return a;
}

py::array_t<double> pointArray(const Vec2& p) {
  py::array_t<double> a(2);
  a.mutable_at(0) = p.x();
  a.mutable_at(1) = p.y();
  return a;
}

// An N x 2 array-like as points (a single [x, y] only where `single`).
std::vector<Vec2> toPoints(const py::handle& obj, const std::string& what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::type_error(what + ": expected an N x 2 array of numbers");
  if (a.ndim() != 2 || a.shape(1) != 2) {
    if (!(a.ndim() == 1 && a.shape(0) == 0)) throw py::value_error(what + ": expected an N x 2 array");
  }
  std::vector<Vec2> out;
  if (a.ndim() == 2) {
    auto r = a.unchecked<2>();
    for (py::ssize_t i = 0; i < r.shape(0); ++i) out.emplace_back(r(i, 0), r(i, 1));
  }
  return out;
}

Vec2 toPoint(const py::handle& obj, const std::string& what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 1 || a.shape(0) != 2) throw py::value_error(what + ": expected a point [x, y]");
  return {a.at(0), a.at(1)};
}

ParamEntries entriesOf(const std::vector<std::pair<std::string, std::string>>& items,
                       const std::string& file) {
  ParamEntries out;
  for (const auto& [key, value] : items) out.push_back({key, value, {file, 0}});
  return out;
}

// ---- maps ------------------------------------------------------------------------------------

/// A loaded map: the World every format becomes, the grid where the file is one, and the
/// collision world built on first use.
struct Map {
  std::string path;
  World world;
  std::optional<GridFile> grid;
  std::shared_ptr<CollisionWorld> collision;
  const CollisionWorld& checker() {
    if (!collision) collision = std::make_shared<CollisionWorld>(world);
    return *collision;
  }
};

std::shared_ptr<Map> loadMapFile(const std::string& path) {
  auto map = std::make_shared<Map>();
  map->path = path;
  if (gridFormatOf(path)) {
    map->grid = loadGridFile(path);
    map->world = gridWorld(*map->grid, path);
  } else {
    map->world = loadMap(path);
  }
  return map;
}

py::dict obstaclesOf(const World& world) {
  std::vector<std::array<double, 4>> rects;
  std::vector<std::array<double, 3>> circles;
  py::list polygons;
  for (const Shape& s : world.obstacles) {
    if (const Rect* r = std::get_if<Rect>(&s)) {
      rects.push_back({r->min.x(), r->min.y(), r->max.x(), r->max.y()});
    } else if (const Circle* c = std::get_if<Circle>(&s)) {
      circles.push_back({c->center.x(), c->center.y(), c->radius});
    } else {
      polygons.append(pointsArray(std::get<Polygon>(s).vertices()));
    }
  }
  auto table = [](const auto& rows, py::ssize_t cols) {
    py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), cols});
    auto m = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      for (py::ssize_t k = 0; k < cols; ++k)
        m(static_cast<py::ssize_t>(i), k) = rows[i][static_cast<std::size_t>(k)];
    }
    return a;
  };
  py::dict d;
  d["rects"] = table(rects, 4);
  d["circles"] = table(circles, 3);
  d["polygons"] = polygons;
  return d;
}

// ---- the Python side of the engine: views, generator, strategies, planners -------------------

/// What a Python strategy's decide() sees.
struct View {
  const SwarmView* view = nullptr;
  const CollisionChecker* collision = nullptr;
  double radius = 0.0;
};

/// The engine's generator, lent to a Python strategy for one decide() call.
struct Generator {
  Rng* rng = nullptr;
  Rng& get() const {
    if (rng == nullptr) throw py::value_error("rbso: the generator is only valid during decide()");
    return *rng;
  }
};

/// The world a Python planner plans in (valid during its call).
struct PlannerWorld {
  const CollisionChecker* collision = nullptr;
  const CollisionChecker& get() const {
    if (collision == nullptr)
      throw py::value_error("rbso: the world is only valid during the planner's call");
    return *collision;
  }
};

class PythonStrategy : public Strategy {
 public:
  PythonStrategy(std::string name, py::object instance, const StrategyContext& context)
      : name_(std::move(name)), instance_(std::move(instance)), context_(context) {}
  ~PythonStrategy() override {
    py::gil_scoped_acquire gil;
    instance_ = py::object();
  }

  StrategyDecision decide(const SwarmView& view, Rng& rng) override {
    py::gil_scoped_acquire gil;
    View v{&view, context_.collision, context_.robotRadius};
    Generator g{&rng};
    py::object goals = instance_.attr("decide")(py::cast(&v, py::return_value_policy::reference),
                                                py::cast(&g, py::return_value_policy::reference));
    g.rng = nullptr;
    StrategyDecision d;
    d.goals = toPoints(goals, "strategy " + name_ + ": decide()");
    if (d.goals.size() != view.positions.size()) {
      throw Error("strategy " + name_ + ": decide() returned " + std::to_string(d.goals.size()) +
                  " goals for " + std::to_string(view.positions.size()) + " robots");
    }
    for (const Vec2& goal : d.goals) {
      if (!context_.collision->discFree(goal, context_.robotRadius)) {
        throw Error("strategy " + name_ + ": decide() returned the goal (" + shortestText(goal.x()) + ", " +
                    shortestText(goal.y()) + "), which is not free for the robot radius");
      }
    }
    return d;
  }
  std::vector<ParamInfo> params() const override { return {}; }
  void reset() override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(instance_, "reset")) instance_.attr("reset")();
  }

 private:
  std::string name_;
  py::object instance_;
  StrategyContext context_;
};

class PythonPlanner : public Planner {
 public:
  PythonPlanner(std::string name, py::object fn, const PlannerContext& context)
      : Planner(context.collision, "planner " + name), name_(std::move(name)), fn_(std::move(fn)) {}
  ~PythonPlanner() override {
    py::gil_scoped_acquire gil;
    fn_ = py::object();
  }
  PlannerCaps caps() const override { return {}; }
  std::vector<ParamInfo> params() const override { return {}; }

 protected:
  // A path (M x 2, from the start) or None (unsolved). The base class re-checks the path exactly.
  PlanResult solve(const PlanRequest& q, const StopCondition&) override {
    py::gil_scoped_acquire gil;
    PlannerWorld world{&collisionChecker()};
    py::object answer = fn_(pointArray(q.start), pointArray(q.goal), q.robotRadius,
                            py::cast(&world, py::return_value_policy::reference));
    world.collision = nullptr;
    PlanResult r;
    if (answer.is_none()) {
      r.status = PlanStatus::ApproximateSolution;
      r.path = {q.start};
      return r;
    }
    r.path = toPoints(answer, "planner " + name_);
    if (r.path.empty() || r.path.front() != q.start) r.path.insert(r.path.begin(), q.start);
    r.status = r.path.back() == q.goal ? PlanStatus::ExactSolution : PlanStatus::ApproximateSolution;
    return r;
  }

 private:
  std::string name_;
  py::object fn_;
};

// ---- scenario overrides given from Python ----------------------------------------------------

// As `rbso run` reads it: the scenario, then its components built once, so that a bad component
// key or name is refused here, with its location, rather than when it runs.
Scenario loadScenarioWith(const std::string& path,
                          const std::vector<std::pair<std::string, std::string>>& overrides) {
  Scenario scenario = loadScenarioOrMap(path, entriesOf(overrides, "overrides"));
  py::gil_scoped_release release;
  const MissionSetup check(scenario);
  return scenario;
}

// ---- runs ------------------------------------------------------------------------------------

/// The outcome of rbso.run (the Python Result wraps it).
struct RunOutcome {
  Scenario scenario;
  RunRecord record;
  std::string resultsJson;
  std::vector<std::string> iterations;  // one JSON object per iteration when traced
};

RunOutcome runScenario(const Scenario& scenario, std::optional<std::uint64_t> seed, bool trace,
                       const py::object& progress) {
  Scenario sc = scenario;
  if (seed) sc.seed = *seed;
  std::atomic<bool> cancel{false};
  RunOutcome out;
  std::optional<MissionSetup> setup;
  {
    py::gil_scoped_release release;
    setup.emplace(sc);
  }
  MissionOptions options;
  options.recordTrajectory = true;
  options.cancel = &cancel;
  int sinceCheck = 0;
  options.onPositions = [&](int, const std::vector<Vec2>&) {
    if (++sinceCheck < 64) return;  // Python's signal handlers run with the GIL, every 64 steps
    sinceCheck = 0;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) cancel = true;  // the error (KeyboardInterrupt) stays set
  };
  if (trace || !progress.is_none()) {
    options.onIteration = [&](const IterationRecord& it) {
      if (trace) out.iterations.push_back(nlohmann::json(it).dump());
      if (progress.is_none()) return;
      py::gil_scoped_acquire gil;
      py::dict info;
      info["iteration"] = it.iteration;
      info["step"] = it.step;
      info["max_steps"] = setup->scenario().mission.maxSteps;
      progress(info);
    };
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    py::gil_scoped_release release;
    out.record = setup->run(options);
  } catch (const Interrupted&) {
    if (PyErr_Occurred()) throw py::error_already_set();
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.scenario = setup->scenario();
  out.resultsJson =
      resultsJson(out.scenario, out.record, RunInfo{RBSO_VERSION, wall, setup->resolvedConfig()});
  return out;
}

py::array_t<double> trajectoryArray(const RunOutcome& o) {
  const std::size_t n = static_cast<std::size_t>(o.scenario.swarm.robots);
  const std::size_t steps = n > 0 ? o.record.trajectory.size() / n : 0;
  py::array_t<double> a({static_cast<py::ssize_t>(steps), static_cast<py::ssize_t>(n), py::ssize_t{2}});
  auto m = a.mutable_unchecked<3>();
  for (std::size_t s = 0; s < steps; ++s) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = o.record.trajectory[s * n + i];
      m(static_cast<py::ssize_t>(s), static_cast<py::ssize_t>(i), 0) = p.x();
      m(static_cast<py::ssize_t>(s), static_cast<py::ssize_t>(i), 1) = p.y();
    }
  }
  return a;
}

// ---- queries ---------------------------------------------------------------------------------

void checkQueryArgs(Map& map, double radius, double timeLimit,
                    const std::vector<std::pair<const char*, Vec2>>& points) {
  const SourceLocation here{"rbso.plan", 0};
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw ConfigError(here, "radius", "must be finite and >= 0");
  if (!(timeLimit > 0.0) || !std::isfinite(timeLimit)) throw ConfigError(here, "time_limit", "must be > 0");
  for (const auto& [key, p] : points) {
    if (!p.allFinite()) throw ConfigError(here, key, "is not a finite point");
    if (!map.checker().discFree(p, radius)) {
      throw ConfigError({map.path, 0}, key,
                        "a robot of radius " + shortestText(radius) + " at (" + shortestText(p.x()) + ", " +
                            shortestText(p.y()) + ") overlaps an obstacle or leaves the map bounds");
    }
  }
}

py::dict planResultDict(const PlanResult& r, const std::string& planner, double seconds) {
  py::dict d;
  d["solved"] = r.solved();
  d["status"] = std::string(toString(r.status));
  d["length"] = r.length;
  d["time_s"] = seconds;
  d["planner"] = planner;
  d["path"] = pointsArray(r.path);
  return d;
}

}  // namespace
}  // namespace rbso::python

PYBIND11_MODULE(_rbso, m) {
  using namespace rbso;
  using namespace rbso::python;
  m.doc() = "rbso's C++ library (use the rbso package)";
  registerBuiltins();

  static py::exception<InputError> configError(m, "ConfigError", PyExc_ValueError);
  static py::exception<Error> rbsoError(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(configError.ptr())(e.what());
      err.attr("file") = e.where().file;
      err.attr("line") = e.where().line;
      err.attr("key") = e.key();
      err.attr("message") = e.what_only();
      PyErr_SetObject(configError.ptr(), err.ptr());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    } catch (const Error& e) {
      PyErr_SetString(rbsoError.ptr(), e.what());
    }
  });

  m.attr("version") = RBSO_VERSION;

  py::class_<Map, std::shared_ptr<Map>>(m, "Map")
      .def_readonly("path", &Map::path)
      .def_property_readonly("name", [](const Map& map) { return map.world.name; })
      .def_property_readonly("bounds",
                             [](const Map& map) {
                               return pointsArray({map.world.bounds.min, map.world.bounds.max});
                             })
      .def_property_readonly("obstacles", [](const Map& map) { return obstaclesOf(map.world); })
      .def_property_readonly("obstacle_count", [](const Map& map) { return map.world.obstacles.size(); })
      .def_property_readonly("targets", [](const Map& map) { return pointsArray(map.world.targets); })
      .def_property_readonly("robot_starts",
                             [](const Map& map) { return pointsArray(map.world.robotStarts); })
      .def_property_readonly("is_grid", [](const Map& map) { return map.grid.has_value(); })
      .def_property_readonly(
          "format", [](const Map& map) { return map.grid ? formatName(map.grid->format) : "native"; })
      .def_property_readonly("resolution",
                             [](const Map& map) -> py::object {
                               return map.grid ? py::object(py::float_(map.grid->grid.resolution()))
                                               : py::object(py::none());
                             })
      .def_property_readonly("origin",
                             [](const Map& map) -> py::object {
                               return map.grid ? py::object(pointArray(map.grid->grid.origin()))
                                               : py::object(py::none());
                             })
      .def_property_readonly("free_cells",
                             [](const Map& map) -> py::object {
                               if (!map.grid) return py::none();
                               const GridMap& g = map.grid->grid;
                               py::array_t<bool> a(std::vector<py::ssize_t>{g.height(), g.width()});
                               auto r = a.mutable_unchecked<2>();
                               for (int y = 0; y < g.height(); ++y) {
                                 for (int x = 0; x < g.width(); ++x) r(y, x) = !g.blocked(x, y);
                               }
                               return std::move(a);
                             })
      .def("is_free", [](Map& map, const py::object& point,
                         double radius) { return map.checker().discFree(toPoint(point, "is_free"), radius); })
      .def("svg", [](const Map& map) { return renderWorldSvg(map.world); })
      .def("to_yaml", [](const Map& map) { return mapToYaml(map.world); });
  m.def("_load_map", &loadMapFile);

  py::class_<Scenario>(m, "Scenario")
      .def_readonly("file", &Scenario::file)
      .def_readonly("seed", &Scenario::seed)
      .def_property_readonly("robots", [](const Scenario& s) { return s.swarm.robots; })
      .def_property_readonly("robot_radius", [](const Scenario& s) { return s.swarm.radius; })
      .def_property_readonly("max_steps", [](const Scenario& s) { return s.mission.maxSteps; })
      .def_property_readonly("map",
                             [](const Scenario& s) {
                               auto map = std::make_shared<Map>();
                               map->path = s.mapFile;
                               map->world = s.world;
                               return map;
                             })
      .def("settings", [](const Scenario& s) { return resolvedSettings(s); })
      .def("to_yaml", [](const Scenario& s) { return scenarioToYaml(s); });
  m.def("_load_scenario", &loadScenarioWith);

  py::class_<RunOutcome>(m, "_RunOutcome")
      .def_readonly("results_json", &RunOutcome::resultsJson)
      .def_readonly("iterations_json", &RunOutcome::iterations)
      .def_readonly("scenario", &RunOutcome::scenario)
      .def_property_readonly("trajectory", &trajectoryArray)
      .def("snapshot_svg", [](const RunOutcome& o, int step) {
        return renderSnapshotSvg(o.scenario.world, o.record, o.scenario.swarm.robots, step,
                                 o.scenario.swarm.radius);
      });
  m.def("_run", &runScenario, py::arg("scenario"), py::arg("seed"), py::arg("trace"), py::arg("progress"));

  py::class_<View>(m, "SwarmView")
      .def_property_readonly("positions", [](const View& v) { return pointsArray(v.view->positions); })
      .def_property_readonly("pbest_positions",
                             [](const View& v) { return pointsArray(v.view->pbestPositions); })
      .def_property_readonly(
          "pbest_fitness", [](const View& v) { return py::array_t<double>(py::cast(v.view->pbestFitness)); })
      .def_property_readonly("iteration", [](const View& v) { return v.view->iteration; })
      .def_property_readonly("iteration_budget", [](const View& v) { return v.view->iterationBudget; })
      .def_property_readonly("robot_radius", [](const View& v) { return v.radius; })
      .def_property_readonly("bounds",
                             [](const View& v) {
                               const Rect& b = v.collision->world().bounds;
                               return pointsArray({b.min, b.max});
                             })
      .def(
          "is_free",
          [](const View& v, const py::object& point, std::optional<double> radius) {
            return v.collision->discFree(toPoint(point, "is_free"), radius.value_or(v.radius));
          },
          py::arg("point"), py::arg("radius") = py::none());

  py::class_<Generator>(m, "Generator")
      .def(
          "uniform", [](const Generator& g, double lo, double hi) { return g.get().uniform(lo, hi); },
          py::arg("lo") = 0.0, py::arg("hi") = 1.0)
      .def(
          "normal", [](const Generator& g, double mean, double sd) { return mean + sd * g.get().normal(); },
          py::arg("mean") = 0.0, py::arg("sd") = 1.0)
      .def("index", [](const Generator& g, std::uint64_t n) {
        if (n == 0) throw py::value_error("index(n) needs n >= 1");
        return g.get().index(n);
      });

  py::class_<PlannerWorld>(m, "PlannerWorld")
      .def_property_readonly("bounds",
                             [](const PlannerWorld& w) {
                               const Rect& b = w.get().world().bounds;
                               return pointsArray({b.min, b.max});
                             })
      .def("is_free", [](const PlannerWorld& w, const py::object& p,
                         double r) { return w.get().discFree(toPoint(p, "is_free"), r); })
      .def("segment_free",
           [](const PlannerWorld& w, const py::object& a, const py::object& b, double r) {
             return w.get().sweptDiscFree(toPoint(a, "segment_free"), toPoint(b, "segment_free"), r);
           })
      .def("obstacle_distance", [](const PlannerWorld& w, const py::object& p) {
        return w.get().obstacleDistance(toPoint(p, "obstacle_distance"));
      });

  m.def("_register_strategy", [](const std::string& name, const py::object& cls) {
    // Leaked on purpose: the registry outlives the interpreter, and a Python object must not be
    // released after it has gone.
    auto* keep = new py::object(cls);
    strategyRegistry().add(
        name,
        [name, keep](const StrategyContext& context) -> std::unique_ptr<Strategy> {
          py::gil_scoped_acquire gil;
          py::dict kwargs;
          for (const ParamEntry& e : context.params) kwargs[py::str(e.key)] = e.value;
          return std::make_unique<PythonStrategy>(name, (*keep)(**kwargs), context);
        },
        "a strategy written in Python");
  });
  m.def("_register_planner", [](const std::string& name, const py::object& fn) {
    auto* keep = new py::object(fn);  // leaked on purpose, as above
    plannerRegistry().add(
        name,
        [name, keep](const PlannerContext& context) -> std::unique_ptr<Planner> {
          if (!context.params.empty()) {
            const ParamEntry& e = context.params.front();
            throw ConfigError(e.where, "planner." + e.key, "a planner written in Python takes no parameters");
          }
          py::gil_scoped_acquire gil;
          return std::make_unique<PythonPlanner>(name, *keep, context);
        },
        "a planner written in Python");
  });

  m.def("planner_names", [] { return plannerRegistry().names(); });
  m.def("planner_summary", [](const std::string& name) { return plannerRegistry().summary(name); });
  m.def("strategy_names", [] { return strategyRegistry().names(); });

  m.def("_plan", [](Map& map, const py::object& startObj, const py::object& goalObj, const std::string& name,
                    double radius, double timeLimit,
                    const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed) {
    const Vec2 start = toPoint(startObj, "start"), goal = toPoint(goalObj, "goal");
    checkQueryArgs(map, radius, timeLimit, {{"start", start}, {"goal", goal}});
    std::unique_ptr<Planner> planner =
        makeQueryPlanner(name, map.checker(), entriesOf(params, "params"), timeLimit, seed);
    const auto begin = std::chrono::steady_clock::now();
    PlanResult result;
    {
      py::gil_scoped_release release;
      result = planner->plan({start, goal, radius}, StopCondition::after(timeLimit));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    return planResultDict(result, name, seconds);
  });

  m.def("_cost_matrix", [](Map& map, const py::object& startsObj, const py::object& goalsObj,
                           const std::string& name, double radius, double timeLimit,
                           const std::vector<std::pair<std::string, std::string>>& params, std::uint64_t seed,
                           bool shared) {
    const std::vector<Vec2> starts = toPoints(startsObj, "starts"), goals = toPoints(goalsObj, "goals");
    std::vector<std::pair<const char*, Vec2>> points;
    for (const Vec2& p : starts) points.emplace_back("starts", p);
    for (const Vec2& p : goals) points.emplace_back("goals", p);
    checkQueryArgs(map, radius, timeLimit, points);
    const ParamEntries entries = entriesOf(params, "params");
    std::unique_ptr<Planner> planner = makeQueryPlanner(name, map.checker(), entries, timeLimit, seed);
    py::array_t<double> out(
        {static_cast<py::ssize_t>(starts.size()), static_cast<py::ssize_t>(goals.size())});
    auto c = out.mutable_unchecked<2>();
    const double inf = std::numeric_limits<double>::infinity();
    {
      py::gil_scoped_release release;
      if (shared) {
        const auto rows =
            planner->planRows({starts, goals, radius}, StopCondition::after(timeLimit * starts.size()));
        for (std::size_t i = 0; i < starts.size(); ++i) {
          for (std::size_t j = 0; j < goals.size(); ++j) {
            const PlanResult& r = rows[i][j];
            c(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = r.solved() ? r.length : inf;
          }
        }
      } else {
        // Each entry exactly what `rbso plan` answers: a fresh planner per query.
        for (std::size_t i = 0; i < starts.size(); ++i) {
          for (std::size_t j = 0; j < goals.size(); ++j) {
            std::unique_ptr<Planner> fresh = makeQueryPlanner(name, map.checker(), entries, timeLimit, seed);
            const PlanResult r = fresh->plan({starts[i], goals[j], radius}, StopCondition::after(timeLimit));
            c(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = r.solved() ? r.length : inf;
          }
        }
      }
    }
    return out;
  });

  m.def("_bench", [](const std::string& experiment, int jobs, const std::string& out) {
    const Experiment ex = loadExperiment(experiment);
    BenchOptions options;
    options.outDir = out.empty() ? "out/bench/" + ex.name : out;
    options.jobs = jobs;
    BenchOutcome o;
    {
      py::gil_scoped_release release;
      o = runExperiment(ex, options);
    }
    py::dict d;
    d["out"] = options.outDir;
    d["ran"] = o.ran;
    d["skipped"] = o.skipped;
    d["seconds"] = o.seconds;
    py::list failures;
    for (const BenchFailure& f : o.failures) {
      py::dict fd;
      fd["scenario"] = f.scenario;
      fd["config"] = f.config;
      fd["seed"] = f.seed;
      fd["error"] = f.error;
      failures.append(fd);
    }
    d["failures"] = failures;
    return d;
  });
}
