#!/bin/sh
# The small architecture search behind the default GNN widths (BENCHMARKS.md, "GNN size
# search"): trains the move and pickup networks of several widths on the same labelled
# states of one demand level and reports validation accuracy, training time, weights and
# the model-world wait of the gnn policy over 20 episodes.
# Usage: tools/gnn_size_search.sh DATA_FILE LEVEL OUT_DIR [EPOCHS]
set -eu
data=$1; level=$2; out=$3; epochs=${4:-20}
bin=${FLEETPLAY_BIN:-build/fleetplay}
mkdir -p "$out"
printf 'move_gcn move_mlp weights move_acc pickup_acc train_s gnn_wait greedy_wait\n' > "$out/search.txt"
for cfg in "16,16 64,64,64" "8,8 32,32,32" "16,4 64,64,64" "32,32 128,64,64"; do
  set -- $cfg
  dir="$out/gcn$1-mlp$2"
  "$bin" train --threads 1 --data "$data" --out "$dir" --epochs "$epochs" --move-gcn "$1" --move-mlp "$2" > "$dir.log" 2>&1
  acc=$(grep 'validation accuracy' "$dir.log" | sed 's/.*pickup \([0-9.]*\).*move \([0-9.]*\).*; \([0-9.]*\) s/\2 \1 \3/')
  # the move network's weight count: the last "N weights" of the "model ->" line
  weights=$(grep '^model ->' "$dir.log" | sed 's/.*, \([0-9]*\) weights, [0-9]* KiB)$/\1/')
  "$bin" eval --world model --policies greedy,gnn --demands "$level" --episodes 20 --param gnn.model="$dir" \
    --out "$dir-eval" > "$dir-eval.log" 2>&1
  waits=$(grep "^| $level | " "$dir-eval/table.md" | awk -F'|' '{print $5}' | awk '{print $1}' | tr '\n' ' ')
  set -- $waits
  printf '%s %s %s %s %s %s\n' "$cfg" "$weights" "$acc" "$2" "$1" >> "$out/search.txt"
done
cat "$out/search.txt"
