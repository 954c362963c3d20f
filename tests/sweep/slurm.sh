#!/usr/bin/env bash
# --slurm submits the sweep to a real one-node Slurm cluster started here
# (slurmctld, slurmd, munge in a scratch directory); its results.csv matches
# the same sweep run locally, apart from timings. Skipped (exit 77) where the
# cluster cannot start. A second argument sweeps that spec instead of the
# small one (experiments/sweeps/example.toml: the 60 runs of the issue's done-when).
SPEC_ARG="${2:+$(realpath "$2")}"
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/slurm_cluster.sh"
cd "$SCRATCH"
CLEANUPS+=("slurm_cluster_stop")
if ! slurm_cluster_start "$SCRATCH/cluster"; then
    echo "SKIP: no local Slurm cluster: $SLURM_CLUSTER_WHY"
    exit 77
fi
echo "cluster up: $(sinfo -h -o '%P %a %D %t %N')"
if [ -n "$SPEC_ARG" ]; then cp "$SPEC_ARG" spec.toml; sed -i "s|\"worlds/|\"$WORLDS/|" spec.toml; else small_spec spec.toml; fi
"$AQUASIM" sweep spec.toml -o local -q || fail "the local sweep failed"

jobs=$("$AQUASIM" sweep spec.toml -o slurm --slurm) || fail "--slurm failed"
echo "submitted: $jobs"
for _ in $(seq 1 600); do
    [ -z "$(squeue -h -j "${jobs// /,}" 2>/dev/null)" ] && break
    sleep 1
done
[ -z "$(squeue -h -j "${jobs// /,}" 2>/dev/null)" ] || fail "the jobs did not finish in 600 s: $(squeue)"
[ -f slurm/results.csv ] || fail "no results.csv; collection job said: $(cat slurm/slurm/collect-*.out 2>&1)"
runs=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["runs"]))' slurm/plan.json)
[ "$(ls slurm/slurm/task-*.out | wc -l)" = "$runs" ] || fail "not $runs array tasks"
same_results local/results.csv slurm/results.csv
"$AQUASIM" report slurm -o slurm/report.html || fail "the report of the Slurm sweep failed"
echo "PASS: the sweep through Slurm gives the local sweep's table"
