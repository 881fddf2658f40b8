#!/usr/bin/env bash
# Installs every Debian package rbso needs to build, test and benchmark. The single list.
# Idempotent: packages already present are left alone; apt-get update runs once per call.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libompl-dev ompl-demos
  # OMPL's CMake config needs these three, and libompl-dev does not pull them in.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libboost-graph-dev
  libfcl-dev libccd-dev libeigen3-dev
  # The geodesic planner's navigation mesh (CGAL's constrained Delaunay triangulation).
  libcgal-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # libFuzzer targets and sanitizers (clang's runtime).
  clang libclang-rt-14-dev
  sqlite3 python3
  # The Python package (python/): pybind11, Debian's python3 headers, and what it and its tests use;
  # pip, setuptools and wheel for `pip install --no-build-isolation .`.
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-pip python3-setuptools
  python3-wheel
  # The example notebook, executed by the tests.
  jupyter-nbconvert python3-ipykernel python3-matplotlib python3-nbformat
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: installed ${#missing[@]} packages"
