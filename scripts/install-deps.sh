#!/usr/bin/env bash
# Installs the Debian 12 packages buoysim builds and runs with. Idempotent: when everything
# is already installed it changes nothing and does not touch the network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libboost-dev libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libsundials-dev libnlopt-cxx-dev
  libosmesa6-dev libstb-dev fonts-dejavu-core
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libx264-dev
  libplplot-dev plplot-driver-cairo libcairo2-dev
  libgtest-dev libbenchmark-dev
  libfftw3-dev zlib1g-dev
  libssl-dev libxml2-dev chromium
  python3-dev pybind11-dev python3-numpy python3-pytest python3-vtk9 python3-matplotlib python3-venv python3-distributed
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
