#!/usr/bin/env bash
# viewer_bench.sh: the viewer's two speed claims, measured side by side at
# 1280x720 under Mesa's llvmpipe on one Xvfb started here:
#   1. frames per second of the robot standing on the bundled world
#      (gdlview --frames: the first frame apart, then N frames in the window);
#   2. time to the first frame of a 2-million-triangle terrain (tmesh):
#      gdlview T.gdl against osgviewer T.obj, the same geometry, both run with
#      OSG_RUN_FRAME_COUNT=1 (draw one frame, exit), in interleaved rounds.
#
#   bash bench/viewer_bench.sh [--quick] [--json FILE] [--runs N] [--keep]
#
# --quick: a 200,000-triangle terrain, 100 frames, 1 run (the walk: 5), seconds not minutes.
# Prints a table; with --json writes the bench/run object of
# /work/coord/BENCH_JSON.md. Exit 0 even when a target is missed.
set -euo pipefail
source "$(dirname "$0")/lib.sh"

quick=0 json="" runs="${BENCH_RUNS:-3}"
usage() { sed -n '2,14p' "$0" | sed 's/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; shift ;;
    --json) json="$2"; shift 2 ;;
    --json=*) json="${1#--json=}"; shift ;;
    --runs) runs="$2"; shift 2 ;;
    --keep) keep=1; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "unknown argument '$1'" >&2; usage >&2; exit 1 ;;
  esac
done
triangles=2000000 frames=300 walks=1
if [ $quick = 1 ]; then triangles=200000 frames=100 runs=1 walks=5; fi
for t in Xvfb osgviewer python3; do command -v "$t" >/dev/null || die "$t not found (bash tools/setup-deps.sh)"; done
ensure_system_tools

make_workdir
snapshot_binaries viewer/gdlview tools/gdl_terrain_gen aquasim/aquasim
# The plugin-free gdlview and OSG's own osgviewer; one X server for both.
exec 3< <(exec Xvfb -displayfd 1 -screen 0 1280x720x24 -nolisten tcp 2>/dev/null)
xvfb_pid=$!
read -r -t 30 display <&3 || die "Xvfb did not start"
export DISPLAY=":$display"
trap 'kill "$xvfb_pid" 2>/dev/null || true; [ $keep = 1 ] || rm -rf "$work"' EXIT

echo "bench: terrain of $triangles triangles"
"$work/bin/gdl_terrain_gen" -t "$triangles" --mesh tmesh -o "$work/t.gdl" --obj "$work/t.obj" >/dev/null
L=(--library "$repo/models/aquarobot/materials.gdl" --library "$repo/models/aquarobot/textures.gdl")

for ((r = 1; r <= runs; r++)); do
  echo "bench: round $r of $runs"
  OSG_RUN_FRAME_COUNT=1 measure gdlview_first "$work/bin/gdlview" -q "$work/t.gdl" --size 1280x720
  OSG_RUN_FRAME_COUNT=1 measure osgviewer_first osgviewer "$work/t.obj" --window 0 0 1280 720
  "$work/bin/gdlview" "${L[@]}" "$repo/models/terrain/world.gdl" "$repo/models/aquarobot/aquarobot.assembly" \
      --frames "$frames" --size 1280x720 > "$work/fps.out"
  sed -n 's/.*: \([0-9.]*\) frames\/s/\1/p' "$work/fps.out" >> "$work/res/fps"
  sed -n 's/.*, \([0-9.]*\) ms a frame.*/\1/p' "$work/fps.out" >> "$work/res/frame_cpu_ms"
  # The walk in aquasim's window: the follow camera close behind the robot.
  # A quick run's one round walks five times: one short walk on this
  # shared host lands anywhere in a 1.5x range, the median of five less so.
  for ((w = 1; w <= walks; w++)); do
    (cd "$repo" && "$work/bin/aquasim" -q --frames "$frames" --size 1280x720) > "$work/walk.out"
    sed -n 's/.*: \([0-9.]*\) frames\/s/\1/p' "$work/walk.out" >> "$work/res/walk_fps"
    sed -n 's/.*, \([0-9.]*\) ms a frame.*/\1/p' "$work/walk.out" >> "$work/res/walk_cpu_ms"
  done
done
fps="$(sort -g "$work/res/fps" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')"
g_wall="$(median_wall gdlview_first)" o_wall="$(median_wall osgviewer_first)"
g_cpu="$(median_cpu gdlview_first)" o_cpu="$(median_cpu osgviewer_first)"
vs_osg="$(ratio "$o_wall" "$g_wall" "$WALL_RES")"

machine_header
printf '%-52s %12s %10s %10s\n' "measure" "median" "cpu s" "peak MiB"
cpu_ms="$(sort -g "$work/res/frame_cpu_ms" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')"
printf '%-52s %9.1f f/s %7.2f ms cpu a frame (all threads)\n' "robot on the bundled world, 1280x720, $frames frames" "$fps" "$cpu_ms"
walk_fps="$(sort -g "$work/res/walk_fps" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')"
walk_ms="$(sort -g "$work/res/walk_cpu_ms" | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }')"
printf '%-52s %9.1f f/s %7.2f ms cpu a frame (all threads)\n' "the walk in aquasim's window, 1280x720" "$walk_fps" "$walk_ms"
printf '%-52s %10.2f s %10.2f %10.0f\n' "gdlview t.gdl, to first frame ($triangles tris)" "$g_wall" "$g_cpu" "$(mib "$(median_rss gdlview_first)")"
printf '%-52s %10.2f s %10.2f %10.0f\n' "osgviewer t.obj, to first frame ($triangles tris)" "$o_wall" "$o_cpu" "$(mib "$(median_rss osgviewer_first)")"
printf '%-52s %10sx\n' "gdlview faster than osgviewer (wall)" "$vs_osg"

if [ -n "$json" ]; then
  python3 - "$json" "$work/res" "$fps" "$triangles" "$frames" "$(cut -d' ' -f1-3 /proc/loadavg)" "$bench_dir" "$WALL_RES" <<'PY'
import json, sys
out, res, fps, tris, frames, load = sys.argv[1], sys.argv[2], float(sys.argv[3]), int(sys.argv[4]), sys.argv[5], sys.argv[6]
sys.path.insert(0, sys.argv[7])
from benchkit.measure import NOT_MEASURABLE, ratio
def rows(name):
    return [list(map(float, l.split())) for l in open(f"{res}/{name}")]
def median(v):
    v = sorted(v); n = len(v)
    return v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2
fps_runs = [float(l) for l in open(f"{res}/fps") if l.strip()]
cpu_ms = [float(l) for l in open(f"{res}/frame_cpu_ms") if l.strip()]
walk = [float(l) for l in open(f"{res}/walk_fps") if l.strip()]
walk_ms = [float(l) for l in open(f"{res}/walk_cpu_ms") if l.strip()]
g, o = rows("gdlview_first"), rows("osgviewer_first")
gw, ow = median([r[0] for r in g]), median([r[0] for r in o])
vs_osg = ratio(ow, gw, float(sys.argv[8]))
doc = {
  "benchmark": "viewer",
  "machine_note": f"1280x720, Mesa llvmpipe on Xvfb; load average at end {load}",
  "results": [
    {"label": f"robot on the bundled world, gdlview, {frames} frames", "value": fps, "unit": "frames/s",
     "runs": fps_runs, "cpu_ms_per_frame": cpu_ms},
    {"label": "the walk in aquasim's window (follow camera), 1280x720", "value": median(walk), "unit": "frames/s",
     "runs": walk, "cpu_ms_per_frame": walk_ms},
    {"label": f"gdlview t.gdl to first frame, {tris} triangles", "value": gw, "unit": "s",
     "wall_s": [r[0] for r in g], "cpu_s": [r[2] for r in g], "peak_rss_mb": median([r[1] for r in g]) / 1024},
    {"label": f"osgviewer t.obj to first frame, {tris} triangles", "value": ow, "unit": "s",
     "wall_s": [r[0] for r in o], "cpu_s": [r[2] for r in o], "peak_rss_mb": median([r[1] for r in o]) / 1024},
  ],
  "targets": [
    {"name": "robot on the bundled world at 1280x720 (gdlview)", "value": fps, "target": ">= 60", "pass": fps >= 60},
    {"name": "the walk on the bundled world at 1280x720 (aquasim)", "value": median(walk), "target": ">= 60",
     "pass": median(walk) >= 60},
    {"name": f"time to first frame, osgviewer OBJ / gdlview GDL ({tris} triangles)", "value": vs_osg,
     "target": ">= 1", "pass": vs_osg is not None and vs_osg >= 1},
  ],
}
if vs_osg is None:
    doc["targets"][-1]["status"] = NOT_MEASURABLE
json.dump(doc, open(out, "w"), indent=2)
PY
  echo "bench: wrote $json"
fi
