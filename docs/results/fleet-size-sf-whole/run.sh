#!/usr/bin/env bash
# Issue 39 item 4, the question an operator asks: how many taxis for a given wait? The whole
# SF extract's peak hour (medium demand, the cab traces' busiest hours) in SUMO, at 25, 50
# and 100 taxis, for greedy, auction-cover and SUMO's greedyClosest on the same requests:
# OUT/sweep.md and OUT/sweep.png (mean and p90 wait against taxis, one curve a policy).
# Run from the repository root after tools/build_sf_scenarios.sh; OUT defaults to
# out/fleet-size-sf-whole. (The whole-day scenario of issue 39 item 2 is not built yet.)
set -euo pipefail
F=${F:-build/fleetplay}
OUT=${OUT:-out/fleet-size-sf-whole}
$F sweep --config configs/sf-whole.toml --world sumo --grid "scenario.taxis=${TAXIS:-25,50,100}" \
  --policies greedy,auction-cover,sumo:greedyClosest --demands medium --episodes "${EPISODES:-2}" --jobs "${JOBS:-2}" \
  --out "$OUT" --resume
