#!/usr/bin/env bash
# Installs everything the project builds, tests and benchmarks with, from
# Debian's packages and the npm registry. Safe to run again: apt-get and npm
# skip what is already there. Needs root (or sudo) on Debian 12.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"

packages=(
  build-essential cmake ninja-build pkg-config git
  libboost-dev libeigen3-dev libfast-float-dev nlohmann-json3-dev libcli11-dev catch2
  libassimp-dev assimp-utils libembree-dev libfcl-dev
  libtomlplusplus-dev slurm-wlm munge parallel librsvg2-bin
  libopenscenegraph-dev openscenegraph
  libpng-dev zlib1g-dev
  xvfb xauth mesa-utils libgl1-mesa-dri f3d fonts-dejavu-core
  clang libclang-rt-14-dev clang-format ccache
  time libtinyobjloader-dev python3 python3-matplotlib
  pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-setuptools python3-venv
  liburdfdom-tools liburdfdom-dev libmujoco-dev libqhull-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from elsewhere (this image ships NodeSource's); take Debian's only if absent.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Khronos glTF validator, pinned in tools/validator/package.json.
if [ -f "$here/tools/validator/package.json" ] && [ ! -d "$here/tools/validator/node_modules/gltf-validator" ]; then
  echo "setup: installing gltf-validator (npm)"
  (cd "$here/tools/validator" && npm install --no-audit --no-fund --loglevel=error)
fi
# obj2gltf, the benchmarks' competitor, pinned in bench/package-lock.json
# (bench/run installs it too when it is missing).
if [ -f "$here/bench/package-lock.json" ] && [ ! -d "$here/bench/node_modules/obj2gltf" ]; then
  echo "setup: installing obj2gltf into bench/node_modules (npm ci)"
  (cd "$here/bench" && npm ci --no-audit --no-fund --loglevel=error)
fi
