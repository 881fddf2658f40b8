#!/usr/bin/env bash
# Builds the libFuzzer targets of the grid map readers (fuzz/) with clang in build-fuzz/ and runs
# each for SECONDS (default 60), seeded with maps/real, the bad-map corpus
# tests/data/bad-maps and a few tiny maps. Exits non-zero when any target finds a crash, a leak,
# undefined behaviour, an uncaught exception, a broken invariant or an allocation above the limit;
# the reproducer is left in build-fuzz/findings/<target>/.
#   scripts/fuzz.sh [SECONDS]        env: RBSO_FUZZ_BUILD (build folder), RBSO_FUZZ_JOBS (make -j, 2),
#                                         RBSO_FUZZ_PARALLEL (targets at a time, one per core)
# scripts/test.sh runs it after the unit and integration tests (RBSO_FUZZ_SECONDS, default 30).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${1:-60}
build=${RBSO_FUZZ_BUILD:-$root/build-fuzz}
real=$root/maps/real
bad=$root/tests/data/bad-maps

cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER="${CXX_FUZZ:-clang++}" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"${RBSO_FUZZ_JOBS:-2}"

# Seeds: copies, so that the corpus folders can grow without touching the sources.
seed() {  # seed TARGET FILE...
  local dir=$build/corpus/$1
  shift
  mkdir -p "$dir"
  for f in "$@"; do [[ -f $f ]] && cp "$f" "$dir/"; done
}
rm -rf "$build/corpus" "$build/findings"
shopt -s nullglob
seed fuzz_movingai_map "$real"/movingai/*.map "$bad"/*.map
seed fuzz_movingai_scen "$real"/movingai/*.scen "$bad"/*.scen
seed fuzz_ros_yaml "$real"/ros/*.yaml "$bad"/*.yaml
seed fuzz_ompl_ppm "$real"/ompl/*.ppm "$bad"/*.ppm
printf 'type octile\nheight 2\nwidth 3\nmap\n.@T\nGSW\n' >"$build/corpus/fuzz_movingai_map/tiny.map"
printf 'version 1\n0\ttiny.map\t3\t2\t0\t0\t1\t1\t1.41421356\n' >"$build/corpus/fuzz_movingai_scen/tiny.scen"
printf 'P6\n2 2\n255\n\377\377\377\000\000\000\200\200\200\177\377\377' >"$build/corpus/fuzz_ompl_ppm/tiny.ppm"
printf 'P3 2 1 255 255 255 255 0 0 0\n' >"$build/corpus/fuzz_ompl_ppm/plain.ppm"
# The PGM target reads one leading selector byte (mode, negate, unknown), then the image. The 4 MB
# 100by100_10.pgm is left out: it would make every execution slow.
mkdir -p "$build/corpus/fuzz_ros_pgm"
i=0
for f in "$real"/ros/*.pgm "$bad"/*.pgm; do
  [[ $(stat -c %s "$f") -gt 1000000 ]] && continue
  for sel in '\000' '\005' '\112'; do
    { printf "$sel"; cat "$f"; } >"$build/corpus/fuzz_ros_pgm/seed-$i"
    i=$((i + 1))
  done
done
# Small crops of the real images make fast executions that still look like real maps.
if command -v python3 >/dev/null; then
  python3 - "$build/corpus" "$real"/ros/*.pgm "$real"/ompl/*.ppm <<'PY'
import os, re, sys
out = sys.argv[1]
for path in sys.argv[2:]:
    data = open(path, "rb").read()
    m = re.match(rb"(P[56])\s+(?:#[^\n]*\n\s*)*(\d+)\s+(?:#[^\n]*\n\s*)*(\d+)\s+(?:#[^\n]*\n\s*)*(\d+)\s", data)
    if not m or int(m.group(4)) > 255:
        continue
    magic, w, h = m.group(1), int(m.group(2)), int(m.group(3))
    ch = 3 if magic == b"P6" else 1
    pix = data[m.end():]
    for k, (x0, y0) in enumerate([(max(0, w // 2 - 24), max(0, h // 2 - 24)), (0, 0), (w // 3, h // 4)]):
        cw, chh = min(48, w - x0), min(48, h - y0)
        rows = b"".join(pix[((y0 + y) * w + x0) * ch:((y0 + y) * w + x0 + cw) * ch] for y in range(chh))
        img = magic + b"\n%d %d\n255\n" % (cw, chh) + rows
        name = os.path.basename(path) + "-crop%d" % k
        if magic == b"P6":
            open(os.path.join(out, "fuzz_ompl_ppm", name), "wb").write(img)
        else:
            for sel in (b"\x00", b"\x05", b"\x4a"):
                open(os.path.join(out, "fuzz_ros_pgm", name + "-%d" % sel[0]), "wb").write(sel + img)
PY
fi
printf '\001P2 3 2 15 0 15 7 3 15 0\n' >"$build/corpus/fuzz_ros_pgm/plain"
printf '\002P5 2 1 65535 \377\377\000\000' >"$build/corpus/fuzz_ros_pgm/wide"

# The targets run side by side, RBSO_FUZZ_PARALLEL at a time (default: one per core).
run_target() {  # run_target TARGET
  local target=$1 log=$build/findings/$1.log
  mkdir -p "$build/findings/$target"
  if "$build/$target" "$build/corpus/$target" -max_total_time="$seconds" -max_len=1048576 \
      -rss_limit_mb=4096 -malloc_limit_mb=512 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/findings/$target/" >"$log" 2>&1; then
    echo "== $target (${seconds}s): $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') executions, no finding"
  else
    echo "!! $target found a problem (log: $log):"
    grep -E 'ERROR|SUMMARY|invariant|uncaught|Test unit written' "$log" | head -10 || tail -20 "$log"
    return 1
  fi
}
parallel=${RBSO_FUZZ_PARALLEL:-$(nproc 2>/dev/null || echo 2)}
status=0
running=0
for target in fuzz_movingai_map fuzz_movingai_scen fuzz_ros_yaml fuzz_ros_pgm fuzz_ompl_ppm; do
  if [[ $running -ge $parallel ]]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  run_target "$target" &
  running=$((running + 1))
done
while [[ $running -gt 0 ]]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
