#!/usr/bin/env bash
# Installs what the project needs, builds everything and runs the whole test
# suite (CTest). Safe to run again: set-up skips what is installed, the build
# is incremental. Usage: tools/test.sh [extra ctest arguments]
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash tools/setup-deps.sh
build="${GDL_BUILD_DIR:-build}"
source "$here/tools/ccache-env.sh"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"
cd "$build"
ctest --output-on-failure -j "$(nproc)" "$@"
