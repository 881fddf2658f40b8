#!/usr/bin/env bash
# The main job on a fresh machine: install the dependencies, build, and run the paper scenario
# (maps/paper.yaml: 20 robots, 10 targets, Table 2 parameters, Bug2 planner), printing a summary and
# writing out/paper/{results.json,trajectory.csv,snapshot-*.svg,progress.svg}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Only the command-line tool: the tests and benchmarks are built by scripts/test.sh.
bash scripts/build.sh --target rbso
./build/apps/rbso run maps/paper.yaml --out out/paper --render "$@"
