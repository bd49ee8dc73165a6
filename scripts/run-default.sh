#!/usr/bin/env bash
# The README's first command: install the packages, build the buoysim binary (only it: the
# tests and benches are built by scripts/test.sh, on the same configuration), and run the
# default scene: statics, 600 s of dynamics, a 60 s video of the steady state in the report
# layout (the 3-D view with the live profile and tension panels) and the run's figures, all
# into output/paper/ (replacing an earlier run's outputs there).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh buoysim
build/buoysim run scenes/paper.yaml --layout report --force
