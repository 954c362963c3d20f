# Shared by the sweep tests (sourced): the aquasim under test, a scratch
# directory removed at exit, a small spec over the generated worlds, and the
# comparison of two results.csv apart from their timings.
set -euo pipefail

AQUASIM="$(realpath "${1:?usage: $0 PATH/TO/aquasim}")"
ROOT="$(pwd)"  # CTest runs these from the source tree's root
WORLDS="$ROOT/experiments/sweeps/worlds"
SCRATCH="$(mktemp -d "${TMPDIR:-/tmp}/aquasim-sweep-test.XXXXXX")"
CLEANUPS=()
on_exit() {
    local c
    for c in "${CLEANUPS[@]+"${CLEANUPS[@]}"}"; do eval "$c" || true; done
    rm -rf "$SCRATCH"
}
trap on_exit EXIT

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# 2 worlds x 2 gaits x 2 placement modes = 8 runs of 1 s.
small_spec() {
    cat >"$1" <<SPEC
name = "small"
seed = 42
[options]
duration = 1
gait = ["tripod", "wave"]
placement = ["1994", "improved"]
[[worlds]]
name = "slope"
terrain = ["$WORLDS/slope.gdl"]
[[worlds]]
name = "water"
terrain = ["$WORLDS/flat_bottom.gdl"]
water = ["$WORLDS/water_surface.gdl"]
SPEC
}

# Two results.csv with the same header and rows, apart from the columns that
# time the run (frames_per_second, anything per second of wall time).
same_results() {
    python3 - "$1" "$2" <<'PY'
import csv, sys
def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    timing = {i for i, c in enumerate(header) if c.endswith("per_second") or "wall" in c}
    return header, [[v for i, v in enumerate(r) if i not in timing] for r in rows[1:]]
(ha, a), (hb, b) = load(sys.argv[1]), load(sys.argv[2])
if ha != hb:
    sys.exit("headers differ:\n  %s\n  %s" % (ha, hb))
if len(a) != len(b):
    sys.exit("%d rows against %d" % (len(a), len(b)))
for ra, rb in zip(a, b):
    if ra != rb:
        sys.exit("rows differ:\n  %s\n  %s" % (ra, rb))
if not a:
    sys.exit("no rows")
print("same %d rows (%d columns) apart from timings" % (len(a), len(ha)))
PY
}

# The value of `column` in every row of a results.csv, one a line.
column_of() {
    python3 - "$1" "$2" <<'PY'
import csv, sys
with open(sys.argv[1], newline="") as f:
    for row in csv.DictReader(f):
        print(row[sys.argv[2]])
PY
}
