#!/usr/bin/env bash
# Issue 39 item 2: a real day on the whole SF extract (1652 junctions) in SUMO at an operator's
# fleet sizes. Friday 23 May 2008, 04:00 to 04:00, every cab trip of the traces that starts in
# the extract, replayed as requests; 100, 250 and 500 taxis; each policy on the same requests
# (SUMO's greedyClosest among them). Each run prints its hourly RSS and wall time (the `hour`
# lines of OUT/tN/POLICY.log). A run whose results.csv exists is skipped, so the script
# resumes. Run from the repository root after tools/build_sf_scenarios.sh; OUT defaults to
# out/day-sf-whole; TAXIS and POLICIES choose a subset; PARAMS is added to each run's command
# line (e.g. PARAMS="--param rollout-ce.agents=16 --param rollout-ce.samples=500" for
# POLICIES=rollout-ce: a decision at 500 taxis ~1 s, the day ~3 h of CPU).
set -euo pipefail
F=${F:-build/fleetplay}
OUT=${OUT:-out/day-sf-whole}
day=(--config configs/sf-whole.toml --world sumo --replay build/sf/whole.trips.csv
     --replay-start '2008-05-23 04:00' --replay-hours 24 --compare none)
for n in ${TAXIS:-100 250 500}; do
  for p in ${POLICIES:-greedy sumo:greedyClosest auction-cover}; do
    dir="$OUT/t$n/${p/:/-}"
    [ -f "$dir/results.csv" ] && continue
    mkdir -p "$dir"
    /usr/bin/time -v "$F" run "${day[@]}" --taxis "$n" --policy "$p" ${PARAMS:-} --out "$dir" > "$dir.log" 2>&1
  done
done
