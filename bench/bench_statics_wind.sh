#!/usr/bin/env bash
# The statics of scenes/harbour_entrance.yaml where a wind on the buoy works against the ebb on
# hull and chain (the chain then lies folded on the frictionless bed; statics.cpp's pseudo-time
# flow): for each ebb speed and each wind speed, whether `buoysim statics` converged, after how
# many iterations, the buoy's offset and bearing, and the wall time. A benchmark: it prints
# numbers and never fails on them.
#
#   bench/bench_statics_wind.sh [EBBS] [WINDS]      (from the project root, after scripts/build.sh)
#   default EBBS "0.9", WINDS "11 12 13 14 15 16 17 18 19" (m/s; the ebb towards 270 deg, the wind towards 90)
set -euo pipefail
cd "$(dirname "$0")/.."
ebbs="${1:-0.9}"
winds="${2:-11 12 13 14 15 16 17 18 19}"
binary=build/buoysim
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

printf 'load before: %s (cores: %d)\n' "$(cut -d' ' -f1-3 /proc/loadavg)" "$(nproc)"
printf '%8s %8s  %-14s %10s %12s %10s %8s\n' ebb_m_s wind_m_s result iterations residual_N offset_m wall_s
for ebb in $ebbs; do
  for wind in $winds; do
    start=$(date +%s.%N)
    "$binary" statics scenes/harbour_entrance.yaml --set current.speed_m_s="$ebb" --set current.direction_deg=270 \
      --set wind.speed_m_s="$wind" --set wind.direction_deg=90 -o "$work/s" --force >"$work/log" 2>&1 || true
    end=$(date +%s.%N)
    json="$work/s/statics.json"
    if [[ -f "$json" ]]; then
      read -r converged iterations residual offset < <(/usr/bin/python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))["statics"]
print("converged" if s["converged"] else "NOT-CONVERGED", s["iterations"], "%.2e" % s["residual_N"],
      "%.2f@%.0f" % (s["buoy_offset_m"], s["buoy_bearing_deg"]))' "$json")
    else
      converged="failed" iterations="-" residual="-" offset="-"
    fi
    printf '%8s %8s  %-14s %10s %12s %10s %8.2f\n' "$ebb" "$wind" "$converged" "$iterations" "$residual" "$offset" \
      "$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')"
    rm -rf "$work/s"
  done
done
printf 'load after: %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
