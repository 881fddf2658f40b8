#!/usr/bin/env bash
# Installs the dependencies, builds everything (warnings are errors when CI is set) and runs the
# whole test suite. .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)"
