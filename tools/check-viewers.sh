#!/usr/bin/env bash
# Opens the converter's output in three real viewers and checks what they see.
#
#   tools/check-viewers.sh [--out DIR] [--skip-blender] [--skip-three] [--skip-f3d] [--no-install]
#
# 1. Converts the bundled models with build/converters/gdl2gltf (not rebuilt
#    here): the Aquarobot assembly to .glb, the test floor to .gltf (+ .bin +
#    PNGs) and to .obj (+ .mtl + PNGs). What each file holds (nodes, meshes,
#    triangles, materials, images, node tree) is read from the file itself by
#    tools/viewer-checks/expected_counts.py; for the test floor the triangle
#    count must also equal what build/gdl_parser/gdlinfo counts in the source.
# 2. Blender (headless) imports each file: tools/viewer-checks/blender_import.py.
# 3. three.js's GLTFLoader, in Node, loads each glTF file:
#    tools/viewer-checks/three_load.mjs (three pinned in package.json/-lock).
# 4. f3d renders each file to a PNG under Xvfb; the PNG must exist, f3d must
#    print no ERROR, and the image must not be nearly uniform
#    (tools/viewer-checks/png_stats.py). For glTF, f3d's polygon and line
#    counts (from --verbose) must match the file too.
# 5. Recorded walks (docs/recording.md): a simulated 20 s walk, `aquasim
#    --headless --duration 20 --record walk_sim.glb --record-world --csv`
#    (when build/aquasim/aquasim is built), its pose expected from its CSV
#    log; and a synthetic 20 s walk at 30 samples a second
#    (tools/viewer-checks/synthetic_walk.py) through gdl2gltf --animate, once
#    with a key at every sample and once reduced (0.1 degree, 0.05 cm) with
#    the test world in the file, its pose expected from the posture file. Each must
#    be validator-clean; Blender (blender_animation.py) must import actions
#    spanning the walk and show leg1.hip and the body at 12.5 s as the
#    posture file or log has them; three.js's AnimationMixer
#    (three_animation.mjs) the same; Blender renders four frames of the first
#    walk (blender_frames.py, for docs/recording.md) and f3d each walk's first
#    frame.
# Exits non-zero if any step fails; prints a table of the counts at the end.
# Outputs (models, screenshots, logs) stay in DIR (default out/viewers/).
#
# This is an optional check, not part of tools/test.sh or CI. It needs Debian
# packages that tools/setup-deps.sh does not install on purpose: blender and
# python3-numpy (Blender and its libraries are a large download, hundreds of
# MB); it installs them with apt-get when absent, unless --no-install. three
# comes from the npm registry (npm ci in tools/viewer-checks). It keeps to
# about one CPU core: one thing at a time, niced, Mesa's llvmpipe and Blender
# limited to one thread.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
checks="$here/tools/viewer-checks"
build="${GDL_BUILD_DIR:-$here/build}"
out="$here/out/viewers"
do_blender=1 do_three=1 do_f3d=1 install=1
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --skip-blender) do_blender=0; shift ;;
    --skip-three) do_three=0; shift ;;
    --skip-f3d) do_f3d=0; shift ;;
    --no-install) install=0; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "check-viewers: unknown option $1" >&2; exit 1 ;;
  esac
done
export LP_NUM_THREADS=1 OMP_NUM_THREADS=1   # llvmpipe, and anything OpenMP
NICE="nice -n 10"
failures=()
fail() { echo "check-viewers: FAIL: $*"; failures+=("$*"); }

# --- tools -----------------------------------------------------------------
need=()
have_pkg() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
if [ $do_blender = 1 ]; then
  for p in blender python3-numpy; do have_pkg "$p" || need+=("$p"); done
fi
if [ $do_f3d = 1 ]; then
  for p in f3d xvfb xauth libgl1-mesa-dri; do have_pkg "$p" || need+=("$p"); done
fi
if [ ${#need[@]} -gt 0 ]; then
  if [ $install = 0 ]; then
    echo "check-viewers: missing Debian packages: ${need[*]} (run without --no-install, or skip that viewer)" >&2
    exit 1
  fi
  case " ${need[*]} " in *" blender "*)
    echo "check-viewers: installing Blender for this optional check: a large download (Blender and its libraries, hundreds of MB); tools/setup-deps.sh does not install it" ;;
  esac
  SUDO=""; [ "$(id -u)" = 0 ] || SUDO=sudo
  echo "check-viewers: apt-get install ${need[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
if [ $do_three = 1 ] && [ ! -f "$checks/node_modules/three/package.json" ]; then
  if [ $install = 0 ]; then echo "check-viewers: three is not installed in $checks (npm ci)" >&2; exit 1; fi
  echo "check-viewers: npm ci in tools/viewer-checks (three, pinned)"
  (cd "$checks" && npm ci --no-audit --no-fund --loglevel=error)
fi
for t in "$build/converters/gdl2gltf" "$build/gdl_parser/gdlinfo"; do
  [ -x "$t" ] || { echo "check-viewers: $t is not built (cmake --build build)" >&2; exit 1; }
done

# --- 1. convert --------------------------------------------------------------
rm -rf "$out"; mkdir -p "$out"
cd "$here"
libs=(--library models/aquarobot/materials.gdl --library models/aquarobot/textures.gdl)
echo "== converting into $out"
$NICE "$build/converters/gdl2gltf" models/aquarobot/aquarobot.assembly -o "$out/aquarobot.glb"
$NICE "$build/converters/gdl2gltf" "${libs[@]}" models/terrain/test_floor.gdl -o "$out/test_floor.gltf"
$NICE "$build/converters/gdl2gltf" "${libs[@]}" models/terrain/test_floor.gdl -o "$out/test_floor.obj"
floor_tris="$($NICE "$build/gdl_parser/gdlinfo" --json "${libs[@]}" models/terrain/test_floor.gdl \
  | python3 -c 'import json,sys; print(json.load(sys.stdin)["triangles"])')"
echo "gdlinfo: test_floor.gdl has $floor_tris triangles"
files=(aquarobot.glb test_floor.gltf test_floor.obj)
for f in "${files[@]}"; do
  extra=(); [ "$f" = aquarobot.glb ] || extra=(--triangles "$floor_tris")
  if ! python3 "$checks/expected_counts.py" "$out/$f" "${extra[@]}" > "$out/$f.expected.json"; then
    fail "$f: the converter's file disagrees with gdlinfo"
  fi
done

# run_viewer TOOL FILE SHOWN COMMAND...: runs COMMAND (niced) on one converted
# file with its output in $out/FILE.TOOL.log, shows the log's lines that match
# the grep -E pattern SHOWN (its RESULT line aside), keeps that RESULT line's
# JSON as $out/FILE.TOOL.json, and fails on a non-zero exit.
run_viewer() {
  local tool="$1" f="$2" shown="$3" rc=0
  shift 3
  echo "-- $tool: $f"
  $NICE "$@" > "$out/$f.$tool.log" 2>&1 || rc=$?
  grep -v '^RESULT ' "$out/$f.$tool.log" | grep -E "$shown" || true
  grep '^RESULT ' "$out/$f.$tool.log" | sed 's/^RESULT //' > "$out/$f.$tool.json" || true
  [ $rc = 0 ] || fail "$f: $tool (exit $rc, log $out/$f.$tool.log)"
}

# --- 2. Blender --------------------------------------------------------------
blender_version=""
if [ $do_blender = 1 ]; then
  blender_version="$(blender --version 2>/dev/null | sed -n 1p)"
  echo "== $blender_version"
  for f in "${files[@]}"; do
    run_viewer blender "$f" '^(blender:|Error)' \
      blender -b --factory-startup -t 1 --python-exit-code 3 \
      --python "$checks/blender_import.py" -- "$out/$f" "$out/$f.expected.json"
  done
fi

# --- 3. three.js -------------------------------------------------------------
three_version=""
if [ $do_three = 1 ]; then
  three_version="$(node -p "require('$checks/node_modules/three/package.json').version")"
  echo "== three.js $three_version (GLTFLoader in Node $(node --version))"
  for f in "${files[@]}"; do
    case "$f" in *.obj) continue ;; esac
    run_viewer three "$f" '^' node "$checks/three_load.mjs" "$out/$f" "$out/$f.expected.json"
  done
fi

# --- 4. f3d ------------------------------------------------------------------
f3d_version=""
if [ $do_f3d = 1 ]; then
  f3d_version="$(f3d --version 2>/dev/null | sed -n 1p)"
  echo "== $f3d_version"
  for f in "${files[@]}"; do
    shot="$out/${f%.*}_${f##*.}.png"
    echo "-- f3d: $f -> $shot"
    rc=0
    # 35 degrees above the horizon: the floor is flat in y = 0 and f3d's default
    # camera, level along -Z, would see it edge on.
    $NICE xvfb-run -a -s "-screen 0 960x540x24" f3d --verbose --camera-elevation-angle=35 \
      --output="$shot" --resolution=960,540 "$out/$f" > "$out/$f.f3d.log" 2>&1 || rc=$?
    polys="$(awk '/Number of polygons:/{p+=$4; n++} END{print n ? p : ""}' "$out/$f.f3d.log")"
    lines="$(awk '/Number of lines:/{p+=$4; n++} END{print n ? p : ""}' "$out/$f.f3d.log")"
    stats=""
    if [ $rc != 0 ]; then
      fail "$f: f3d exited $rc (log $out/$f.f3d.log)"
    elif grep -q 'ERROR' "$out/$f.f3d.log"; then
      grep -A1 'ERROR' "$out/$f.f3d.log" | sed 's/\x1b\[[0-9;]*m//g'
      fail "$f: f3d reported errors (log $out/$f.f3d.log)"
    elif [ ! -s "$shot" ]; then
      fail "$f: f3d wrote no screenshot"
    elif ! stats="$($NICE python3 "$checks/png_stats.py" "$shot")"; then
      echo "$stats"; fail "$f: the f3d screenshot is nearly uniform"
    fi
    echo "f3d: polygons=${polys:--} lines=${lines:--} $stats"
    python3 - "$out/$f.f3d.json" "${polys:-}" "${lines:-}" "$stats" <<'EOF'
import json, sys
path, polys, lines, stats = sys.argv[1:]
d = {"polygons": int(polys) if polys else None, "lines": int(lines) if lines else None}
d.update(dict(kv.split("=") for kv in stats.split()))
json.dump(d, open(path, "w"))
EOF
    if [ -n "$polys" ]; then
      want="$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["triangles"], d["lines"])' "$out/$f.expected.json")"
      [ "$polys $lines" = "$want" ] || fail "$f: f3d has $polys polygons and $lines lines, the file $want"
    fi
  done
fi

# --- 5. a recorded walk --------------------------------------------------------
echo "== recorded walk"
walk="$out/walk.json"
$NICE python3 "$checks/synthetic_walk.py" 20 30 > "$walk"
walks=(walk.glb walk_world.glb)
$NICE "$build/converters/gdl2gltf" models/aquarobot/aquarobot.assembly --animate "$walk" -o "$out/walk.glb"
$NICE "$build/converters/gdl2gltf" models/aquarobot/aquarobot.assembly --animate "$walk" \
  --angle-tolerance 0.1 --position-tolerance 0.05 "${libs[@]}" --world models/terrain/world.gdl \
  -o "$out/walk_world.glb"
# Tolerances of the playback checks: float rounding (and the CSV's four
# decimals) for the full walks; the reduction's own for the reduced one, plus
# the same rounding.
declare -A tol=([walk.glb]="0.01 0.01" [walk_world.glb]="0.11 0.06" [walk_sim.glb]="0.01 0.01")
declare -A pose=([walk.glb]="$out/walk.pose.json" [walk_world.glb]="$out/walk.pose.json")
$NICE python3 "$checks/expected_pose.py" "$walk" 12.5 leg1.hip > "$out/walk.pose.json"
if [ -x "$build/aquasim/aquasim" ]; then
  $NICE "$build/aquasim/aquasim" --headless --duration 20 -q --csv "$out/walk_sim.csv" \
    --record "$out/walk_sim.glb" --record-world || fail "aquasim --record failed"
  $NICE python3 "$checks/expected_pose.py" "$out/walk_sim.csv" 12.5 leg1.hip > "$out/walk_sim.pose.json"
  walks=(walk_sim.glb "${walks[@]}")
  pose[walk_sim.glb]="$out/walk_sim.pose.json"
else
  echo "check-viewers: $build/aquasim/aquasim is not built: no simulated walk, the synthetic ones only"
fi
if [ -d "$here/tools/validator/node_modules/gltf-validator" ]; then
  node "$here/tools/validator/validate.mjs" "${walks[@]/#/$out/}" \
    || fail "recorded walks: the validator reported messages"
else
  fail "recorded walks: the validator is not installed (tools/setup-deps.sh)"
fi
for f in "${walks[@]}"; do
  if [ $do_blender = 1 ]; then
    run_viewer blender-walk "$f" '^blender:' \
      blender -b --factory-startup -t 1 --python-exit-code 3 \
      --python "$checks/blender_animation.py" -- "$out/$f" "${pose[$f]}" ${tol[$f]}
  fi
  if [ $do_three = 1 ]; then
    run_viewer three-walk "$f" '^three:' node "$checks/three_animation.mjs" "$out/$f" "${pose[$f]}" ${tol[$f]}
  fi
done
if [ $do_blender = 1 ]; then
  # Frames of the walk for docs/recording.md, rendered by Blender (Workbench).
  framed="${walks[0]}"
  echo "-- blender: frames of $framed -> $out/${framed%.glb}_frame_N.png"
  $NICE xvfb-run -a -s "-screen 0 960x540x24" blender -b --factory-startup -t 1 --python-exit-code 3 \
    --python "$checks/blender_frames.py" -- "$out/$framed" "$out/${framed%.glb}_frame" 5 5.4 5.8 6.2 \
    > "$out/$framed.frames.log" 2>&1 || fail "$framed: Blender could not render its frames (log $out/$framed.frames.log)"
fi
if [ $do_f3d = 1 ]; then
  # f3d 1.3 has no option for the animation's time: it renders the first frame.
  cam=(--camera-position=330,330,780 --camera-focal-point=40,80,0 --resolution=960,540)
  for f in "${walks[@]}"; do
    shot="$out/${f%.glb}_f3d.png" rc=0
    echo "-- f3d: $f -> $shot"
    $NICE xvfb-run -a -s "-screen 0 960x540x24" f3d --verbose "${cam[@]}" --output="$shot" \
      "$out/$f" > "$out/$f.f3d.log" 2>&1 || rc=$?
    if [ $rc != 0 ]; then fail "$f: f3d exited $rc (log $out/$f.f3d.log)"
    elif grep -q 'ERROR' "$out/$f.f3d.log"; then fail "$f: f3d reported errors (log $out/$f.f3d.log)"
    elif [ ! -s "$shot" ]; then fail "$f: f3d wrote no screenshot"
    elif ! stats="$($NICE python3 "$checks/png_stats.py" "$shot")"; then
      echo "$stats"; fail "$f: the f3d screenshot is nearly uniform"
    else echo "f3d: $stats"
    fi
  done
fi

# --- summary -------------------------------------------------------------------
echo
echo "== counts (file: what the converter wrote; then what each viewer built)"
python3 - "$out" "${files[@]}" <<'EOF'
import json, os, sys
out, files = sys.argv[1], sys.argv[2:]
def load(f, kind):
    p = os.path.join(out, f"{f}.{kind}.json")
    try:
        return json.load(open(p)) if os.path.getsize(p) else None
    except OSError:
        return None
print("| file | viewer | objects/nodes | meshes | triangles | lines | materials | images |")
print("|---|---|---|---|---|---|---|---|")
for f in files:
    e = load(f, "expected")
    if e is None:
        continue
    if e["kind"] == "gltf":
        print(f"| {f} | converter (file) | {e['nodes']} nodes | {e['meshes']} ({e['primitives']} primitives) "
              f"| {e['triangles']} | {e['lines']} | {e['materials']} | {e['images']} |")
    else:
        print(f"| {f} | converter (file) | {e['objects']} objects | - | {e['triangles']} | {e['lines']} "
              f"| {e['materials']} | {e['images']} |")
    b = load(f, "blender")
    if b:
        print(f"| | Blender | {b['objects']} objects | {b['meshes']} | {b['triangles']} | {b['loose_edges']} loose edges "
              f"| {b['materials']} | {b['images']} |")
    t = load(f, "three")
    if t:
        print(f"| | three.js | {t['nodes']} nodes | {t['meshes']} meshes + {t['line_objects']} line objects "
              f"| {t['triangles']} | {t['lines']} | {t['materials']} | {t['textures']} textures ({t['images_decoded']} decoded) |")
    s = load(f, "f3d")
    if s:
        tri = s["polygons"] if s["polygons"] is not None else "-"
        lin = s["lines"] if s["lines"] is not None else "-"
        shot = f"screenshot: {s.get('colours', '?')} colours, {float(s.get('coverage', 0)):.1%} covered"
        print(f"| | f3d | {shot} | - | {tri} | {lin} | - | - |")
EOF
python3 - "$out" "${walks[@]}" <<'EOF'
import json, os, sys
out, files = sys.argv[1], sys.argv[2:]
def load(f, kind):
    p = os.path.join(out, f"{f}.{kind}.json")
    return json.load(open(p)) if os.path.exists(p) and os.path.getsize(p) else None
print()
print("| recorded walk | viewer | length | leg1.hip at 12.5 s: error | body at 12.5 s: error |")
print("|---|---|---|---|---|")
for f in files:
    b, t = load(f, "blender-walk"), load(f, "three-walk")
    if b:
        print(f"| {f} | Blender | {b['actions']} actions, frames {b['frame_range'][0]:g}-{b['frame_range'][1]:g} at {b['fps']:g} fps "
              f"| {b['joint_error_deg']:.4f} deg | {b['body_error_cm']:.4f} cm |")
    if t:
        print(f"| {f} | three.js | clip '{t['clip']}' {t['duration']:g} s, {t['tracks']} tracks "
              f"| {t['joint_error_deg']:.4f} deg | {t['body_error_cm']:.4f} cm |")
EOF
echo
if [ ${#failures[@]} -gt 0 ]; then
  echo "check-viewers: ${#failures[@]} failed:"
  printf '  %s\n' "${failures[@]}"
  exit 1
fi
echo "check-viewers: all passed (${blender_version:-Blender skipped}; three ${three_version:-skipped}; ${f3d_version:-f3d skipped})"
