#!/usr/bin/env bash
# --emit-jobs writes one command line per run; GNU parallel runs them, and
# --collect gives the same results.csv as the sweep run locally.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (Debian: parallel)"; exit 77; }
small_spec spec.toml
"$AQUASIM" sweep spec.toml -o local -q || fail "the local sweep failed"

"$AQUASIM" sweep spec.toml -o par --emit-jobs jobs.txt -q || fail "--emit-jobs failed"
[ "$(wc -l <jobs.txt)" = 8 ] || fail "$(wc -l <jobs.txt) command lines for 8 runs"
[ -z "$(ls par/runs)" ] || fail "--emit-jobs ran something"
[ ! -e par/results.csv ] || fail "--emit-jobs wrote results.csv"
first_id=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["runs"][0]["id"])' par/plan.json)
head -n 1 jobs.txt | grep -q "^$AQUASIM sweep --task $first_id -o $SCRATCH/par\$" || fail "unexpected line: $(head -n 1 jobs.txt)"

parallel --will-cite --jobs 2 --halt never <jobs.txt || fail "parallel reported failed jobs"
"$AQUASIM" sweep --collect -o par -q || fail "--collect failed"
same_results local/results.csv par/results.csv
echo "PASS: the job list through GNU parallel gives the local sweep's table"
