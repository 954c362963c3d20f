#!/usr/bin/env bash
# Installs what the project needs, builds it, and runs the main job on the
# bundled models: reports on every model (gdlinfo), converts each to glTF
# (out/*.glb) with the shared material and texture libraries preloaded, walks
# the Aquarobot 40 s over the bundled world with each foot placement
# (out/walk-*.csv, .json, .svg, and the walk as animated glTF out/walk.glb),
# sweeps the speed from Python over two worlds (out/speed_sweep.png, through
# the aquasim module in build/python), and, where a display can be had
# (Xvfb), renders the walk (out/walk.png).
# Safe to run again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash tools/setup-deps.sh
build="${GDL_BUILD_DIR:-build}"
source "$here/tools/ccache-env.sh"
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
aquasim="$build/aquasim/aquasim"
if [ -x "$aquasim" ]; then
  mkdir -p out
  for placement in 1994 improved; do
    echo "== aquasim: 40 s on the bundled world, $placement foot placement -> out/walk-$placement.*"
    record=()
    [ "$placement" = improved ] && record=(--record out/walk.glb --record-world)
    "$aquasim" --headless --duration 40 --placement "$placement" -q \
      --csv "out/walk-$placement.csv" --summary "out/walk-$placement.json" \
      --plot "out/walk-$placement.svg" "${record[@]}"
    python3 - "out/walk-$placement.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print("   distance %.1f cm in %.1f s, %d touchdowns, %d IK failures, stop: %s" % (
    s["distance_cm"], s["duration_s"], s["touchdowns"], s["ik_failures"], s["stop_reason"] or "-"))
print("   p95 penetration %.3f cm, gap %.4f cm, orientation error %.2f deg" % (
    s["penetration_cm"]["p95"], s["gap_cm"]["p95"], s["orientation_error_deg"]["p95"]))
PY
  done
  # The same simulation from Python (python/, docs/python.md): a speed sweep
  # over the bundled world and the slope, plotted.
  if ls "$build"/python/aquasim*.so >/dev/null 2>&1; then
    echo "== python: import aquasim; speed sweep over two worlds -> out/speed_sweep.png"
    PYTHONPATH="$build/python" /usr/bin/python3 examples/speed_sweep/speed_sweep.py -o out/speed_sweep.png |
      tail -n 1
  fi
  if command -v xvfb-run >/dev/null 2>&1; then
    echo "== aquasim --screenshot: the walk after 8 s -> out/walk.png"
    xvfb-run -a -s "-screen 0 1280x720x24" "$aquasim" --screenshot out/walk.png --duration 8 -q ||
      echo "   (no screenshot: no OpenGL display could be opened)"
  fi
fi
