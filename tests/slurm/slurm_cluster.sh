# A single-node Slurm cluster in a temporary directory, for the tests (sourced by bash).
#
#   source tests/slurm/slurm_cluster.sh
#   slurm_start DIR || exit 77     # munged + slurmctld + slurmd on 127.0.0.1, own ports
#   ... sbatch / squeue / scancel with SLURM_CONF exported ...
#   slurm_stop                     # always (trap): stops the daemons this file started
#
# Everything lives in DIR: a fresh munge key and socket, slurm.conf, state and spool
# directories, logs. The node has the machine's CPUs (at most 2 used), accounting is off,
# processes are tracked by process group (no cgroups needed). Needs root (slurmd starts the
# tasks, munged signs the credentials). slurm_start prints why it could not start and
# returns 1; every wait has a time limit.

slurm_log() { echo "slurm-test: $*" >&2; }

# A TCP port nobody listens on, from a range above the usual ones.
slurm_free_port() {
  local p
  for _ in $(seq 50); do
    p=$(( 20000 + RANDOM % 20000 ))
    if ! (exec 3<>/dev/tcp/127.0.0.1/$p) 2>/dev/null; then echo "$p"; return 0; fi
  done
  return 1
}

# Waits up to $1 seconds for the command "$2 ..." to succeed.
slurm_wait_for() {
  local limit=$1; shift
  local end=$(( SECONDS + limit ))
  while (( SECONDS < end )); do
    "$@" >/dev/null 2>&1 && return 0
    sleep 0.5
  done
  return 1
}

slurm_start() {
  SLURM_TEST_DIR=$1
  local d=$SLURM_TEST_DIR
  if [ "$(id -u)" -ne 0 ]; then slurm_log "needs root to start slurmd and munged"; return 1; fi
  for tool in munged slurmctld slurmd sbatch squeue scancel scontrol; do
    if ! command -v "$tool" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$tool" ]; then
      slurm_log "'$tool' is not installed (Debian packages slurmctld slurmd slurm-client munge)"
      return 1
    fi
  done
  export PATH="$PATH:/usr/sbin"
  mkdir -p "$d/state" "$d/spool" "$d/munge"
  chmod 700 "$d/munge"
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$d/munge/munge.key"
  if ! munged --force --key-file="$d/munge/munge.key" --socket="$d/munge/munge.socket" \
       --pid-file="$d/munge/munged.pid" --log-file="$d/munge/munged.log" \
       --seed-file="$d/munge/munged.seed" 2>"$d/munge/start.err"; then
    slurm_log "munged did not start: $(tail -n 3 "$d/munge/start.err" "$d/munge/munged.log" 2>/dev/null)"
    return 1
  fi
  local ctld_port slurmd_port host cpus
  ctld_port=$(slurm_free_port) && slurmd_port=$(slurm_free_port) || { slurm_log "no free port"; return 1; }
  host=$(hostname -s)
  cpus=$(nproc); (( cpus > 2 )) && cpus=2
  cat >"$d/slurm.conf" <<CONF
ClusterName=hzdhliptest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
SlurmdTimeout=60
InactiveLimit=0
KillWait=5
NodeName=hzdtest NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=hzdtest Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$d/slurm.conf"
  if ! slurmctld -f "$SLURM_CONF" 2>"$d/slurmctld.err"; then
    slurm_log "slurmctld did not start: $(tail -n 5 "$d/slurmctld.err" "$d/slurmctld.log" 2>/dev/null)"
    return 1
  fi
  # Niced, as its tasks (which inherit it) share the machine with other work.
  if ! nice -n 10 slurmd -f "$SLURM_CONF" -N hzdtest 2>"$d/slurmd.err"; then
    slurm_log "slurmd did not start: $(tail -n 5 "$d/slurmd.err" "$d/slurmd.log" 2>/dev/null)"
    return 1
  fi
  if ! slurm_wait_for 30 bash -c 'sinfo -h -N -o %t | grep -Eq "^(idle|mix|alloc)"'; then
    slurm_log "the node did not come up within 30 s: $(sinfo -N 2>&1 | tail -n 2); $(tail -n 5 "$d/slurmctld.log" "$d/slurmd.log")"
    return 1
  fi
  slurm_log "cluster up in $d (slurmctld port $ctld_port, slurmd port $slurmd_port, $cpus CPUs)"
  return 0
}

# Cancels this cluster's jobs (so that no task outlives the test), then stops the daemons
# started by slurm_start (by their pid files), waiting at most 10 s for each.
slurm_stop() {
  local d=${SLURM_TEST_DIR:-}
  [ -n "$d" ] || return 0
  if [ -s "$d/slurmctld.pid" ] && [ -n "$(timeout 10 squeue -h -o %i 2>/dev/null)" ]; then
    timeout 10 scancel --partition=test 2>/dev/null || true
    slurm_wait_for 15 bash -c '[ -z "$(squeue -h -o %i 2>/dev/null)" ]' || true
  fi
  local pidfile pid
  for pidfile in "$d/slurmd.pid" "$d/slurmctld.pid" "$d/munge/munged.pid"; do
    [ -s "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || continue
    slurm_wait_for 10 bash -c "! kill -0 $pid" || kill -9 "$pid" 2>/dev/null
  done
  return 0
}
