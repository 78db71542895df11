#!/usr/bin/env bash
# The one list of Debian 12 packages pdamp needs to build, test, plot and benchmark.
# Usage: sudo scripts/install-deps.sh [--peers] [--fuzz]
#   --peers adds the DEM/FE peers for comparisons and gmsh (which regenerates the committed meshes of
#   tests/data/gmsh and examples/blade_mesh); --fuzz adds clang, for the libFuzzer binaries
#   (-DPDAMP_FUZZ=ON, docs/fuzzing.md; the mutation driver of the unit tests needs no clang).
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libspectra-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-matplotlib python3-numpy
)
peers=(liggghts calculix-ccx gmsh)
fuzz=(clang)
for arg in "$@"; do
  case "$arg" in
    --peers) packages+=("${peers[@]}") ;;
    --fuzz) packages+=("${fuzz[@]}") ;;
    *) echo "install-deps.sh: unknown option $arg (known: --peers --fuzz)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
