#!/usr/bin/env bash
# Throughput and memory of `buoysim sweep` over many short runs: grids of 20, 100, 400 and
# 1000 runs (currents x wave heights on the paper's system, 8 s each, samples every 0.02 s,
# 10 elements; the runs of tests/app/test_sweep_load.cpp) on THREADS threads (default 2).
# Prints, per grid, the wall time, runs/s, the sweep process's peak RSS and its growth per
# run over the smallest grid. A benchmark: it prints numbers and never fails on them.
#
#   bench/bench_sweep_load.sh [THREADS]      (from the project root, after scripts/build.sh)
#
# The peak RSS comes from GNU time (Debian package `time`); without it that column is n/a.
set -euo pipefail
cd "$(dirname "$0")/.."
threads="${1:-2}"
binary=build/buoysim
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
gnu_time=""
if [ -x /usr/bin/time ] && /usr/bin/time -f '%M' true >/dev/null 2>&1; then gnu_time=/usr/bin/time; fi

values() {  # count first step -> "v0, v1, ..."
  awk -v n="$1" -v a="$2" -v d="$3" 'BEGIN {for (i = 0; i < n; i++) printf "%s%g", (i ? ", " : ""), a + i * d}'
}

sweep_file() {  # currents waveHeights -> path of the sweep file
  local file="$work/load_$1x$2.sweep.yaml"
  cat >"$file" <<EOF
name: bench_sweep_load
scene: $PWD/scenes/paper.yaml
set:
  simulation.duration_s: 8
  simulation.output_dt_s: 0.02
  simulation.analysis_start_s: 0
  line.elements: 10
vary:
  current.speed_m_s: [$(values "$1" 0.10 0.01)]
  waves.height_m: [$(values "$2" 0.50 0.02)]
EOF
  echo "$file"
}

load_before=$(cut -d' ' -f1 /proc/loadavg)
printf '%6s %8s %7s %14s %18s\n' runs wall_s runs/s peak_rss_MB growth_kB/run
base_runs="" base_rss=""
for grid in "4 5" "10 10" "20 20" "40 25"; do
  read -r currents heights <<<"$grid"
  runs=$((currents * heights))
  file=$(sweep_file "$currents" "$heights")
  out="$work/out_$runs"
  start=$(date +%s.%N)
  if [ -n "$gnu_time" ]; then
    "$gnu_time" -o "$work/rss" -f '%M' "$binary" sweep "$file" -o "$out" --threads "$threads" >/dev/null 2>&1
    rss=$(tail -1 "$work/rss")
  else
    "$binary" sweep "$file" -o "$out" --threads "$threads" >/dev/null 2>&1
    rss=""
  fi
  end=$(date +%s.%N)
  rm -rf "$out"  # 1000 runs write ~140 MB
  wall=$(awk -v a="$start" -v b="$end" 'BEGIN {print b - a}')
  if [ -z "$rss" ]; then
    printf '%6d %8.2f %7.1f %14s %18s\n' "$runs" "$wall" "$(awk -v n="$runs" -v w="$wall" 'BEGIN {print n / w}')" \
      n/a n/a
    continue
  fi
  if [ -z "$base_runs" ]; then base_runs=$runs base_rss=$rss; fi
  growth=$(awk -v r="$rss" -v b="$base_rss" -v n="$runs" -v m="$base_runs" \
    'BEGIN {if (n > m) print (r - b) / (n - m); else print 0}')
  printf '%6d %8.2f %7.1f %14.1f %18.2f\n' "$runs" "$wall" "$(awk -v n="$runs" -v w="$wall" 'BEGIN {print n / w}')" \
    "$(awk -v r="$rss" 'BEGIN {print r / 1024}')" "$growth"
done
printf 'threads: %d, cores: %d, load before: %s\n' "$threads" "$(nproc)" "$load_before"
