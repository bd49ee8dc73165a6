#!/usr/bin/env bash
# Parallel speed-up of `buoysim sweep`: the 12-run sweep of bench/sweep12.sweep.yaml on
# 1 thread and on 2, alternated REPEATS times (default 5) so that both see the same
# machine load. Prints each wall time, the best of each and the median of the pairwise
# speed-ups. A benchmark: it prints numbers and never fails on them.
#
#   bench/bench_sweep.sh [REPEATS]      (from the project root, after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats="${1:-5}"
binary=build/buoysim
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

wall_of() {  # threads -> wall seconds of one sweep
  local start end
  start=$(date +%s.%N)
  "$binary" sweep bench/sweep12.sweep.yaml -o "$work/t$1" --threads "$1" --force >/dev/null 2>&1
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN {print b - a}'
}

one=() two=() ratios=()
for ((r = 1; r <= repeats; r++)); do
  t1=$(wall_of 1)
  t2=$(wall_of 2)
  one+=("$t1") two+=("$t2")
  ratio=$(awk -v a="$t1" -v b="$t2" 'BEGIN {print a / b}')
  ratios+=("$ratio")
  printf 'repeat %d: 1 thread %.2f s, 2 threads %.2f s, speed-up %.2f\n' "$r" "$t1" "$t2" "$ratio"
done
cmp -s "$work/t1/sweep.csv" "$work/t2/sweep.csv" || echo "warning: sweep.csv differs between 1 and 2 threads"
best1=$(printf '%s\n' "${one[@]}" | sort -g | head -1)
best2=$(printf '%s\n' "${two[@]}" | sort -g | head -1)
median=$(printf '%s\n' "${ratios[@]}" | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}')
printf 'best wall: 1 thread %.2f s, 2 threads %.2f s, speed-up of the bests %.2f\n' "$best1" "$best2" "$(awk -v a="$best1" -v b="$best2" 'BEGIN {print a / b}')"
printf 'median pairwise speed-up over %d repeats: %.2f (cores: %d, load before: %s)\n' "$repeats" "$median" "$(nproc)" \
  "$(cut -d' ' -f1 /proc/loadavg)"
