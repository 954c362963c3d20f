#!/usr/bin/env bash
# Installs what the project needs, builds it, and runs the main job on the
# bundled models: reports on every model (gdlinfo) and converts each to glTF
# (out/*.glb), with the shared material and texture libraries preloaded.
# Safe to run again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash tools/setup-deps.sh
build="${GDL_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$(nproc)"

libs=()
for lib in models/aquarobot/materials.gdl models/aquarobot/textures.gdl; do
  [ -f "$lib" ] && libs+=(--library "$lib")
done
mapfile -t models < <(find models -name '*.gdl' ! -name materials.gdl ! -name textures.gdl | sort)
mapfile -t assemblies < <(find models -name '*.assembly' | sort)
echo "== gdlinfo on ${#models[@]} models"
for m in "${models[@]}"; do
  echo "-- $m"
  "$build/gdl_parser/gdlinfo" "${libs[@]}" "$m"
done
for a in "${assemblies[@]}"; do
  echo "-- $a (assembled, rest posture)"
  "$build/gdl_parser/gdlinfo" "$a"
done
if [ -x "$build/converters/gdl2gltf" ]; then
  echo "== gdl2gltf: models/ -> out/"
  "$build/converters/gdl2gltf" "${libs[@]}" models -o out/ --format glb
fi
