#!/bin/bash
# A one-node Slurm cluster on this machine, from Debian's packages (slurm-wlm,
# munge): munged, slurmctld and slurmd with the machine's CPUs, all state in
# one directory. For trying render.sbatch without a cluster, and for the
# test suite (tests/integration/slurm_test.py). Run as root.
#
#   deploy/slurm/local-cluster.sh start [DIR]   # prints: export SLURM_CONF=DIR/slurm.conf
#   deploy/slurm/local-cluster.sh stop [DIR]
#
# DIR defaults to /tmp/netreyes-slurm. The daemons use ports 16817 and 16818
# (not Slurm's defaults, so a real cluster's daemons on this machine are left
# alone) and munge's socket in DIR. Exit status 0 once the node is idle and
# takes jobs; otherwise 1, with the daemons' log lines.
set -euo pipefail

action=${1:-}
dir=${2:-/tmp/netreyes-slurm}
conf=$dir/slurm.conf
node=$(hostname -s)
socket=$dir/munge/munge.socket

daemon_pid() { if [ -f "$1" ]; then cat "$1" 2>/dev/null || true; fi; }

stop() {
  for pidfile in "$dir/slurmd.pid" "$dir/slurmctld.pid" "$dir/munge/munged.pid"; do
    pid=$(daemon_pid "$pidfile")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$pidfile"
  done
}

fail() {
  echo "local-cluster: $*" >&2
  for log in "$dir/munge/munged.log" "$dir/slurmctld.log" "$dir/slurmd.log"; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 15 "$log" >&2; }
  done
  stop
  exit 1
}

start() {
  [ "$(id -u)" -eq 0 ] || { echo "local-cluster: run as root (munged and slurmd need it)" >&2; exit 1; }
  for tool in munged slurmctld slurmd sinfo; do
    command -v "$tool" >/dev/null || { echo "local-cluster: $tool not found (bash deploy/install-deps.sh)" >&2; exit 1; }
  done
  stop
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  runuser -u munge -- test -x "$dir" || { echo "local-cluster: $dir must be reachable by the munge user" >&2; exit 1; }
  chown munge: "$dir/munge"
  chmod 0755 "$dir/munge"  # munged wants its socket's directory searchable by all
  # munge's key: the package's, or one made here for this cluster alone.
  key=/etc/munge/munge.key
  if [ ! -s "$key" ]; then
    key=$dir/munge/munge.key
    dd if=/dev/urandom of="$key" bs=1024 count=1 status=none
    chown munge: "$key"
    chmod 0400 "$key"
  fi
  runuser -u munge -- munged --socket="$socket" --key-file="$key" --pid-file="$dir/munge/munged.pid" \
    --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    || fail "munged did not start"

  cat > "$conf" <<EOF
ClusterName=netreyes-local
SlurmctldHost=$node
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=render Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$conf
  slurmctld -f "$conf" || fail "slurmctld did not start"
  slurmd -f "$conf" || fail "slurmd did not start"
  for _ in $(seq 100); do
    state=$(sinfo -h -N -o %t 2>/dev/null | head -n 1 || true)
    if [ "$state" = idle ]; then
      echo "export SLURM_CONF=$conf"
      return 0
    fi
    sleep 0.2
  done
  fail "the node did not become idle (state: ${state:-unknown})"
}

case $action in
  start) start ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop [DIR]" >&2; exit 2 ;;
esac
