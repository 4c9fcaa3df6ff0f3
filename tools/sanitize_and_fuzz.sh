#!/usr/bin/env bash
# The hardening half of the test command (README, CI): the planning core built with clang
# under AddressSanitizer + UndefinedBehaviorSanitizer, its tests run, then every fuzz
# target (tests/fuzz/) for FUZZ_SECONDS each, seeded from tests/fuzz/seeds and from the real
# files in ../shared/data where they are. The SUMO and libtorch suites run on the Release
# build (neither library is built with sanitizers).
#   tools/sanitize_and_fuzz.sh                    build, test, fuzz 20 s per target
#   FUZZ_SECONDS=600 tools/sanitize_and_fuzz.sh   a long run (BENCHMARKS.md)
#   FUZZ_ONLY=fuzz_sumo_net tools/sanitize_and_fuzz.sh
# Exit status non-zero on a failed test or a fuzz finding; the finding's input is kept in
# $BUILD_DIR/fuzz-findings/ (reproduce: $BUILD_DIR/tests/fuzz/TARGET FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-asan}
FUZZ_SECONDS=${FUZZ_SECONDS:-20}
SHARED=${FLEETPLAY_SHARED_DIR:-../shared}
JOBS=${JOBS:-$(nproc)}

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DFLEETPLAY_CORE_ONLY=ON -DFLEETPLAY_SANITIZE=address,undefined -DFLEETPLAY_FUZZ=ON > "$BUILD_DIR.configure.log" \
  || { cat "$BUILD_DIR.configure.log"; exit 1; }
cmake --build "$BUILD_DIR" -j "$JOBS"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
if [ -z "${FUZZ_ONLY:-}" ]; then
  ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS"
fi

# Seeds: the committed ones, the repository's own files, nets written here, and small cuts
# of the real data.
seeds=$BUILD_DIR/fuzz-seeds
rm -rf "$seeds" && mkdir -p "$seeds"
for d in tests/fuzz/seeds/*/; do cp -r "$d" "$seeds/"; done
cp configs/*.toml "$seeds/fuzz_scenario_config/"
# Nets: the embedded scenario's, and small SUMO grids written here (with and without
# internal lanes: connections, turns and internal-junction chains for the turn graph).
mkdir -p "$seeds/fuzz_sumo_net"
cp nets/downtown.net.xml "$seeds/fuzz_sumo_net/"
if command -v netgenerate > /dev/null; then
  export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}  # Debian's SUMO; netgenerate warns without it
  netgenerate --grid --grid.number=3 --grid.length=100 -o "$seeds/fuzz_sumo_net/grid3-turns.net.xml" > /dev/null
  netgenerate --grid --grid.number=3 --grid.length=100 --no-internal-links true \
    -o "$seeds/fuzz_sumo_net/grid3.net.xml" > /dev/null
else
  echo "fuzz: netgenerate not found (tools/setup.sh installs SUMO): net seeds are the embedded net only"
fi
for m in models/downtown-3taxis/*/; do cp "$m/model.toml" "$seeds/fuzz_gnn_model/$(basename "$m").toml"; done
if [ -d "$SHARED/data/cabspotting" ]; then
  traces=("$SHARED"/data/cabspotting/new_*.txt.gz)
  for f in "${traces[@]:0:5}"; do
    # head closes the pipe early: zcat's SIGPIPE is expected, not a failure.
    (zcat "$f" | head -200 > "$seeds/fuzz_cabspotting/$(basename "$f" .gz)") || true
  done
fi

findings=$BUILD_DIR/fuzz-findings
mkdir -p "$findings"
# The targets write each input to a scratch folder under $TMPDIR, removed when they exit;
# one that crashes or is killed leaves it: here inside the build folder, emptied afterwards.
fuzz_tmp=$BUILD_DIR/fuzz-tmp
mkdir -p "$fuzz_tmp"
status=0
for exe in "$BUILD_DIR"/tests/fuzz/fuzz_*; do
  [ -x "$exe" ] && [ -f "$exe" ] || continue
  target=$(basename "$exe")
  [ -n "${FUZZ_ONLY:-}" ] && [ "$target" != "$FUZZ_ONLY" ] && continue
  corpus=$BUILD_DIR/fuzz-corpus/$target
  mkdir -p "$corpus"
  log=$BUILD_DIR/fuzz-$target.log
  # -rss_limit_mb: a reader that trusts a count in the file and allocates for it is a
  # finding, not a slow run. -timeout: one input taking 10 s is a hang.
  if TMPDIR=$fuzz_tmp "$BUILD_DIR/tests/fuzz/$target" -max_total_time="$FUZZ_SECONDS" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
       -artifact_prefix="$findings/$target-" -print_final_stats=1 "$corpus" "$seeds/$target" > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz: $target: $runs inputs in ${FUZZ_SECONDS} s, no finding (corpus $(ls "$corpus" | wc -l) files)"
  else
    echo "fuzz: $target: FINDING (log $log, input in $findings/)"
    grep -m 20 -E 'ERROR|SUMMARY|runtime error|terminate|what\(\)|#[0-9] ' "$log" || tail -30 "$log"
    status=1
  fi
done
rm -rf "$fuzz_tmp"
exit $status
