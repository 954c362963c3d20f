# A real one-node Slurm cluster (Debian's slurm-wlm 22.05 and munge) in a
# scratch directory, for the sweep tests: sourced, not run.
#   slurm_cluster_start DIR   -> 0 when sinfo shows the node idle; else 1 and
#                                 the reason in $SLURM_CLUSTER_WHY
#   slurm_cluster_stop        -> stops the daemons by their pid files
# Its own munge socket and key, its own ports and state: it does not touch a
# munged or Slurm the machine may already run. Needs root (slurmd runs the
# jobs as their users).

slurm_free_port() {
    python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'
}

slurm_cluster_start() {
    SLURM_CLUSTER_DIR="$1"
    SLURM_CLUSTER_WHY=""
    local d="$SLURM_CLUSTER_DIR" host
    host="$(hostname -s)"
    for tool in munged slurmctld slurmd sbatch sinfo squeue python3; do
        if ! command -v "$tool" >/dev/null 2>&1; then
            SLURM_CLUSTER_WHY="$tool is not installed (Debian: slurm-wlm munge)"
            return 1
        fi
    done
    if [ "$(id -u)" != 0 ]; then
        SLURM_CLUSTER_WHY="not root: slurmd must run as root to start jobs"
        return 1
    fi
    mkdir -p "$d/state" "$d/spool" "$d/log"
    chmod 700 "$d"
    dd if=/dev/urandom of="$d/munge.key" bs=1024 count=1 status=none
    chmod 600 "$d/munge.key"
    if ! munged --force --socket="$d/munge.sock" --key-file="$d/munge.key" \
            --pid-file="$d/munged.pid" --log-file="$d/log/munged.log" \
            --seed-file="$d/munge.seed" >"$d/log/munged.out" 2>&1; then
        SLURM_CLUSTER_WHY="munged did not start: $(tail -n 3 "$d/log/munged.out" "$d/log/munged.log" 2>/dev/null | tr '\n' ' ')"
        return 1
    fi
    local ctld_port slurmd_port cpus
    ctld_port="$(slurm_free_port)"
    slurmd_port="$(slurm_free_port)"
    cpus="$(nproc)"
    cat >"$d/slurm.conf" <<CONF
ClusterName=aquasimtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge.sock
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SchedulerType=sched/backfill
MinJobAge=300
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF="$d/slurm.conf"
    if ! slurmctld -i -f "$d/slurm.conf" >"$d/log/slurmctld.out" 2>&1; then
        SLURM_CLUSTER_WHY="slurmctld did not start: $(tail -n 3 "$d/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
        return 1
    fi
    if ! slurmd -f "$d/slurm.conf" -N "$host" >"$d/log/slurmd.out" 2>&1; then
        SLURM_CLUSTER_WHY="slurmd did not start: $(tail -n 3 "$d/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
        return 1
    fi
    local i state=""
    for i in $(seq 1 60); do
        state="$(sinfo -h -o %t 2>/dev/null | head -n 1)"
        case "$state" in idle*|mix*) return 0 ;; esac
        sleep 1
    done
    SLURM_CLUSTER_WHY="the node did not come up (sinfo: '${state}'); see $d/log"
    return 1
}

slurm_cluster_stop() {
    local d="${SLURM_CLUSTER_DIR:-}" f pid i
    [ -n "$d" ] || return 0
    for f in slurmd slurmctld munged; do
        [ -f "$d/$f.pid" ] || continue
        pid="$(cat "$d/$f.pid" 2>/dev/null)"
        [ -n "$pid" ] || continue
        kill "$pid" 2>/dev/null || continue
        for i in $(seq 1 50); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.1
        done
        kill -9 "$pid" 2>/dev/null || true
    done
}
