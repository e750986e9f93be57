#!/usr/bin/env bash
# Installs what is missing (Debian 12, as root), then configures and builds granlab.
# Idempotent: a second run only rebuilds what changed.
#   BUILD_DIR (default build), GRANLAB_CMAKE_ARGS (extra configure arguments),
#   GRANLAB_SKIP_BUILD (set: install the packages and stop), GRANLAB_NO_PARAVIEW (set: skip
#   ParaView and its test).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}

packages=(build-essential cmake pkg-config libeigen3-dev libceres-dev libnlopt-cxx-dev
  libnlopt-dev libgsl-dev libsuitesparse-dev libhdf5-dev libtomlplusplus-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcairo2-dev libssl-dev fonts-dejavu-core python3 hdf5-tools
  pybind11-dev python3-dev python3-numpy python3-scipy libhwy-dev openmpi-bin libopenmpi-dev
  universal-ctags)
# ParaView (about 600 MB) opens the frames in a test and renders the docs' picture; a user
# without it sets GRANLAB_NO_PARAVIEW=1, and the ParaView test is then not registered.
[ -z "${GRANLAB_NO_PARAVIEW:-}" ] && packages+=(paraview python3-paraview xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

[ -n "${GRANLAB_SKIP_BUILD:-}" ] && exit 0  # the packages only
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release ${GRANLAB_CMAKE_ARGS:-} >&2
fi
cmake --build "$build" -j"$(nproc)" >&2
