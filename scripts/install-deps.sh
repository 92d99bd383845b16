#!/usr/bin/env bash
# Installs the Debian packages tmdopt builds and runs with, when any is missing.
# Usage: scripts/install-deps.sh   (as root, or with sudo available)
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  ccache                 # compiler cache: rebuilds of unchanged objects are served from it (.ci/run)
  libeigen3-dev          # dense/sparse linear algebra and eigensolvers (vbtmd)
  libnlopt-dev libnlopt-cxx-dev  # NLopt derivative-free peers (optim)
  libpagmo-dev           # pagmo 2 peers: CMA-ES, xNES, DE family, PSO, ... (optim/pagmo; pulls Boost.Serialization, TBB)
  libbenchmark-dev       # Google Benchmark (bench)
  libgtest-dev googletest  # GoogleTest (tests)
  nlohmann-json3-dev     # JSON configs and results
  libcli11-dev           # command-line parsing (app)
  libsqlite3-dev         # the journals of suites and studies (journal/: --resume after a crash or kill -9)
  python3-matplotlib python3-numpy  # plots in results/ (scripts/plot_*.py)
  clang-14 libclang-rt-14-dev  # libFuzzer + ASan/UBSan runtimes for the fuzz preset (scripts/fuzz.sh)
  libopenmpi-dev openmpi-bin  # MPI (parallel/): mpirun -np N tmdopt suite|study|optimize across processes and nodes; optional, the build works without
  llvm-14                # llvm-symbolizer: function names and lines in sanitizer reports (only Recommended by clang-14)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
