#!/usr/bin/env bash
# Co-simulation cost: wall time of one 60-minute episode of the default scenario (3 taxis,
# greedy, medium demand) with libsumo and with TraCI, against SUMO alone serving the same
# persons from a route file with its own greedyClosest dispatcher (no controller).
# Prints the median of REPS runs of each.   Usage: tools/bench_cosim.sh [BUILD_DIR] [REPS] [DEMAND]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${1:-build}
REPS=${2:-5}
DEMAND=${3:-medium}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
FP="$BUILD_DIR/fleetplay"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }

for bridge in libsumo traci; do
  for i in $(seq "$REPS"); do
    "$FP" run --bridge "$bridge" --policy greedy --demand "$DEMAND" | awk '/^timing/ {print $2, $8, $13}'
  done > "$TMP/$bridge"
  printf "%-8s episode wall %s s, inside SUMO %s s, controller %s ms per simulated minute\n" "$bridge" \
    "$(cut -d' ' -f1 "$TMP/$bridge" | median)" "$(cut -d' ' -f2 "$TMP/$bridge" | median)" \
    "$(cut -d' ' -f3 "$TMP/$bridge" | median)"
done

"$FP" run --policy sumo:greedyClosest --demand "$DEMAND" --write-routes "$TMP/episode.rou.xml" > /dev/null
for i in $(seq "$REPS"); do
  start=$EPOCHREALTIME
  sumo -c sumo_scenarios/downtown.sumocfg -r "$TMP/episode.rou.xml" --device.taxi.dispatch-algorithm greedyClosest \
    --device.taxi.dispatch-period 8 --end 3600 --no-warnings true --tripinfo-output "$TMP/alone.xml" \
    --tripinfo-output.write-unfinished true > /dev/null
  end=$EPOCHREALTIME
  awk -v a="$start" -v b="$end" 'BEGIN {printf "%.3f\n", b - a}'
done > "$TMP/alone"
printf "%-8s whole sumo process %s s (same persons, greedyClosest, no controller)\n" "alone" "$(median < "$TMP/alone")"
