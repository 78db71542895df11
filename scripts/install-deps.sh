#!/usr/bin/env bash
# The one list of Debian 12 packages pdamp needs to build, test, plot and benchmark.
# Usage: sudo scripts/install-deps.sh [--peers]   (--peers adds the DEM/FE peers for comparisons)
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libspectra-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-numpy
)
peers=(liggghts calculix-ccx)
if [[ "${1:-}" == "--peers" ]]; then packages+=("${peers[@]}"); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
