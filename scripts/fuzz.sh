#!/usr/bin/env bash
# Builds the scene loader's fuzz target with clang (libFuzzer, AddressSanitizer, UBSan) into
# build-fuzz/ and runs it for a bounded time, seeded from scenes/ and the malformed-scene
# corpus. Exits non-zero when the fuzzer finds a crash, hang, leak or uncaught exception;
# the input that did it is left in build-fuzz/artifacts/ (replay: build-fuzz/fuzz_scene_loader FILE).
#
#   scripts/fuzz.sh [SECONDS]      default 60 (or $BUOYSIM_FUZZ_SECONDS)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-${BUOYSIM_FUZZ_SECONDS:-60}}"

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DBUOYSIM_FUZZ=ON -DBUOYSIM_TESTS=OFF -DBUOYSIM_BENCH=OFF -DBUOYSIM_UNITY=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
rm -f build-fuzz.log
cmake --build build-fuzz -j "$(nproc)" --target fuzz_scene_loader

# New inputs go into the first folder; the seeds are only read.
mkdir -p build-fuzz/corpus build-fuzz/artifacts
build-fuzz/fuzz_scene_loader -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix=build-fuzz/artifacts/ -dict=tests/fuzz/scene.dict \
  build-fuzz/corpus scenes tests/scene/malformed
