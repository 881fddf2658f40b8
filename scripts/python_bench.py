#!/usr/bin/env python3
"""The Python package's costs, measured one after another in this process (issue 15's goals):

1. rbso.run against `rbso run` on the paper scenario: the wall time of each, seeds 1-N, measured
   the same way (the mission from scenario file to results, trajectory recorded: the CLI streams
   it to disk, rbso.run keeps it as an array), run alternately so that drift hits both.
2. A strategy written in Python against the same strategy in C++ (random_walk, ported drawing in the
   same order, so the missions are identical): the extra seconds per iteration at 20 and 1,000 robots.
3. A 1,000 x 1,000 cost_matrix (Bug on the paper map), returned as numpy.

    PYTHONPATH=build/python python3 scripts/python_bench.py [--seeds 20] [--binary build/apps/rbso]
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import rbso
import rbso.examples

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PAPER = os.path.join(ROOT, "maps", "paper.yaml")


def cli_run(binary, seed, out):
    t0 = time.perf_counter()
    subprocess.run([binary, "run", PAPER, "--seed", str(seed), "--out", out], check=True, capture_output=True)
    return time.perf_counter() - t0


def py_run(seed):
    t0 = time.perf_counter()
    r = rbso.run(rbso.Scenario.load(PAPER), seed=seed)
    r.to_dict()
    _ = r.trajectory
    return time.perf_counter() - t0


def strategy_overhead(robots, steps):
    with tempfile.TemporaryDirectory() as d:
        side = 3000 if robots > 100 else 1000
        path = os.path.join(d, "open.yaml")
        with open(path, "w") as f:
            f.write(f"map: {{bounds: {{min: [0, 0], max: [{side}, {side}]}}}}\n"
                    f"swarm: {{robots: {robots}, radius: 5, speed: 10}}\ntargets: {{random: 10}}\n"
                    f"mission: {{max_steps: {steps}, max_steps_per_iteration: 50}}\n"
                    "allocation: {cost: euclidean}\n")
        out = {}
        for name in ["random_walk", "py_random_walk"] * 2:  # alternately, the second round kept
            sc = rbso.Scenario.load(path, overrides={"strategy.name": name})
            t0 = time.perf_counter()
            r = rbso.run(sc, seed=1)
            out[name] = (time.perf_counter() - t0, r["iterations"], r.trajectory)
        assert np.array_equal(out["random_walk"][2], out["py_random_walk"][2]), "the missions differ"
        its = out["random_walk"][1]
        return out["random_walk"][0], out["py_random_walk"][0], its


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=20)
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "apps", "rbso"))
    args = ap.parse_args()
    rbso.register_strategy("py_random_walk", rbso.examples.RandomWalk)

    print("1. paper scenario, seeds 1-%d, wall per run (s)" % args.seeds)
    cli, py = [], []
    with tempfile.TemporaryDirectory() as d:
        cli_run(args.binary, 1, os.path.join(d, "warm"))
        py_run(1)
        for seed in range(1, args.seeds + 1):
            cli.append(cli_run(args.binary, seed, os.path.join(d, "run")))
            py.append(py_run(seed))
            with open(os.path.join(d, "run", "results.json")) as f:
                assert json.load(f)["seed"] == seed
    cli_total, py_total = sum(cli), sum(py)
    print(f"   rbso run (process, incl. start-up): total {cli_total:.3f} s, median {np.median(cli):.4f}")
    print(f"   rbso.run (in this process):         total {py_total:.3f} s, median {np.median(py):.4f}")
    print(f"   ratio rbso.run / rbso run: {py_total / cli_total:.3f}")

    print("2. strategy in Python vs C++ (random_walk), open map, euclidean costs")
    for robots, steps in [(20, 2000), (1000, 500)]:
        c, p, its = strategy_overhead(robots, steps)
        print(f"   {robots:5d} robots, {its} iterations: C++ {c:.3f} s, Python {p:.3f} s, "
              f"extra {(p - c) / its * 1e3:.2f} ms per iteration")

    print("3. cost_matrix 1000 x 1000, bug, paper map")
    m = rbso.load_map(os.path.join(ROOT, "maps", "paper-map.yaml"))
    rng = np.random.default_rng(1)
    pts = []
    while len(pts) < 2000:
        p = rng.uniform(5, 995, 2)
        if m.is_free(p, 5.0):
            pts.append(p)
    pts = np.array(pts)
    t0 = time.perf_counter()
    costs = rbso.cost_matrix(m, pts[:1000], pts[1000:], planner="bug", radius=5.0)
    dt = time.perf_counter() - t0
    print(f"   {costs.shape} {costs.dtype} in {dt:.2f} s; finite {np.isfinite(costs).mean() * 100:.1f} %")
    return 0


if __name__ == "__main__":
    sys.exit(main())
