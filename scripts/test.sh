#!/usr/bin/env bash
# The README's test command: install the packages, build everything (warnings as errors, the
# configuration scripts/run-default.sh uses too, so after it only the tests still compile), and
# run the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
