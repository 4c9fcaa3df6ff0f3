#!/usr/bin/env bash
# Instructions per rollout trajectory step on the default map (bench/instructions_per_step.cc),
# counted by callgrind inside RolloutPolicy::decide only: repeatable to a few per mille
# whatever else the machine does, so a regression of the hot path shows up even on a VM
# whose timings drift 2x. BENCHMARKS.md records the figure per commit.
#   tools/instructions_per_step.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
bin=$build/bench/instructions_per_step
[ -x "$bin" ] || { echo "$bin missing: cmake --build $build --target instructions_per_step" >&2; exit 2; }
command -v valgrind >/dev/null || { echo "valgrind not found (apt install valgrind)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/cg" --toggle-collect='fleetplay::RolloutPolicy::decide*' \
  "$bin" > "$out/stdout" 2> "$out/stderr" || { cat "$out/stderr" >&2; exit 1; }
steps=$(sed -n 's/.*trajectory_steps \([0-9]*\).*/\1/p' "$out/stdout")
ir=$(sed -n 's/^summary: \([0-9]*\).*/\1/p' "$out/cg")
[ -n "$steps" ] && [ -n "$ir" ] || { echo "no counts: $(cat "$out/stdout")" >&2; exit 1; }
echo "commit $(git -C "$(dirname "$0")/.." rev-parse --short HEAD 2>/dev/null || echo '?'): $ir instructions, $steps trajectory steps, $(awk -v i="$ir" -v s="$steps" 'BEGIN { printf "%.1f", i / s }') instructions a step"
