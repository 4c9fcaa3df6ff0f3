#!/usr/bin/env bash
# Installs fleetplay's dependencies from Debian's packages (only those missing) and builds
# Release into build/. Idempotent: a second run installs nothing and rebuilds what changed.
#   tools/setup.sh            install + configure + build
#   BUILD_DIR=out tools/setup.sh
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ccache pkg-config python3
  sumo sumo-tools                    # SUMO 1.15: sumo, netconvert, libsumocpp, libtracicpp
  libtorch-dev libopenblas0-pthread  # libtorch 1.13 (CPU); OpenBLAS, else reference BLAS
  libeigen3-dev libpugixml-dev libtomlplusplus-dev libcli11-dev nlohmann-json3-dev zlib1g-dev
  coinor-libcbc-dev                  # MILP solver for the oracle
  libgtest-dev libbenchmark-dev gnuplot-nox
  xvfb xauth                         # tests run sumo-gui (fleetplay run --gui) on a virtual display
  clang libclang-rt-14-dev           # tools/sanitize_and_fuzz.sh: ASan/UBSan and libFuzzer
  procps                             # tests signal their own runs (pkill, pgrep)
  libopenmpi-dev openmpi-bin         # fleetplay-mpi: eval and gen-data over mpirun ranks
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release
cmake --build "$BUILD_DIR" -j "$(nproc)"
