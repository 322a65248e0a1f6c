#!/bin/bash
# Installs the Debian 12 packages vamir needs (only those missing), then configures and builds
# vamir in ./build. Run as root on a fresh machine; later runs only rebuild.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config
  libtbb-dev libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libopenmesh-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  libpng-dev zlib1g-dev libfreetype-dev fonts-dejavu-core
  python3 python3-vtk9 python3-numpy
  python3-dev pybind11-dev python3-pybind11 python3-pytest python3-meshio python3-matplotlib
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
