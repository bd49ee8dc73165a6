#!/usr/bin/env bash
# Configures and builds buoysim (Release, warnings as errors) into build/.
#   scripts/build.sh              every target: the buoysim binary, the Python module, tests, benches
#   scripts/build.sh TARGET...    only those targets (run-default.sh builds just `buoysim`)
# The configuration is the same whichever script calls this, so that `scripts/test.sh` after
# `scripts/run-default.sh` compiles only what the first left out (the tests), not everything again.
# Extra cmake options go in $BUOYSIM_CMAKE_ARGS (e.g. "-DBUOYSIM_BENCH=OFF").
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC2086  # the extra options are words
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DBUOYSIM_WERROR=ON ${BUOYSIM_CMAKE_ARGS:-} > build-configure.log 2>&1 \
  || { cat build-configure.log; rm -f build-configure.log; exit 1; }
rm -f build-configure.log
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build build -j "$(nproc)" "${targets[@]}"
