#!/usr/bin/env python3
"""Runs the paper scenario over many seeds with `rbso run` and prints the reproduction figures:
share of runs that find all targets within T_g, median and 90th percentile of steps to all, and
the real-time factor (simulated seconds / wall seconds of the whole `rbso run` process).

usage: scripts/paper_reproduction.py [--seeds 1-100] [--jobs 2] [--set key=value ...] [--out DIR]
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run_one(binary, scenario, seed, out, sets):
    folder = os.path.join(out, f"seed{seed}")
    cmd = [binary, "run", scenario, "--seed", str(seed), "--out", folder]
    for s in sets:
        cmd += ["--set", s]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"seed {seed}: exit {proc.returncode}: {proc.stderr.strip()}")
    with open(os.path.join(folder, "results.json")) as f:
        r = json.load(f)
    return seed, r, wall


def percentile(values, q):
    values = sorted(values)
    k = (len(values) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", default="1-100")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--scenario", default=os.path.join(ROOT, "maps", "paper.yaml"))
    ap.add_argument("--binary", default=os.path.join(ROOT, "build", "apps", "rbso"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "reproduction"))
    args = ap.parse_args()
    a, b = (int(x) for x in args.seeds.split("-"))
    seeds = range(a, b + 1)
    results = []
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        futures = [pool.submit(run_one, args.binary, args.scenario, s, args.out, args.set) for s in seeds]
        for f in concurrent.futures.as_completed(futures):
            results.append(f.result())
    results.sort()
    n = len(results)
    found_all = [r for _, r, _ in results if r["steps_to_all"] is not None]
    steps_all = [r["steps_to_all"] for _, r, _ in results if r["steps_to_all"] is not None]
    # Runs that miss a target count as T_g for the percentiles (a conservative reading).
    tg = results[0][1]["config"]["mission"]["max_steps"]
    steps_or_tg = [r["steps_to_all"] if r["steps_to_all"] is not None else tg for _, r, _ in results]
    rtf = [r["simulated_time_s"] / wall for _, r, wall in results]
    collisions = sum(r["collisions"]["robot_robot"] + r["collisions"]["robot_obstacle"] for _, r, _ in results)
    print(f"runs: {n} (seeds {args.seeds}), jobs {args.jobs}, sets {args.set}")
    print(f"found all 10 within T_g: {len(found_all)}/{n} = {100.0 * len(found_all) / n:.0f}%")
    if steps_all:
        print(f"steps to all (runs that found all): median {statistics.median(steps_all):.0f}, "
              f"p90 {percentile(steps_all, 0.9):.0f}")
    print(f"steps to all (missed = T_g): median {statistics.median(steps_or_tg):.0f}, "
          f"p90 {percentile(steps_or_tg, 0.9):.0f}")
    print(f"targets found: mean {statistics.mean(r['targets_found'] for _, r, _ in results):.2f}")
    print(f"real-time factor (simulated s / process wall s): median {statistics.median(rtf):.0f}x, "
          f"min {min(rtf):.0f}x")
    print(f"total path length (units driven by all robots): median {statistics.median(r['path_length_total'] for _, r, _ in results):.0f}")
    walls = [w for _, _, w in results]
    print(f"wall time per run (s): median {statistics.median(walls):.2f}, max {max(walls):.2f}")
    print(f"collisions (engine counters): {collisions}")
    missed = [s for s, r, _ in results if r["steps_to_all"] is None]
    if missed:
        print(f"seeds that missed a target: {missed}")


if __name__ == "__main__":
    sys.exit(main())
