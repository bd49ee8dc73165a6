#!/usr/bin/env bash
# The README's test command: install the packages, build, and run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DBUOYSIM_WERROR=ON
ctest --test-dir build --output-on-failure -j "$(nproc)"
