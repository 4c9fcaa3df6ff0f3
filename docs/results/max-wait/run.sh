#!/usr/bin/env bash
# Issue 40, item 3: each policy's wait, empty km and abandoned share at maximum waits of 5, 10
# and 15 minutes in SUMO, and rollout-ce's gain over its base (auction) when the planning
# model knows the maximum wait and when it does not (--unplanned-max-wait, same episodes).
# Run from the repository root after tools/build_sf_scenarios.sh; OUT defaults to out/max-wait.
# Episodes per level (EPISODES_SMALL, EPISODES_LARGE, EPISODES_BOLOGNA) are sized for a
# 2-core machine: a SF-large rollout-ce episode takes ~2 min there, a Bologna one ~1.5 min.
set -euo pipefail
F=${F:-build/fleetplay}
OUT=${OUT:-out/max-wait}
JOBS=${JOBS:-2}
policies="greedy,auction,auction-cover,rollout-ce,sumo:greedyClosest"
run() {  # map config episodes max_wait
  local map=$1 cfg=$2 n=$3 w=$4
  $F eval --config "$cfg" --world sumo --policies "$policies" --demands high --episodes "$n" --jobs "$JOBS" \
    --max-wait "$w" --out "$OUT/$map-w$w" --resume
  $F eval --config "$cfg" --world sumo --policies rollout-ce --demands high --episodes "$n" --jobs "$JOBS" \
    --max-wait "$w" --unplanned-max-wait --out "$OUT/$map-w$w-unplanned" --resume
}
for w in 5 10 15; do run sf-small configs/sf-mission-small.toml "${EPISODES_SMALL:-20}" $w; done
for w in 5 10 15; do run sf-large configs/sf-mission-large.toml "${EPISODES_LARGE:-4}" $w; done
for w in 5 10 15; do run bologna configs/bologna-joined.toml "${EPISODES_BOLOGNA:-3}" $w; done
