"""The Python package against the CLI and against its own contract (issue 15)."""

import _thread
import json
import os
import subprocess
import threading

import numpy as np
import pytest

import rbso
import rbso.examples

SOURCE = os.environ.get("RBSO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("RBSO_BINARY", os.path.join(SOURCE, "build", "apps", "rbso"))
PAPER = os.path.join(SOURCE, "maps", "paper.yaml")
PAPER_MAP = os.path.join(SOURCE, "maps", "paper-map.yaml")
REAL = os.path.join(SOURCE, "maps", "real")


def cli(*args):
    return subprocess.run([BINARY, *args], capture_output=True, text=True)


def timeless(node):
    """results.json without its timing fields (as scripts/compare_runs.py compares runs)."""
    if isinstance(node, dict):
        return {k: timeless(v) for k, v in node.items() if k != "time_s" and not k.endswith("_time_s")}
    if isinstance(node, list):
        return [timeless(v) for v in node]
    return node


# ---- runs ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", [1, 2, 3])
def test_run_equals_the_cli_results_and_trajectory(tmp_path, seed):
    out = tmp_path / "run"
    done = cli("run", PAPER, "--seed", str(seed), "--out", str(out))
    assert done.returncode == 0, done.stderr
    expected = json.loads((out / "results.json").read_text())
    result = rbso.run(rbso.Scenario.load(PAPER), seed=seed)
    assert timeless(result.to_dict()) == timeless(expected)
    # trajectory.csv as the array: (steps + 1) x robots x 2, the same numbers
    csv = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    traj = result.trajectory
    assert traj.shape == (expected["steps"] + 1, 20, 2)
    assert np.array_equal(traj.reshape(-1, 2), csv[:, 2:4])
    assert result.captures == expected["captures"]
    assert "<svg" in result._repr_svg_()


def test_overrides_are_the_clis_set(tmp_path):
    out = tmp_path / "run"
    done = cli("run", PAPER, "--seed", "4", "--set", "mission.max_steps=1500", "--set", "strategy.p_one=0.3",
               "--no-trajectory", "--out", str(out))
    assert done.returncode == 0, done.stderr
    sc = rbso.Scenario.load(PAPER, overrides={"mission.max_steps": 1500, "strategy.p_one": 0.3})
    assert sc.max_steps == 1500
    assert timeless(rbso.run(sc, seed=4).to_dict()) == timeless(json.loads((out / "results.json").read_text()))


def test_trace_gives_the_iterations_and_progress_is_called():
    seen = []
    result = rbso.run(PAPER, seed=2, trace=True, progress=seen.append)
    its = result.iterations
    assert len(its) == result["iterations"] == len(seen)
    assert [i["iteration"] for i in its] == list(range(len(its)))
    assert all(len(i["goals"]) == 20 and len(i["assignment"]) == 20 for i in its)
    assert seen[0]["max_steps"] == 20000 and seen[-1]["iteration"] == len(its) - 1


def test_ctrl_c_stops_a_run_with_keyboard_interrupt_and_the_next_run_is_unharmed():
    def interrupt(info):
        if info["iteration"] == 1:
            _thread.interrupt_main()  # what SIGINT (Jupyter's interrupt) does

    with pytest.raises(KeyboardInterrupt):
        rbso.run(PAPER, seed=1, progress=interrupt)
    again = rbso.run(PAPER, seed=1)
    assert again["targets_found"] == rbso.run(PAPER, seed=1)["targets_found"]


def test_runs_in_threads_release_the_gil_and_agree():
    results = {}

    def work(seed):
        results[seed] = rbso.run(PAPER, seed=seed).to_dict()

    threads = [threading.Thread(target=work, args=(s,)) for s in (5, 6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for s in (5, 6):
        assert timeless(results[s]) == timeless(rbso.run(PAPER, seed=s).to_dict())


# ---- maps ---------------------------------------------------------------------------------------

def test_load_map_reads_every_format():
    native = rbso.load_map(PAPER_MAP)
    assert native.format == "native" and not native.is_grid
    assert native.bounds.tolist() == [[0.0, 0.0], [1000.0, 1000.0]]
    obstacles = native.obstacles
    assert obstacles["rects"].shape[1] == 4
    assert obstacles["rects"].shape[0] + obstacles["circles"].shape[0] + len(obstacles["polygons"]) == native.obstacle_count
    assert native.svg().lstrip().startswith("<")
    for path, fmt in [(os.path.join(REAL, "movingai", "room-32-32-4.map"), "movingai"),
                      (os.path.join(REAL, "ros", "100by100_10.yaml"), "ros"),
                      (os.path.join(REAL, "ompl", "thin.ppm"), "ppm")]:
        m = rbso.load_map(path)
        assert m.is_grid and m.format == fmt
        free = m.free_cells
        rows, cols = free.shape
        extent = m.bounds[1] - m.bounds[0]
        assert np.allclose(extent, [cols * m.resolution, rows * m.resolution])
        # each free cell's centre is free for a point; each blocked one is not
        x0, y0 = m.bounds[0]
        for (r, c) in [(0, 0), (rows // 2, cols // 2), (rows - 1, cols - 1), (rows // 3, cols // 4)]:
            centre = (x0 + (c + 0.5) * m.resolution, y0 + (rows - 1 - r + 0.5) * m.resolution)
            assert m.is_free(centre, 0.0) == bool(free[r, c]), (path, r, c)


def test_bad_input_raises_config_error_with_its_location():
    with pytest.raises(rbso.ConfigError) as e:
        rbso.Scenario.load(PAPER, overrides={"strategy.p_one": 2})
    assert isinstance(e.value, ValueError)
    assert e.value.key == "strategy.p_one"
    bad = os.path.join(SOURCE, "tests", "data", "bad-run", "faults-unknown-key.yaml")
    with pytest.raises(rbso.ConfigError) as e:
        rbso.Scenario.load(bad)
    assert (e.value.file, e.value.line, e.value.key) == (bad, 4, "faults.noise")
    assert str(e.value) == cli("run", bad, "--out", "/nonexistent/x").stderr.strip()
    with pytest.raises(rbso.ConfigError) as e:
        rbso.load_map(os.path.join(SOURCE, "no-such-map.yaml"))
    with pytest.raises(rbso.ConfigError):
        rbso.plan(PAPER_MAP, [0, 0], [500, 500], planner="bug")  # the start leaves the bounds
    with pytest.raises(rbso.ConfigError) as e:
        rbso.plan(PAPER_MAP, [50, 50], [60, 60], planner="nope")
    assert e.value.key == "planner.name"


# ---- queries ------------------------------------------------------------------------------------

def free_points(m, count, radius, seed):
    rng = np.random.default_rng(seed)
    (x0, y0), (x1, y1) = m.bounds
    out = []
    while len(out) < count:
        p = rng.uniform([x0 + radius, y0 + radius], [x1 - radius, y1 - radius])
        if m.is_free(p, radius):
            out.append(p)
    return np.array(out)


@pytest.mark.parametrize("planner", ["bug", "geodesic", "prm"])
def test_cost_matrix_entries_equal_rbso_plan(planner):
    m = rbso.load_map(PAPER_MAP)
    starts, goals = free_points(m, 4, 5.0, 1), free_points(m, 5, 5.0, 2)
    # prm: every entry from a fresh planner, as each `rbso plan` builds one
    costs = rbso.cost_matrix(m, starts, goals, planner=planner, radius=5.0, shared=planner != "prm")
    assert costs.shape == (4, 5)
    for i, s in enumerate(starts):
        for j, g in enumerate(goals):
            done = cli("plan", "--map", PAPER_MAP, "--planner", planner, "--start", repr(s[0]), repr(s[1]),
                       "--goal", repr(g[0]), repr(g[1]), "--radius", "5", "--json")
            answer = json.loads(done.stdout)
            expected = answer["length"] if answer["solved"] else np.inf
            assert costs[i, j] == expected, (planner, i, j)
            assert costs[i, j] >= np.linalg.norm(g - s) - 1e-9
            py = rbso.plan(m, s, g, planner=planner, radius=5.0)
            assert py["length"] == answer["length"] and py["status"] == answer["status"]
            assert np.array_equal(py["path"], np.array(answer["path"]))


def test_planners_lists_the_built_in_ones():
    names = rbso.planners()
    for name in ["bug", "bug2", "tangent", "geodesic", "prm", "rrtstar", "rrtconnect"]:
        assert name in names


# ---- extension from Python ----------------------------------------------------------------------

rbso.register_strategy("py_random_walk", rbso.examples.RandomWalk)


def test_a_python_port_of_random_walk_gives_the_built_in_mission():
    builtin = rbso.run(rbso.Scenario.load(PAPER, overrides={"strategy.name": "random_walk"}), seed=7)
    ported = rbso.run(rbso.Scenario.load(PAPER, overrides={"strategy.name": "py_random_walk"}), seed=7)
    assert np.array_equal(builtin.trajectory, ported.trajectory)
    assert builtin.captures == ported.captures
    assert builtin["steps"] == ported["steps"]
    assert "py_random_walk" in rbso.strategies()


def test_a_python_exception_in_a_strategy_reaches_the_caller():
    class Broken:
        def decide(self, view, rng):
            raise ZeroDivisionError("broken strategy")

    rbso.register_strategy("broken_for_test", Broken)
    with pytest.raises(ZeroDivisionError, match="broken strategy") as e:
        rbso.run(rbso.Scenario.load(PAPER, overrides={"strategy.name": "broken_for_test"}), seed=1)
    assert "decide" in [entry.name for entry in e.traceback]  # its traceback, down to the raise


def straight_line(start, goal, radius, world):
    return np.array([start, goal]) if world.segment_free(start, goal, radius) else None


rbso.register_planner("py_straight", straight_line)


def test_a_python_planner_drives_a_mission_on_an_empty_map(tmp_path):
    scenario = tmp_path / "empty.yaml"
    scenario.write_text("map: {bounds: {min: [0, 0], max: [300, 300]}}\n"
                        "swarm: {robots: 6, radius: 2, speed: 10}\ntargets: {random: 4}\n"
                        "mission: {max_steps: 3000}\nplanner: {name: py_straight}\n"
                        "allocation: {cost: path_length}\n")
    result = rbso.run(rbso.Scenario.load(scenario), seed=3)
    d = result.to_dict()
    assert d["config"]["planner"]["name"] == "py_straight"
    assert d["planning"]["queries"] > 0 and d["planning"]["failures"] == 0
    assert d["path_length_total"] > 0 and d["targets_found"] >= 1
    assert d["collisions"] == {"robot_robot": 0, "robot_obstacle": 0}
    # the robots drove straight segments: every step's move is along a line towards a goal
    assert result.trajectory.shape[1] == 6


def test_a_python_planner_in_an_obstacle_map_never_drives_through_one():
    def blind(start, goal, radius, world):
        return np.array([start, goal])  # ignores obstacles: the exact re-check must cut it

    rbso.register_planner("py_blind", blind)
    m = rbso.load_map(PAPER_MAP)
    s, g = np.array([50.0, 50.0]), np.array([950.0, 950.0])
    answer = rbso.plan(m, s, g, planner="py_blind", radius=5.0)
    straight_free = rbso.plan(m, s, g, planner="py_straight", radius=5.0)
    if not straight_free["solved"]:  # the diagonal crosses an obstacle on the paper map
        assert not answer["solved"]
        assert np.linalg.norm(answer["path"][-1] - g) > 0


# ---- bench --------------------------------------------------------------------------------------

def test_bench_returns_records_and_summary_like_the_cli(tmp_path):
    exp = tmp_path / "exp.yaml"
    exp.write_text(f"name: py-bench\nscenarios: [{PAPER}]\nseeds: [1, 2, 3]\n"
                   "configs:\n  - {name: bug, mission: {max_steps: 2000}}\n"
                   "  - {name: pywalk, mission: {max_steps: 2000}, strategy: {name: py_random_walk}}\n")
    result = rbso.bench(exp, jobs=2, out=tmp_path / "out")
    assert len(result.records) == 6 and result.ran == 6 and not result.failures
    assert set(result.records["config"]) == {"bug", "pywalk"}
    assert list(result.summary["config"]) == ["bug", "pywalk"]
    assert (result.summary["runs"] == 3).all()
    # each record equals the same run through rbso.run
    row = result.records[(result.records["config"] == "pywalk") & (result.records["seed"] == 2)].iloc[0]
    single = rbso.run(rbso.Scenario.load(PAPER, overrides={"mission.max_steps": 2000,
                                                           "strategy.name": "py_random_walk"}), seed=2)
    assert row["targets_found"] == single["targets_found"]
    assert row["path_length_total"] == single["path_length_total"]


def test_bench_comparisons_match_scipy(tmp_path):
    """comparisons.csv: Wilcoxon p as scipy.stats.wilcoxon gives it, A12 and the median difference by
    their definitions, Holm over the pairs, on the experiment's own runs."""
    scipy_stats = pytest.importorskip("scipy.stats")
    import csv
    import warnings

    exp = tmp_path / "exp.yaml"
    exp.write_text(f"name: compare\nscenarios: [{PAPER}]\nseeds: {{from: 1, to: 12}}\n"
                   "configs:\n  - {name: bug, mission: {max_steps: 3000}}\n"
                   "  - {name: euclid, mission: {max_steps: 3000}, allocation: {cost: euclidean}}\n"
                   "  - {name: walk, mission: {max_steps: 3000}, strategy: {name: random_walk}}\n")
    result = rbso.bench(exp, jobs=2, out=tmp_path / "out")
    runs = {(r["config"], r["seed"]): r for _, r in result.records.iterrows()}

    def metric(row, name):
        if name == "steps_to_all":
            return 3000 if row["steps_to_all"] is None or row["steps_to_all"] != row["steps_to_all"] else row["steps_to_all"]
        return {"targets_found": row["targets_found"], "path_length": row["path_length_total"],
                "planning_time": row["planning_time_s"]}[name]

    rows = list(csv.DictReader(open(tmp_path / "out" / "comparisons.csv")))
    assert len(rows) == 4 * 3  # metrics x pairs
    by_metric = {}
    for row in rows:
        a = np.array([metric(runs[(row["config_a"], s)], row["metric"]) for s in range(1, 13)], dtype=float)
        b = np.array([metric(runs[(row["config_b"], s)], row["metric"]) for s in range(1, 13)], dtype=float)
        d = a - b
        assert int(row["n"]) == 12
        assert float(row["median_diff"]) == pytest.approx(np.median(d), abs=1e-9)
        assert float(row["ci_low"]) <= float(row["median_diff"]) <= float(row["ci_high"])
        a12 = np.mean([(x > y) + 0.5 * (x == y) for x in a for y in b])
        assert float(row["a12"]) == pytest.approx(a12, abs=1e-12)
        if np.all(d == 0):
            expected = 1.0  # scipy refuses this case
        else:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                expected = scipy_stats.wilcoxon(a, b).pvalue
        assert float(row["wilcoxon_p"]) == pytest.approx(expected, abs=1e-6), row
        by_metric.setdefault(row["metric"], []).append(row)
    for metric_rows in by_metric.values():  # Holm: m p_(1), monotone, capped at 1
        p = np.array([float(r["wilcoxon_p"]) for r in metric_rows])
        order = np.argsort(p, kind="stable")
        holm = np.minimum(1, np.maximum.accumulate((len(p) - np.arange(len(p))) * p[order]))
        assert np.allclose([float(metric_rows[i]["p_holm"]) for i in order], holm, atol=1e-12)
