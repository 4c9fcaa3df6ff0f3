#!/usr/bin/env bash
# One command from scenarios (a map and its demand, e.g. from `fleetplay import` or
# tools/build_sf_scenarios.sh) to a size-independent ("city") GNN, trained on the states it
# meets (DAgger): round 0 labels STATES random states per map and demand level with rollout
# and trains; each later round labels the states the last round's network visits in its own
# episodes and trains on everything so far, starting from the last round's weights. Several
# maps train one network (their states share the batches). Resumable: gen-data appends and
# resumes, a round whose model exists is kept; deterministic for a seed.
#
#   tools/train_city_model.sh OUT CONFIG [CONFIG...]
#   ROUNDS=2 STATES=3000 DEMANDS=low,medium,high tools/train_city_model.sh build/city configs/sf-mission-large.toml
#
# Environment: ROUNDS (DAgger rounds after round 0, default 2), STATES (per map, level and
# round, default 3000), DEMANDS (levels, default medium), GEN_ARGS (gen-data options, default
# "--param rollout.samples=500"), TRAIN_ARGS (train options, default "--epochs 20"),
# FLEETPLAY (the binary, default build/fleetplay). The model: OUT/model (OUT/roundR copied).
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,17p' "$0"
  exit 2
fi
out=$1
shift
configs=("$@")
rounds=${ROUNDS:-2} states=${STATES:-3000} demands=${DEMANDS:-medium}
read -r -a gen_args <<<"${GEN_ARGS:---param rollout.samples=500}"
read -r -a train_args <<<"${TRAIN_ARGS:---epochs 20}"
bin=${FLEETPLAY:-build/fleetplay}
mkdir -p "$out/data"
stem() { basename "$1" .toml; }
start=$(date +%s)

for ((round = 0; round <= rounds; round++)); do
  model="$out/round$round"
  if [ -f "$model/model.toml" ]; then
    echo "== round $round: trained already ($model)"
    continue
  fi
  for config in "${configs[@]}"; do
    for level in ${demands//,/ }; do
      if [ "$round" -eq 0 ]; then
        data="$out/data/$(stem "$config")-$level-random.txt"
        echo "== round 0: $states random states of $(stem "$config"), demand $level"
        "$bin" gen-data --config "$config" --demand "$level" --states "$states" --out "$data" "${gen_args[@]}"
      else
        data="$out/data/$(stem "$config")-$level-visit$round.txt"
        echo "== round $round: $states states the round-$((round - 1)) network meets on $(stem "$config"), demand $level"
        "$bin" gen-data --config "$config" --demand "$level" --states "$states" --out "$data" "${gen_args[@]}" \
          --visit gnn --param gnn.model="$out/round$((round - 1))"
      fi
    done
  done
  # Every file so far: the first map's by --data, the others' by --map-data CONFIG=FILE.
  data_args=() map_args=()
  for config in "${configs[@]}"; do
    for f in "$out/data/$(stem "$config")"-*.txt; do
      if [ "$config" = "${configs[0]}" ]; then data_args+=("$f"); else map_args+=(--map-data "$config=$f"); fi
    done
  done
  resume=()
  [ "$round" -gt 0 ] && resume=(--resume "$out/round$((round - 1))")
  echo "== round $round: training on ${#data_args[@]} + $((${#map_args[@]} / 2)) files"
  "$bin" train --family city --config "${configs[0]}" --data "${data_args[@]}" ${map_args[@]+"${map_args[@]}"} \
    ${resume[@]+"${resume[@]}"} --out "$model" "${train_args[@]}"
done
rm -rf "$out/model"
cp -r "$out/round$rounds" "$out/model"
echo "== model -> $out/model ($(( $(date +%s) - start )) s)"
