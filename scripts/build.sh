#!/usr/bin/env bash
# Configures and builds rbso in ./build (Release). Used by the run and test scripts.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc 2>/dev/null || echo 2)" "$@"
