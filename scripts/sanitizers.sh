#!/usr/bin/env bash
# The test suite under sanitizers (gcc's): every ctest test built with AddressSanitizer +
# UndefinedBehaviorSanitizer in build-asan/, and the threaded tests (parallel loop, planner rows and
# pairs on worker threads, concurrent collision queries, Bug missions planning pairs on two
# threads, bench jobs on two threads) under ThreadSanitizer in build-tsan/. Any report fails the
# run. Benchmarks and the Python module (loaded by an uninstrumented interpreter) are not built.
#   scripts/sanitizers.sh [asan|tsan|all]   (default all)
# scripts/test.sh runs it after the Release suite (RBSO_SANITIZERS=0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
jobs=$(nproc 2>/dev/null || echo 2)

configure() {  # configure DIR SANITIZERS
  # Release's flags at -O2 with line tables, NDEBUG included. The instrumented suite is still
  # slow: the geodesic missions take about 17 times their Release time.
  cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -g1 -DNDEBUG" \
    -DRBSO_SANITIZE="$2" -DRBSO_BUILD_BENCH=OFF -DRBSO_BUILD_PYTHON=OFF >/dev/null
}

if [[ $which == all || $which == asan ]]; then
  configure build-asan address,undefined
  cmake --build build-asan -j"$jobs"
  # Leak checks on (OMPL's own leaks suppressed: tests/sanitizers/lsan.supp); a report of any kind
  # ends the process with a non-zero code.
  export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # Every test, except repeats of the longest sweeps, whose code the kept ones already run under
  # ASan (all of them run in the Release suite): the lazy-vs-full mission comparisons for
  # geodesic and PRM keep their first block of five paper seeds (the others took ~110 s and ~70 s
  # each here), the CLI paper runs their first three seeds (~23 s each), and the every-strategy x
  # every-planner missions the rbso strategy's 46 (the other strategies call the planners alike).
  asan_skip='LazyMissions[.].*/(geodesic|prm)_seeds(6to10|11to15|16to20)|Seeds/PaperRuns[.].*/[3-9]$'
  asan_skip+='|EveryStrategyEveryPlanner[.].*/(pso|gso|levy|sweep|random_walk)_'
  (cd build-asan && ctest --output-on-failure -j"$jobs" --timeout 1800 -E "$asan_skip")
fi

if [[ $which == all || $which == tsan ]]; then
  configure build-tsan thread
  cmake --build build-tsan -j"$jobs" --target rbso_unit_tests
  # Races TSan cannot judge inside uninstrumented OMPL are suppressed: tests/sanitizers/tsan.supp.
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizers/tsan.supp
  threaded='ParallelFor.*:ThreadBudget.*:GeodesicRows.*:OmplPlanner.PairsDoNotDependOnTheThreadCount'
  threaded+=':OmplPlanner.MatrixRowsEqualRowByRowAnswersWhateverTheThreadCount:FreeSpace.ConcurrentQueriesAgree'
  threaded+=':CollisionWorld.ConcurrentQueriesAgreeWithSequentialOnes:StopCondition.*:PlannerContract.*'
  threaded+=':CostModelGeodesic.*:BenchFailures.*:Faults.*:LazyAllocator.RefiningAheadWhileSolvingChangesNothing'
  threaded+=':Baselines/EveryStrategy.RunsAShortPaperMissionWithEveryKindOfPlanner/rbso_bug:Mission.*:ParallelInvokeBeside.*'
  build-tsan/tests/rbso_unit_tests --gtest_filter="$threaded"
fi
