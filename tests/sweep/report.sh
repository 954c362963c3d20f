#!/usr/bin/env bash
# aquasim report draws a sweep's results.csv: HTML with its plots inline, or
# Markdown with SVG files beside it; every SVG well-formed; 1994 and improved
# side by side; failed runs listed; a directory without results is exit 2.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"
small_spec spec.toml
printf 'polygon 3\n  0 0 0  1 0 0\n' >broken.gdl
printf '[[worlds]]\nname = "broken"\nterrain = ["%s/broken.gdl"]\n' "$SCRATCH" >>spec.toml
rc=0
"$AQUASIM" sweep spec.toml -o out -q || rc=$?
[ "$rc" = 2 ] || fail "the sweep with a broken world: exit $rc, expected 2"

"$AQUASIM" report out -o report.html || fail "the HTML report failed"
[ "$(grep -c '<svg ' report.html)" = 8 ] || fail "$(grep -c '<svg ' report.html) plots in report.html, expected 8"
grep -q '<th>terrain 1994</th><th>terrain improved</th>' report.html || fail "no collision columns side by side"
grep -q '<th>pen. 1994</th><th>pen. improved</th>' report.html || fail "no 1994/improved columns side by side"
grep -q '<tr><td>slope</td>' report.html || fail "no row for the slope world"
grep -q 'broken.gdl:1:' report.html || fail "the failed runs' error is not listed"

mkdir md
"$AQUASIM" report out -o md/report.md || fail "the Markdown report failed"
for plot in penetration gap orientation distance ik collisions self_collisions fps; do
    [ -f "md/report-$plot.svg" ] || fail "no md/report-$plot.svg"
    grep -q "](report-$plot.svg)" md/report.md || fail "report.md does not show report-$plot.svg"
done
python3 - md/*.svg <<'PY' || fail "an SVG is not well-formed"
import sys, xml.etree.ElementTree as ET
for path in sys.argv[1:]:
    root = ET.parse(path).getroot()
    assert root.tag.endswith("svg"), path
    assert len(root.findall(".//{http://www.w3.org/2000/svg}circle")) > 0, path + " has no dots"
PY
if command -v rsvg-convert >/dev/null; then
    rsvg-convert -o pen.png md/report-penetration.svg || fail "rsvg-convert cannot draw the plot"
fi

rc=0
"$AQUASIM" report "$SCRATCH" -o none.html 2>err.txt || rc=$?
[ "$rc" = 2 ] || fail "a directory without results.csv: exit $rc, expected 2"
[ ! -e none.html ] || fail "a report was written without results"
rc=0
"$AQUASIM" report out -o report.txt 2>/dev/null || rc=$?
[ "$rc" = 1 ] || fail "-o report.txt: exit $rc, expected 1"
echo "PASS: HTML and Markdown reports with 6 plots, modes side by side, the failed runs listed"
