#!/usr/bin/env bash
# A run that fails is recorded with its error (aquasim's own diagnostic) and
# the sweep goes on with the others; the sweep exits 2.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"
# A world file that exists but does not parse: found at spec time, failing at run time.
printf 'setcolor 1 1 1\npolygon 4\n  0 0 0  1 0 0  setcolor\n' >broken.gdl
cat >spec.toml <<SPEC
seed = 5
[options]
duration = 1
gait = ["tripod", "wave"]
[[worlds]]
name = "good"
terrain = ["$WORLDS/slope.gdl"]
[[worlds]]
name = "broken"
terrain = ["broken.gdl"]
SPEC
rc=0
out=$("$AQUASIM" sweep spec.toml -o out --jobs 2 2>&1) || rc=$?
[ "$rc" = 2 ] || fail "exit $rc with failing runs, expected 2; said: $out"
case "$out" in *"failed: exit 2: "*"broken.gdl:3:"*) ;; *) fail "the failure was not reported: $out" ;; esac
[ "$(column_of out/results.csv status | tr '\n' ' ')" = "ok ok failed failed " ] ||
    fail "statuses: $(column_of out/results.csv status | tr '\n' ' ')"
column_of out/results.csv error | tail -n 2 | grep -q "broken.gdl:3:" ||
    fail "the error column does not name broken.gdl:3: $(column_of out/results.csv error)"
[ "$(find out/runs -name '*.error.json' | wc -l)" = 2 ] || fail "no error records in runs/"
[ "$(find out/runs -name '*.json' ! -name '*.error.json' | wc -l)" = 2 ] || fail "the good runs are missing"
grep -q '"exit_code": 2' out/runs/broken-*.error.json || fail "the error record has no exit code"
echo "PASS: 2 failing runs recorded with aquasim's diagnostic, the 2 others done"
