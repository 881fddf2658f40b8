#!/usr/bin/env python3
"""Times a cold assignment solve, scipy's linear_sum_assignment against rbso's solveHungarian, on the
same uniform matrices (entries in [0, 1000), numpy seed 42 + n), one after the other in this process.

    python3 scripts/hungarian_vs_scipy.py [--sizes 100,1000] [--bench build/bench/rbso_bench]

Needs python3-scipy (Debian). rbso's time is Google Benchmark's (hungarianFromFile, which reads the
matrix this script writes); scipy's is the median of repeated calls. Both totals are printed: they
must agree (the optimum is unique for continuous entries).
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np
from scipy.optimize import linear_sum_assignment


def scipy_time(m, min_seconds=2.0):
    times = []
    start = time.perf_counter()
    while time.perf_counter() - start < min_seconds or len(times) < 5:
        t0 = time.perf_counter()
        rows, cols = linear_sum_assignment(m)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), float(m[rows, cols].sum())


def rbso_time(bench, path, n):
    env = dict(os.environ, RBSO_MATRIX_FILE=path, RBSO_MATRIX_N=str(n))
    out = subprocess.run([bench, "--benchmark_filter=hungarianFromFile", "--benchmark_format=json",
                          "--benchmark_min_time=2"], env=env, check=True, capture_output=True, text=True)
    b = json.loads(out.stdout)["benchmarks"][0]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    return b["real_time"] * scale, b["total"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", default="100,1000")
    parser.add_argument("--bench", default=os.path.join(os.path.dirname(__file__), "..", "build", "bench", "rbso_bench"))
    args = parser.parse_args()
    print(f"{'n':>6} {'scipy':>12} {'rbso':>12} {'rbso/scipy':>10}  totals")
    for n in [int(s) for s in args.sizes.split(",")]:
        m = np.random.default_rng(42 + n).uniform(0.0, 1000.0, size=(n, n))
        with tempfile.NamedTemporaryFile(suffix=".f64", delete=False) as f:
            f.write(m.astype("<f8").tobytes())
            path = f.name
        try:
            ts, total_s = scipy_time(m)
            tr, total_r = rbso_time(args.bench, path, n)
        finally:
            os.unlink(path)
        print(f"{n:>6} {ts * 1e3:>10.3f}ms {tr * 1e3:>10.3f}ms {tr / ts:>10.2f}  {total_s:.6f} {total_r:.6f}")


if __name__ == "__main__":
    main()
