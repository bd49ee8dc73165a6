#!/usr/bin/env bash
# The README's first command: install the packages, build, and run the default scene.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/buoysim simulate scenes/paper.yaml
