#!/usr/bin/env bash
# Parse benchmark: gdlinfo (parse + lower) on a polygon-heavy NPSGDL2 file of
# 2M triangles, side by side with cat, wc -l and assimp reading the same
# geometry as OBJ, interleaved round by round so that background load hits all
# alike; and gdlinfo's peak memory at two model sizes and on a padded text.
#
# Targets (exit 1 if one is missed; 2 on a set-up or run error):
#   - gdlinfo on the 2M-triangle polygon file: >= 100 MB/s (median wall time)
#   - memory follows the model, not the text: the same 2M-triangle model with
#     its text padded by comments and whitespace to ~3.9x the bytes peaks at
#     <= 1.10x the RSS of the compact file, and a 4x larger model takes
#     3x..5x the memory above the empty-model baseline.
# See bench/README.md.
set -euo pipefail
source "$(dirname "$0")/lib.sh"

usage() {
  cat <<EOF
Usage: bench/parse_bench.sh [--runs N] [--keep]
  --runs N   timed runs of each command, interleaved (default \$BENCH_RUNS or 5, at least 3)
  --keep     keep the generated files (printed at the end)
Environment: GDL_BUILD_DIR (default build/), BENCH_TMPDIR (default \$TMPDIR or /tmp).
Needs about 1 GB of temporary disk space; takes about a minute with 5 runs.
EOF
}
parse_common_args "$@"
ensure_system_tools  # assimp and /usr/bin/time
make_workdir
snapshot_binaries gdl_parser/gdlinfo tools/gdl_terrain_gen
bin="$work/bin"
cd "$work"

echo "== generating inputs in $work"
"$bin/gdl_terrain_gen" -t 2000000 --mesh polygons -o poly2m.gdl --obj terrain2m.obj
"$bin/gdl_terrain_gen" -t 2000000 --mesh tmesh -o tmesh2m.gdl
"$bin/gdl_terrain_gen" -t 500000 --mesh polygons -o poly05m.gdl
"$bin/gdl_terrain_gen" -c 1 --mesh polygons -o tiny.gdl
# The same model as poly2m.gdl with ~3.9x the text: before every polygon a
# block comment, a line comment and a line of blanks and tabs.
sed 's|^polygon 3$|/* padding padding padding padding padding padding padding padding padding padding padding padding padding */\n// a line comment, padding too: padding, padding, padding, padding, padding, padding, padding, padding\n \t \t          \t  \t      \t\npolygon 3|' \
  poly2m.gdl > pad2m.gdl
"$bin/gdlinfo" poly2m.gdl > poly2m.report
"$bin/gdlinfo" pad2m.gdl > pad2m.report
cmp -s poly2m.report pad2m.report || die "the padded file does not give the same model:
$(diff poly2m.report pad2m.report)"
grep -q '^triangles: *2000000$' poly2m.report || die "poly2m.gdl is not 2M triangles: $(cat poly2m.report)"
grep -q '^warnings: *0$' poly2m.report || die "poly2m.gdl has warnings: $(cat poly2m.report)"

size() { stat -c %s "$1"; }
mb() { calc "$(size "$1") / 1e6"; }   # decimal MB, as in MB/s

echo "== warming the page cache"
cat poly2m.gdl tmesh2m.gdl poly05m.gdl pad2m.gdl terrain2m.obj > /dev/null

echo "== $runs rounds"
for r in $(seq 1 "$runs"); do
  measure cat cat poly2m.gdl
  measure wc wc -l poly2m.gdl
  measure gdl_poly2m "$bin/gdlinfo" poly2m.gdl
  measure assimp_info assimp info terrain2m.obj
  measure gdl_tmesh2m "$bin/gdlinfo" tmesh2m.gdl
  measure assimp_raw assimp info terrain2m.obj -r
  measure gdl_pad2m "$bin/gdlinfo" pad2m.gdl
  measure gdl_poly05m "$bin/gdlinfo" poly05m.gdl
  measure gdl_tiny "$bin/gdlinfo" tiny.gdl
  echo "   round $r/$runs: gdlinfo $(tail -n1 res/gdl_poly2m | cut -d' ' -f1) s, assimp info $(tail -n1 res/assimp_info | cut -d' ' -f1) s  (load $(cut -d' ' -f1 /proc/loadavg))"
done

t_ref="$(median_wall gdl_poly2m)"
mbps_ref="$(calc "$(mb poly2m.gdl) / $t_ref")"

echo
machine_header
echo
echo "### Speed (median of $runs runs; 2,000,000 triangles)"
echo
echo "| command | input | MB | wall s | cpu s | MB/s | M triangles/s | peak RSS MiB | wall time ÷ gdlinfo's |"
echo "|---|---|---:|---:|---:|---:|---:|---:|---:|"
row() {  # name label input triangles
  local t m
  t="$(median_wall "$1")"; m="$(median_rss "$1")"
  printf '| %s | %s | %.1f | %.3f | %.2f | %.0f | %s | %.0f | %.3f |\n' "$2" "$3" "$(mb "$3")" "$t" "$(median_cpu "$1")" \
    "$(calc "$(mb "$3") / $t")" "$(if [ "$4" = - ]; then echo -; else calc "$4 / 1e6 / $t" | xargs printf '%.2f'; fi)" \
    "$(mib "$m")" "$(calc "$t / $t_ref")"
}
row gdl_poly2m "**gdlinfo**" poly2m.gdl 2000000
row gdl_tmesh2m "gdlinfo (tmesh strips)" tmesh2m.gdl 2000000
row cat "cat > /dev/null" poly2m.gdl -
row wc "wc -l" poly2m.gdl -
row assimp_info "assimp info (default post-processing)" terrain2m.obj 2000000
row assimp_raw "assimp info -r (raw import)" terrain2m.obj 2000000
echo
echo "### Memory of gdlinfo (median peak RSS of $runs runs)"
echo
rss_tiny="$(median_rss gdl_tiny)"
echo "| input | text MB | triangles | peak RSS MiB | RSS bytes / triangle | (RSS − empty-model RSS) bytes / triangle |"
echo "|---|---|---:|---:|---:|---:|"
mrow() {  # name label input triangles
  local m
  m="$(median_rss "$1")"
  printf '| %s | %.1f | %s | %.1f | %s | %s |\n' "$2" "$(mb "$3")" "$4" "$(mib "$m")" \
    "$(if [ "$4" -gt 100 ]; then calc "$m * 1024 / $4" | xargs printf '%.0f'; else echo -; fi)" \
    "$(if [ "$4" -gt 100 ]; then calc "($m - $rss_tiny) * 1024 / $4" | xargs printf '%.0f'; else echo -; fi)"
}
mrow gdl_tiny "2-triangle file (the empty-model baseline)" tiny.gdl 2
mrow gdl_poly05m "polygons, compact" poly05m.gdl 500000
mrow gdl_poly2m "polygons, compact" poly2m.gdl 2000000
mrow gdl_pad2m "polygons, padded with comments and blanks" pad2m.gdl 2000000
mrow gdl_tmesh2m "tmesh strips (a different model: shared strip vertices)" tmesh2m.gdl 2000000
echo
echo "Runs (wall s): gdlinfo polygons: $(all_walls gdl_poly2m); assimp info: $(all_walls assimp_info); cat: $(all_walls cat)"

echo
echo "### Targets"
fail=0
check() {  # ok? description
  if [ "$1" = 1 ]; then echo "PASS  $2"; else echo "FAIL  $2"; fail=1; fi
}
ge "$mbps_ref" 100 && ok=1 || ok=0
check "$ok" "gdlinfo parses and lowers polygon-heavy NPSGDL2 at $(printf '%.0f' "$mbps_ref") MB/s (target >= 100 MB/s)"
pad_ratio="$(calc "$(median_rss gdl_pad2m) / $(median_rss gdl_poly2m)")"
text_ratio="$(calc "$(size pad2m.gdl) / $(size poly2m.gdl)")"
ge 1.10 "$pad_ratio" && ok=1 || ok=0
check "$ok" "$(printf '%.1f' "$text_ratio")x the text, same model: $(printf '%.3f' "$pad_ratio")x the peak RSS (target <= 1.10x)"
scale="$(calc "($(median_rss gdl_poly2m) - $rss_tiny) / ($(median_rss gdl_poly05m) - $rss_tiny)")"
ge "$scale" 3 && ge 5 "$scale" && ok=1 || ok=0
check "$ok" "4x the triangles (0.5M -> 2M): $(printf '%.2f' "$scale")x the memory above the empty-model baseline (target 3x..5x)"
exit $fail
