# A one-node Slurm cluster in a temporary directory, for the cluster tests: sourced, it starts
# munged, slurmctld and slurmd (as root: the daemons need it) with everything under $cluster,
# exports SLURM_CONF for sbatch and squeue, and stops what it started on exit. Callers skip
# (exit 77) when `cluster_usable` is false.
cluster_usable() {
  [ "$(id -u)" -eq 0 ] && command -v munged > /dev/null && command -v slurmctld > /dev/null &&
    command -v slurmd > /dev/null && command -v sbatch > /dev/null
}

cluster_stop() {
  [ -n "${cluster:-}" ] || return 0  # (not started)
  local pidfile
  for pidfile in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2> /dev/null
  done
  sleep 0.5
  for pidfile in "$cluster/slurmd.pid" "$cluster/slurmctld.pid" "$cluster/munged.pid"; do
    [ -s "$pidfile" ] && kill -KILL "$(cat "$pidfile")" 2> /dev/null
  done
  return 0
}

# cluster_start DIR : the daemons up and the node idle, or 1 with their logs on stderr.
cluster_start() {
  cluster=$1
  mkdir -p "$cluster/state" "$cluster/spool"
  chmod 700 "$cluster"
  head -c 1024 /dev/urandom > "$cluster/munge.key"
  chmod 400 "$cluster/munge.key"
  munged --force --socket="$cluster/munge.socket" --key-file="$cluster/munge.key" \
    --pid-file="$cluster/munged.pid" --log-file="$cluster/munged.log" --seed-file="$cluster/munged.seed" ||
    { cat "$cluster/munged.log" >&2; return 1; }
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc --all)  # (not nproc: it answers OMP_NUM_THREADS when that is set, as the callers set it)
  # Ports above 1024 and away from Slurm's defaults, so that a real cluster on the machine is
  # not disturbed; no cgroups (linuxproc tracking, no task plugin), no accounting.
  local base=$((20000 + $$ % 20000))
  cat > "$cluster/slurm.conf" << CONF
ClusterName=kintest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$cluster/munge.socket
StateSaveLocation=$cluster/state
SlurmdSpoolDir=$cluster/spool
SlurmctldPidFile=$cluster/slurmctld.pid
SlurmdPidFile=$cluster/slurmd.pid
SlurmctldLogFile=$cluster/slurmctld.log
SlurmdLogFile=$cluster/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=1,sched_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# An epilog, even one that does nothing, makes slurmd report the end of each job's epilog, and
# that report starts the next pending job at once; without one, a freed CPU waits for the next
# periodic scheduling pass (a second: six 0.1 s array tasks and an afterok job on two CPUs took
# 3-4 s without, 1.5 s with; the cluster example on the quick profile's flows 18.0 s -> see
# bench/README.md).
Epilog=/bin/true
MpiDefault=none
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=kin Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$cluster/slurm.conf
  slurmctld -i || { cat "$cluster/slurmctld.log" >&2; return 1; }
  slurmd || { cat "$cluster/slurmd.log" >&2; return 1; }
  local _
  for _ in $(seq 100); do
    sinfo -h -o '%t' 2> /dev/null | grep -qx 'idle' && return 0
    sleep 0.2
  done
  echo "the Slurm node did not come up: $(sinfo 2>&1)" >&2
  tail -5 "$cluster/slurmctld.log" "$cluster/slurmd.log" >&2
  return 1
}

# cluster_wait JOBID... : waits until the jobs have left the queue; 0 when all COMPLETED.
cluster_wait() {
  local job state _
  # Every 0.2 s, for 6 min at most. (bench/cluster.sh times the jobs by this wait; a squeue
  # costs 7 ms of CPU here besides slurmctld's and munged's share, so polling more often slows
  # the jobs it waits for on the same two CPUs.)
  for _ in $(seq 1800); do
    [ -z "$(squeue -h -j "$(IFS=,; echo "$*")" 2> /dev/null)" ] && break
    sleep 0.2
  done
  for job in "$@"; do
    state=$(scontrol show job "$job" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | sort -u)
    [ "$state" = "JobState=COMPLETED" ] || { echo "job $job: $state" >&2; return 1; }
  done
}
