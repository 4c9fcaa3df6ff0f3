#!/usr/bin/env bash
# Builds a model library for Wasserstein switching (Sec. III-C): chooses K representative
# demands among a scenario's per-hour models (the W1 medoids of their p_eta, `fleetplay
# models --choose`), labels STATES random states of each with rollout and trains one GNN per
# representative into OUT/NAME. Resumable: gen-data appends to its data file and a trained
# model directory is kept.
#
#   tools/build_model_library.sh CONFIG K STATES OUT [gen-data options...] [--train train options...]
#   tools/build_model_library.sh configs/sf-mission-small.toml 3 20000 build/libraries/sf-mission-small
#   tools/build_model_library.sh configs/sf-mission-large.toml 3 3000 build/libraries/sf-mission-large \
#     --world sumo --param rollout.samples=500 --train --epochs 20
#
# --world sumo labels states with the [sumo] section's epochs, for networks that run in SUMO.
# Then: fleetplay models --library OUT, and --param switching.library=OUT.
set -euo pipefail
if [ $# -lt 4 ]; then
  sed -n '2,14p' "$0"
  exit 2
fi
config=$1 k=$2 states=$3 out=$4
shift 4
gen_args=() train_args=()
while [ $# -gt 0 ] && [ "$1" != "--train" ]; do gen_args+=("$1"); shift; done
if [ $# -gt 0 ]; then shift; train_args=("$@"); fi
bin=${FLEETPLAY:-build/fleetplay}
names=$("$bin" models --choose "$k" --config "$config" --names)
"$bin" models --choose "$k" --config "$config"
mkdir -p "$out/data"
for name in $names; do
  if [ -f "$out/$name/model.toml" ]; then
    echo "== $name: trained already ($out/$name)"
    continue
  fi
  echo "== $name: $states labelled states"
  "$bin" gen-data --config "$config" --demand "$name" --states "$states" --out "$out/data/$name.txt" ${gen_args[@]+"${gen_args[@]}"}
  echo "== $name: training"
  "$bin" train --config "$config" --data "$out/data/$name.txt" --out "$out/$name" ${train_args[@]+"${train_args[@]}"}
done
"$bin" models --library "$out"
