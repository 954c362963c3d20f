#!/usr/bin/env bash
# A sweep followed by MuJoCo: physics and medium in the spec, and aquasim
# report's physics section, slip and normal force per world, medium and
# placement mode, a kinematic run beside them.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"
cat >spec.toml <<SPEC
name = "physics"
seed = 22
[options]
duration = 1.5
placement = ["1994", "improved"]
physics = ["off", "mujoco"]
medium = ["water"]
[[worlds]]
name = "slope"
terrain = ["$WORLDS/slope.gdl"]
SPEC
"$AQUASIM" sweep spec.toml -o out -q --jobs 2 || fail "the physics sweep failed"
[ "$(column_of out/results.csv physics | sort | uniq -c | tr -s ' ')" = " 2 mujoco
 2 off" ] || fail "not two runs each of physics off and mujoco: $(column_of out/results.csv physics)"
[ "$(column_of out/results.csv physics_medium | sort | tr '\n' ' ')" = "  water water " ] ||
    fail "physics_medium: $(column_of out/results.csv physics_medium | tr '\n' ' ')"
# Read whole before grep: grep -q stops at its first match, and with pipefail
# the reader's broken pipe would fail the test.
slips="$(column_of out/results.csv physics_foot_slip_cm_p95)"
grep -qE '^[0-9.]+$' <<<"$slips" || fail "no slip figures in results.csv: $slips"

"$AQUASIM" report out -o report.html || fail "the HTML report failed"
grep -q '<h2>Physics</h2>' report.html || fail "no physics section"
grep -q '<th>slip 1994</th><th>slip improved</th><th>force 1994</th><th>force improved</th>' \
    report.html || fail "no slip and force columns, 1994 and improved side by side"
grep -q '<tr><td>slope, water</td>' report.html || fail "no row for the slope in water"
[ "$(grep -c '<svg ' report.html)" = 10 ] ||
    fail "$(grep -c '<svg ' report.html) plots in report.html, expected 10 (8 and slip and load)"
echo "PASS: physics and medium swept, the report's physics section per world and mode"
