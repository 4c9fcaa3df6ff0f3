#!/usr/bin/env bash
# The co-simulation half of the cost model (issue 39): SUMO's time per simulated minute
# against the fleet m (the whole SF extract) and the map's junctions n (four maps, m = 15),
# greedy deciding (its own time is microseconds), high demand, 10 simulated minutes each;
# fits the exponent of each sweep in log-log. Needs tools/build_sf_scenarios.sh.
#   Usage: tools/cosim_cost.sh [BUILD_DIR] [MINUTES]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}
MINUTES=${2:-10}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
FP="$BUILD_DIR/fleetplay"
EPOCHS=$((MINUTES * 60 / 8))
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# One run: prints "x sumo_s_per_min controller_ms_per_min wall_s".
measure() {  # x config taxis
  "$FP" run --config "$2" --world sumo --policy greedy --demand high --horizon "$EPOCHS" --set "scenario.taxis=$3" \
    2>/dev/null | awk -v x="$1" -v min="$MINUTES" '/^timing/ {print x, $8 / min, $13, $2}'
}
echo "# m (whole SF extract, 1652 junctions): SUMO s per simulated minute, controller ms per simulated minute, wall s"
for m in 50 100 250 500; do measure "$m" configs/sf-whole.toml "$m"; done | tee "$TMP/m"
echo "# n (m = 15): the default grid, SF small, SF large, SF whole"
{
  measure 42 configs/default.toml 15
  measure 49 configs/sf-mission-small.toml 15
  measure 775 configs/sf-mission-large.toml 15
  measure 1652 configs/sf-whole.toml 15
} | tee "$TMP/n"
fit() {  # least-squares slope of log(column 2) on log(column 1)
  awk '{x = log($1); y = log($2); n++; sx += x; sy += y; sxx += x * x; sxy += x * y}
       END {printf "%.2f\n", (n * sxy - sx * sy) / (n * sxx - sx * sx)}' "$1"
}
echo "exponent of SUMO's time in m: $(fit "$TMP/m"), in n: $(fit "$TMP/n")"
