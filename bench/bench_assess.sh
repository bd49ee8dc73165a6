#!/usr/bin/env bash
# The worked example's assessment from scratch (scenes/harbour_entrance.assess.yaml: 16
# conditions and a 50-year storm of 5 seeds, 21 runs of 900 s), on 2 threads into a fresh
# folder: the wall time of the whole command, of its runs and of its report (the command's
# own last line; the wall time also holds the design storm's video), then once more from its
# cache (the video and the report alone). A benchmark: it prints
# numbers and never fails on them.
#
#   bench/bench_assess.sh      (from the project root, after scripts/build.sh buoysim)
set -euo pipefail
cd "$(dirname "$0")/.."
binary=build/buoysim
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run() {  # label, extra arguments -> prints the wall time and the command's summary line
  local start end
  echo "load before ($1): $(cut -d' ' -f1-3 /proc/loadavg)"
  start=$(date +%s.%N)
  "$binary" assess scenes/harbour_entrance.assess.yaml -o "$work/out" --threads 2 "${@:2}" 2>/dev/null |
    grep "^assessment '"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" -v l="$1" 'BEGIN {printf "%s: %.1f s wall\n", l, b - a}'
}
run "fresh"
run "from the cache" --force
echo "cores: $(nproc)"
