#!/usr/bin/env bash
# A sweep killed half-way loses nothing it finished: --resume runs only what
# is missing, leaves the finished summaries as they are, and the table comes
# out as a sweep that was never interrupted.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"
small_spec spec.toml
sed -i 's/^duration = 1$/duration = 1\nspeed = [0.3, 0.6]/' spec.toml  # 16 runs

# The sweep in a session of its own, so one kill stops it and its runs.
setsid "$AQUASIM" sweep spec.toml -o part --jobs 1 -q &
sweep_pid=$!
CLEANUPS+=("kill -KILL -- -$sweep_pid 2>/dev/null")
for _ in $(seq 1 600); do
    n=$(find part/runs -name '*.json' ! -name '*.error.json' 2>/dev/null | wc -l) || true
    [ "$n" -ge 3 ] && break
    sleep 0.05
done
kill -KILL -- "-$sweep_pid"
wait "$sweep_pid" 2>/dev/null || true
finished=$(find part/runs -name '*.json' ! -name '*.error.json' | sort)
n=$(echo "$finished" | wc -l)
[ "$n" -ge 3 ] || fail "no run finished before the kill"
[ "$n" -lt 16 ] || fail "the sweep finished before it could be killed"
[ ! -e part/results.csv ] || fail "results.csv exists after the kill"
echo "killed with $n of 16 runs finished"
before=$(stat -c '%n %i %Y' $finished)

rc=0
"$AQUASIM" sweep spec.toml -o part -q || rc=$?
[ "$rc" = 1 ] || fail "a second sweep into the same directory without --resume: exit $rc, expected 1"

out=$("$AQUASIM" sweep spec.toml -o part --resume --jobs 2 2>&1) || fail "--resume failed: $out"
case "$out" in *"$n already complete"*) ;; *) fail "--resume did not count $n complete runs: $out" ;; esac
after=$(stat -c '%n %i %Y' $finished)
[ "$before" = "$after" ] || fail "--resume touched finished runs"
[ -z "$(find part/runs -name '*.part')" ] || fail "partial summaries left behind"
[ "$(column_of part/results.csv status | sort -u)" = ok ] || fail "not every run ok after --resume"

"$AQUASIM" sweep spec.toml -o full -q || fail "the uninterrupted sweep failed"
same_results full/results.csv part/results.csv
echo "PASS: --resume after a kill ran the $((16 - n)) missing runs and no others"
