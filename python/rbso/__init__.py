"""rbso: Robotic Brain Storm Optimization with pluggable motion planners, from Python.

The C++ library does the work (module rbso._rbso); this package gives it Python's shapes: numpy
arrays for points and trajectories, dicts equal to the CLI's JSON, pandas DataFrames for bench.

    import rbso
    m = rbso.load_map("maps/paper-map.yaml")
    sc = rbso.Scenario.load("maps/paper.yaml", overrides={"planner.name": "prm"})
    result = rbso.run(sc, seed=3)
    result.to_dict()["targets_found"], result.trajectory.shape   # (steps + 1, robots, 2)

Errors in input raise rbso.ConfigError (a ValueError) with .file, .line and .key, as the CLI
reports them; other failures raise rbso.Error (a RuntimeError).
"""

import json as _json
import os as _os

from . import _rbso
from ._rbso import ConfigError, Error, Map, Scenario as _Scenario, SwarmView, Generator, PlannerWorld

__all__ = [
    "ConfigError", "Error", "Map", "Scenario", "Result", "SwarmView", "Generator", "PlannerWorld",
    "load_map", "run", "plan", "cost_matrix", "planners", "strategies", "bench",
    "register_strategy", "register_planner", "version",
]

version = _rbso.version


def _setting_text(value):
    """A Python value as the scenario text the CLI's --set takes."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if hasattr(value, "tolist"):  # numpy
        value = value.tolist()
    return _json.dumps(value)


def _settings(mapping, what):
    if mapping is None:
        return []
    if not isinstance(mapping, dict):
        raise TypeError(f"{what} must be a dict of key: value")
    return [(str(k), _setting_text(v)) for k, v in mapping.items()]


def load_map(path):
    """Reads a map of any supported format (native YAML, ROS map_server, MovingAI .map, OMPL .ppm).

    The Map has bounds (2 x 2: min, max), obstacles ({"rects": N x 4, "circles": N x 3,
    "polygons": [M x 2, ...]}), targets, robot_starts, and for grid files format, resolution,
    origin and free_cells (a rows x columns bool array, row 0 at the top). map.svg() draws it.
    """
    return _rbso._load_map(_os.fspath(path))


class Scenario:
    """A scenario: its map, swarm, targets, signal, mission and components."""

    def __init__(self, native):
        self._native = native

    @staticmethod
    def load(path, overrides=None):
        """Reads a scenario file (or a map file, run with the paper's settings). `overrides` are
        the CLI's --set: {"planner.name": "prm", "swarm.robots": 30, ...}."""
        return Scenario(_rbso._load_scenario(_os.fspath(path), _settings(overrides, "overrides")))

    file = property(lambda self: self._native.file)
    seed = property(lambda self: self._native.seed)
    robots = property(lambda self: self._native.robots)
    robot_radius = property(lambda self: self._native.robot_radius)
    max_steps = property(lambda self: self._native.max_steps)
    map = property(lambda self: self._native.map)

    def settings(self):
        """The resolved settings, dotted key -> YAML text, in the order results.json lists them."""
        return dict(self._native.settings())

    def to_yaml(self):
        return self._native.to_yaml()

    def __repr__(self):
        return f"rbso.Scenario({self.file!r}, robots={self.robots}, seed={self.seed})"


class Result:
    """The outcome of rbso.run: to_dict() is the CLI's results.json."""

    def __init__(self, native):
        self._native = native
        self._dict = _json.loads(native.results_json)

    def to_dict(self):
        return _json.loads(self._native.results_json)

    @property
    def trajectory(self):
        """Robot positions after every step from step 0: a (steps + 1) x robots x 2 array."""
        return self._native.trajectory

    @property
    def captures(self):
        return self._dict["captures"]

    @property
    def failures(self):
        return self._dict.get("failures", [])

    @property
    def iterations(self):
        """One dict per iteration (the lines of the CLI's iterations.jsonl) when run with trace=True."""
        return [_json.loads(line) for line in self._native.iterations_json]

    def __getitem__(self, key):
        return self._dict[key]

    def snapshot_svg(self, step=None):
        return self._native.snapshot_svg(self._dict["steps"] if step is None else int(step))

    def _repr_svg_(self):
        return self.snapshot_svg()

    def __repr__(self):
        d = self._dict
        return (f"rbso.Result({d['world']['name']}, seed {d['seed']}: {d['targets_found']}/"
                f"{d['targets_total']} targets in {d['steps']} steps)")


def run(scenario, seed=None, trace=False, progress=None):
    """Runs one mission. seed replaces the scenario's (as `rbso run --seed`); trace keeps every
    iteration's record; progress(info) is called after each iteration with {"iteration", "step",
    "max_steps"}. The GIL is released while the mission runs; Ctrl-C stops it (KeyboardInterrupt)."""
    if isinstance(scenario, (str, _os.PathLike)):
        scenario = Scenario.load(scenario)
    if seed is not None and (not isinstance(seed, int) or isinstance(seed, bool) or not 0 <= seed < 2**64):
        raise ConfigError(f"seed: expected an integer in [0, 2^64 - 1], got {seed!r}")
    return Result(_rbso._run(scenario._native, seed, bool(trace), progress))


def _map_of(m):
    return m if isinstance(m, Map) else load_map(m)


def plan(map, start, goal, planner="bug", radius=5.0, time_limit=1.0, params=None, seed=1):
    """One query, as `rbso plan`: a dict with solved, status, length, time_s, planner and path
    (M x 2). Roadmap planners grow until solved, anytime planners use the whole time limit."""
    return _rbso._plan(_map_of(map), start, goal, planner, float(radius), float(time_limit),
                       _settings(params, "params"), int(seed))


def cost_matrix(map, starts, goals, planner="bug", radius=5.0, time_limit=1.0, params=None, seed=1,
                shared=True):
    """Planned path lengths from every start to every goal (numpy, inf where unsolved).

    shared=True: one planner answers the matrix row by row (its roadmap or tree shared, as in a
    mission; fast). shared=False: a fresh planner per entry, so every entry is exactly what
    `rbso plan` prints for that pair."""
    return _rbso._cost_matrix(_map_of(map), starts, goals, planner, float(radius), float(time_limit),
                              _settings(params, "params"), int(seed), bool(shared))


def planners():
    """The registered planners: name -> one-line summary."""
    return {name: _rbso.planner_summary(name) for name in _rbso.planner_names()}


def strategies():
    return list(_rbso.strategy_names())


def register_strategy(name, cls):
    """Registers a strategy written in Python under `name` (usable in scenarios, run and bench).

    cls(**params) is built per mission with the scenario's strategy.* keys (as strings); its
    decide(view, rng) returns one goal per live robot (N x 2), each free for the robot radius.
    view: positions, pbest_positions, pbest_fitness, iteration, iteration_budget, bounds,
    robot_radius, is_free(point, radius=None). rng: the engine's generator, uniform(lo, hi),
    normal(mean, sd), index(n): draws from it keep missions reproducible. An optional reset() is
    called before each mission's first decision (forget state kept between decisions)."""
    if not callable(cls):
        raise TypeError("register_strategy needs a class (or factory) whose instances have decide()")
    _rbso._register_strategy(str(name), cls)


def register_planner(name, fn):
    """Registers a planner written in Python: fn(start, goal, radius, world) returns a path from
    start (M x 2) or None when unsolved. world: bounds, is_free(p, r), segment_free(a, b, r),
    obstacle_distance(p). Paths are re-checked exactly (cut before a segment in collision)."""
    if not callable(fn):
        raise TypeError("register_planner needs a callable fn(start, goal, radius, world)")
    _rbso._register_planner(str(name), fn)


class BenchResult:
    """What rbso.bench ran: records (one row per run) and summary (summary.csv) as DataFrames."""

    def __init__(self, info):
        import pandas as pd

        self.out = info["out"]
        self.ran = info["ran"]
        self.skipped = info["skipped"]
        self.seconds = info["seconds"]
        self.failures = info["failures"]
        rows = []
        with open(_os.path.join(self.out, "runs.jsonl"), encoding="utf-8") as f:
            for line in f:
                if not line.endswith("\n"):
                    break
                j = _json.loads(line)
                r = j.get("results")
                row = {"scenario": j["scenario"], "config": j["config"], "seed": j["seed"],
                       "error": j.get("error")}
                if r is not None:
                    row.update({
                        "targets_found": r["targets_found"], "targets_total": r["targets_total"],
                        "steps": r["steps"], "steps_to_all": r["steps_to_all"],
                        "path_length_total": r["path_length_total"],
                        "planning_time_s": r["planning"]["time_s"], "planning_queries": r["planning"]["queries"],
                        "wall_time_s": r["wall_time_s"],
                        "failures": len(r.get("failures", [])),
                    })
                rows.append(row)
        self.records = pd.DataFrame(rows)
        self.summary = pd.read_csv(_os.path.join(self.out, "summary.csv"))

    def __repr__(self):
        return f"rbso.BenchResult({self.out!r}: {len(self.records)} runs, {len(self.failures)} failed)"


def bench(experiment, jobs=2, out=None):
    """Runs an experiment as `rbso bench` (resumable: runs already in `out` are skipped)."""
    return BenchResult(_rbso._bench(_os.fspath(experiment), int(jobs), "" if out is None else _os.fspath(out)))
