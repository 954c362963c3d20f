#!/usr/bin/env bash
# Conversion benchmark: a 2,000,000-triangle terrain converted to .glb by
# gdl2gltf (from NPSGDL2: the polygons form and the tmesh form), by
# `assimp export` and by obj2gltf (both from the same geometry as OBJ), run
# interleaved round by round so that background load hits all alike. Two
# variants: positions only (gdl2gltf computes face normals; the OBJ has none)
# and with per-vertex normals in both inputs (gdl_terrain_gen -n).
#
# Targets, for each form and variant (exit 1 if one is missed; 2 on a set-up or
# run error):
#   - assimp export's wall time / gdl2gltf's >= 4
#   - gdl2gltf's peak RSS / assimp export's <= 0.5
#   - obj2gltf's wall time / gdl2gltf's >= 8 ("by far more" than the 4x over
#     assimp: read here as at least twice that bar)
# See bench/README.md.
set -euo pipefail
source "$(dirname "$0")/lib.sh"

variants="plain,normals"
usage() {
  cat <<EOF
Usage: bench/convert_bench.sh [--runs N] [--keep] [--variants plain,normals]
  --runs N      timed runs of each command, interleaved (default \$BENCH_RUNS or 5, at least 3)
  --keep        keep the generated files (printed at the end)
  --variants    plain (positions only) and/or normals (per-vertex normals); default both
Environment: GDL_BUILD_DIR (default build/), BENCH_TMPDIR (default \$TMPDIR or /tmp).
Needs about 1.5 GB of temporary disk space; takes about 4 minutes with 5 runs.
obj2gltf is installed into bench/node_modules from bench/package-lock.json.
EOF
}
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --variants) variants="$2"; shift 2 ;;
    --variants=*) variants="${1#--variants=}"; shift ;;
    *) args+=("$1"); shift ;;
  esac
done
parse_common_args ${args[@]+"${args[@]}"}
IFS=, read -r -a variant_list <<< "$variants"
for v in "${variant_list[@]}"; do
  case "$v" in plain|normals) ;; *) die "unknown variant '$v' (plain, normals)" ;; esac
done

ensure_system_tools node npm
pinned="$(sed -n 's/.*"obj2gltf": *"\([^"]*\)".*/\1/p' "$bench_dir/package.json")"
installed="$(sed -n 's/^ *"version": *"\([^"]*\)".*/\1/p' "$bench_dir/node_modules/obj2gltf/package.json" 2>/dev/null | head -1)"
if [ "$installed" != "$pinned" ] || [ ! -x "$bench_dir/node_modules/.bin/obj2gltf" ]; then
  echo "bench: installing obj2gltf $pinned into bench/node_modules (npm ci)"
  (cd "$bench_dir" && npm ci --no-audit --no-fund --loglevel=error) || die "npm ci in bench/ failed"
fi
obj2gltf="$bench_dir/node_modules/.bin/obj2gltf"

make_workdir
snapshot_binaries converters/gdl2gltf tools/gdl_terrain_gen
bin="$work/bin"
cd "$work"

size() { stat -c %s "$1"; }
mb() { calc "$(size "$1") / 1e6"; }

echo "== generating inputs in $work"
for v in "${variant_list[@]}"; do
  flag=(); [ "$v" = normals ] && flag=(-n)
  "$bin/gdl_terrain_gen" -t 2000000 --mesh polygons "${flag[@]}" -o "poly_$v.gdl" --obj "terrain_$v.obj"
  "$bin/gdl_terrain_gen" -t 2000000 --mesh tmesh "${flag[@]}" -o "tmesh_$v.gdl"
done
cat ./*.gdl ./*.obj > /dev/null   # page cache

# run NAME OUTPUT CMD...: one timed run; records the output's size, removes it
run() {
  local name="$1" out="$2"; shift 2
  rm -f "$out"
  measure "$name" "$@"
  [ -s "$out" ] || die "'$*' wrote no $out"
  size "$out" > "res/$name.outsize"
  rm -f "$out"
}

echo "== $runs rounds"
for r in $(seq 1 "$runs"); do
  line=""
  for v in "${variant_list[@]}"; do
    run "gdl_poly_$v" out.glb "$bin/gdl2gltf" -q "poly_$v.gdl" -o out.glb
    run "assimp_$v" out.glb assimp export "terrain_$v.obj" out.glb -fglb2
    run "gdl_tmesh_$v" out.glb "$bin/gdl2gltf" -q "tmesh_$v.gdl" -o out.glb
    run "obj2gltf_$v" out.glb "$obj2gltf" -i "terrain_$v.obj" -o out.glb
    line+=" $v: gdl2gltf $(tail -n1 "res/gdl_poly_$v" | cut -d' ' -f1) s, assimp $(tail -n1 "res/assimp_$v" | cut -d' ' -f1) s;"
  done
  echo "   round $r/$runs:$line (load $(cut -d' ' -f1 /proc/loadavg))"
done

echo
machine_header
echo
echo "### Conversion to .glb, 2,000,000 triangles (median of $runs runs)"
echo
echo "| variant | converter | input | input MB | wall s | cpu s | peak RSS MiB | output MB | assimp's wall ÷ this | assimp's cpu ÷ this | this RSS ÷ assimp's |"
echo "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
row() {  # variant name label input
  local t c m ta ca ma
  t="$(median_wall "$2")"; c="$(median_cpu "$2")"; m="$(median_rss "$2")"
  ta="$(median_wall "assimp_$1")"; ca="$(median_cpu "assimp_$1")"; ma="$(median_rss "assimp_$1")"
  printf '| %s | %s | %s | %.1f | %.2f | %.2f | %.0f | %.1f | %.2f | %.2f | %.2f |\n' "$1" "$3" "$4" "$(mb "$4")" "$t" "$c" "$(mib "$m")" \
    "$(calc "$(cat "res/$2.outsize") / 1e6")" "$(calc "$ta / $t")" "$(calc "$ca / $c")" "$(calc "$m / $ma")"
}
for v in "${variant_list[@]}"; do
  row "$v" "gdl_poly_$v" "**gdl2gltf** (polygons)" "poly_$v.gdl"
  row "$v" "gdl_tmesh_$v" "**gdl2gltf** (tmesh)" "tmesh_$v.gdl"
  row "$v" "assimp_$v" "assimp export -fglb2" "terrain_$v.obj"
  row "$v" "obj2gltf_$v" "obj2gltf $pinned" "terrain_$v.obj"
done
echo
for v in "${variant_list[@]}"; do
  echo "Runs (wall s), $v: gdl2gltf polygons $(all_walls "gdl_poly_$v"); tmesh $(all_walls "gdl_tmesh_$v"); assimp $(all_walls "assimp_$v"); obj2gltf $(all_walls "obj2gltf_$v")"
done

echo
echo "### Targets"
fail=0
check() {  # ok? description
  if [ "$1" = 1 ]; then echo "PASS  $2"; else echo "FAIL  $2"; fail=1; fi
}
for v in "${variant_list[@]}"; do
  for form in poly tmesh; do
    g="gdl_${form}_$v"
    label="$v, $( [ $form = poly ] && echo polygons || echo tmesh )"
    sp="$(calc "$(median_wall "assimp_$v") / $(median_wall "$g")")"
    ge "$sp" 4 && ok=1 || ok=0
    check "$ok" "$label: $(printf '%.2f' "$sp")x faster than assimp export (target >= 4x)"
    mem="$(calc "$(median_rss "$g") / $(median_rss "assimp_$v")")"
    ge 0.5 "$mem" && ok=1 || ok=0
    check "$ok" "$label: $(printf '%.2f' "$mem")x assimp export's peak memory (target <= 0.5x)"
    so="$(calc "$(median_wall "obj2gltf_$v") / $(median_wall "$g")")"
    ge "$so" 8 && ok=1 || ok=0
    check "$ok" "$label: $(printf '%.2f' "$so")x faster than obj2gltf (target >= 8x)"
  done
done
exit $fail
