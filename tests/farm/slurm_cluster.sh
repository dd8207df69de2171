# A single-node Slurm cluster on localhost for the farm test, everything in one directory:
# a generated munge key and its own munged, a generated slurm.conf with ports nobody else uses,
# slurmctld and slurmd in the foreground (-D) in the background. No cgroups (a container has
# none to give): processes are tracked by their parent ids, tasks are not confined.
# Source it, then: cluster_start DIR; ... ; cluster_stop (from an EXIT trap). cluster_stop also
# kills processes whose command line names $cluster_owned_dir (default DIR): renders of tasks
# that were cancelled but had not yet exited; set it to the directory the renders write into.

cluster_pids=()
cluster_dir=""
cluster_owned_dir=""

cluster_log() { echo "farm-test: $*" >&2; }

# Two TCP ports that are free now (the kernel's choice), for slurmctld and slurmd.
cluster_free_ports() {
    python3 -c 'import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in ss))'
}

cluster_start() {
    cluster_dir=$1
    local d=$cluster_dir host ports ctld_port slurmd_port
    if [ "$(id -u)" -ne 0 ]; then
        cluster_log "the single-node Slurm runs its daemons as root (SlurmUser, SlurmdUser): run as root (CI does)"
        return 1
    fi
    for tool in munged slurmctld slurmd sbatch squeue scancel scontrol; do
        if ! command -v "$tool" >/dev/null; then
            cluster_log "'$tool' is missing: the farm test needs Debian's slurm-wlm and munge (tools/install-deps installs them)"
            return 1
        fi
    done
    # munged refuses a socket directory that others cannot enter and a key others can read.
    mkdir -p "$d/munge" "$d/state" "$d/spool" "$d/log"
    chmod 755 "$d" "$d/munge"
    dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
    chmod 400 "$d/munge/munge.key"
    munged --socket="$d/munge/munge.socket" --key-file="$d/munge/munge.key" \
        --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" \
        --seed-file="$d/munge/munged.seed" || { cluster_log "munged did not start:"; cat "$d/log/munged.log" >&2; return 1; }
    cluster_pids+=("$(cat "$d/munge/munged.pid")")

    host=$(hostname -s)
    read -r ctld_port slurmd_port < <(cluster_free_ports)
    cat >"$d/slurm.conf" <<EOF
ClusterName=furgatherfarmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# cred_expire: how long a requeued job waits before it may start again (default 120 s).
AuthInfo=socket=$d/munge/munge.socket,cred_expire=10
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
# No cgroups: track processes by parentage, do not confine tasks, gather no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
# Quick turnaround for a test: schedule often, forget finished jobs after 5 minutes.
SchedulerParameters=sched_min_interval=100000
MinJobAge=300
KillWait=5
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=farmtest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    export SLURM_CONF=$d/slurm.conf
    slurmctld -D >"$d/log/slurmctld.out" 2>&1 &
    cluster_pids+=("$!")
    # The controller first: slurmd registers with it when it starts.
    local i
    for ((i = 0; i < 100; i++)); do
        scontrol ping 2>/dev/null | grep -q " is UP" && break
        sleep 0.2
    done
    if ! scontrol ping 2>/dev/null | grep -q " is UP"; then
        cluster_log "slurmctld did not answer within 20 s:"; tail -20 "$d/log/slurmctld.log" >&2; return 1
    fi
    slurmd -D -N "$host" >"$d/log/slurmd.out" 2>&1 &
    cluster_pids+=("$!")
    for ((i = 0; i < 150; i++)); do
        [ "$(sinfo --noheader --format=%t 2>/dev/null)" = idle ] && break
        sleep 0.2
    done
    if [ "$(sinfo --noheader --format=%t 2>/dev/null)" != idle ]; then
        cluster_log "the node did not come up idle within 30 s (sinfo: $(sinfo --noheader 2>&1)):"
        tail -20 "$d/log/slurmd.log" >&2; return 1
    fi
    cluster_log "Slurm up: controller on port $ctld_port, node $host with $(nproc) CPUs"
}

# Cancels what is left, stops the daemons (by the ids this script recorded) and kills any
# render the cancelled tasks left behind (only processes whose command line names our dir).
cluster_stop() {
    [ -n "$cluster_dir" ] || return 0
    local i pid
    if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
        timeout 10 scancel --full --user="$(id -un)" 2>/dev/null || true
        for ((i = 0; i < 50; i++)); do
            [ -z "$(timeout 5 squeue --noheader 2>/dev/null)" ] && break
            sleep 0.2
        done
    fi
    for ((i = ${#cluster_pids[@]} - 1; i >= 0; i--)); do
        kill "${cluster_pids[i]}" 2>/dev/null || true
    done
    for pid in "${cluster_pids[@]}"; do
        for ((i = 0; i < 50; i++)); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL "$pid" 2>/dev/null || true
    done
    for pid in $(grep -l -F -- "${cluster_owned_dir:-$cluster_dir}" /proc/[0-9]*/cmdline 2>/dev/null | cut -d/ -f3); do
        [ "$pid" != "$$" ] && kill -KILL "$pid" 2>/dev/null || true
    done
    cluster_pids=()
}
