#!/usr/bin/env bash
# Installs the dependencies, builds everything (warnings are errors when CI is set), runs the whole
# test suite, then every libFuzzer target of the map readers for RBSO_FUZZ_SECONDS (default 30; 0
# skips them) and fails on any finding, then the suite under AddressSanitizer + UBSan and its
# threaded tests under ThreadSanitizer (scripts/sanitizers.sh; RBSO_SANITIZERS=0 skips them).
# .ci/run calls exactly this.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure -j"$(nproc 2>/dev/null || echo 2)")
fuzz_seconds=${RBSO_FUZZ_SECONDS:-30}
if [[ $fuzz_seconds != 0 ]]; then bash scripts/fuzz.sh "$fuzz_seconds"; fi
if [[ ${RBSO_SANITIZERS:-1} != 0 ]]; then bash scripts/sanitizers.sh; fi
