#!/usr/bin/env python3
"""Compare the output folders of two `rbso run`s (hidden files such as .lock aside): trajectory.csv (and captures/iterations files
when present) byte for byte, results.json with its timing fields removed (every key named time_s
or ending in _time_s). Exit 0 when they match, 1 with one line per difference otherwise.

    scripts/compare_runs.py BEFORE_DIR AFTER_DIR
"""
import json
import sys
from pathlib import Path


def untimed(value):
    if isinstance(value, dict):
        return {k: untimed(v) for k, v in value.items() if not (k == "time_s" or k.endswith("_time_s"))}
    if isinstance(value, list):
        return [untimed(v) for v in value]
    return value


def main(a, b):
    a, b = Path(a), Path(b)
    differences = []
    names = sorted({p.name for p in a.iterdir() if not p.name.startswith(".")} | {p.name for p in b.iterdir() if not p.name.startswith(".")})
    for name in names:
        pa, pb = a / name, b / name
        if not pa.exists() or not pb.exists():
            differences.append(f"{name}: only in {a if pa.exists() else b}")
        elif name == "results.json":
            if untimed(json.loads(pa.read_text())) != untimed(json.loads(pb.read_text())):
                differences.append(f"{name}: differs beyond timing fields")
        elif pa.read_bytes() != pb.read_bytes():
            differences.append(f"{name}: bytes differ")
    for line in differences:
        print(line)
    if not differences:
        print(f"same: {', '.join(names)} (results.json without timing fields)")
    return 1 if differences else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
