#!/usr/bin/env bash
# The main job on a fresh machine: install the dependencies, build, and run the paper scenario.
# Until the mission engine lands (issue 3) this validates the paper scenario, prints its map summary
# and renders the map with its targets and robot starts for the scenario's seed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/apps/rbso map validate maps/paper.yaml
./build/apps/rbso map info maps/paper.yaml
./build/apps/rbso map info --json maps/paper.yaml > out/paper-map.json
./build/apps/rbso map render maps/paper.yaml --out out/paper-map.svg
echo "results: out/paper-map.json, picture: out/paper-map.svg"
