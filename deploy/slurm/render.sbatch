#!/bin/bash
# Renders one RIB scene on a Slurm allocation with the NetReyes farm: the
# dispatcher runs on the batch host, one reyes-server per task (srun), each with
# its task's CPUs. The job's exit status is the dispatcher's.
#
#   sbatch --nodes=4 deploy/slurm/render.sbatch scene.rib out.exr
#
# Environment (optional):
#   REYES_BIN            directory of reyes-dispatch and reyes-server (default: PATH)
#   REYES_PORT           dispatcher port (default: 7700 + job id mod 1000, so jobs
#                        sharing a node do not collide)
#   REYES_DISPATCH_HOST  address the servers connect to (default: hostname -f)
#   REYES_MIN_SERVERS    servers to wait for before rendering (default: all tasks)
#   REYES_KEYS           CURVE key directory on every node, e.g. /etc/netreyes/keys
#                        (see the farm docs for the key layout); required unless
#                        REYES_INSECURE=1 (no encryption: a network you trust)
#   REYES_DISPATCH_ARGS  extra reyes-dispatch options, e.g. "--server-timeout 60"
#SBATCH --job-name=netreyes
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=1
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=netreyes-%j.log
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch [options] render.sbatch SCENE.rib OUTPUT.exr" >&2
  exit 2
fi
scene=$1
output=$2
: "${SLURM_JOB_ID:?render.sbatch runs under sbatch (or salloc)}"
: "${SLURM_NTASKS:?render.sbatch needs SLURM_NTASKS}"

bin=${REYES_BIN:+${REYES_BIN%/}/}
port=${REYES_PORT:-$((7700 + SLURM_JOB_ID % 1000))}
host=${REYES_DISPATCH_HOST:-$(hostname -f)}
min_servers=${REYES_MIN_SERVERS:-$SLURM_NTASKS}
stats=${output%.*}.stats.json

key_args=()
if [ -n "${REYES_KEYS:-}" ]; then
  key_args=(--curve-keys "$REYES_KEYS")
elif [ "${REYES_INSECURE:-}" = 1 ]; then
  key_args=(--insecure)
else
  echo "netreyes: set REYES_KEYS to a CURVE key directory (or REYES_INSECURE=1 on a trusted network)" >&2
  exit 2
fi
thread_args=()
if [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then thread_args=(--threads "$SLURM_CPUS_PER_TASK"); fi
read -r -a extra_args <<< "${REYES_DISPATCH_ARGS:-}"

echo "netreyes: $scene -> $output; dispatcher tcp://$host:$port, $SLURM_NTASKS server(s)"

"${bin}reyes-dispatch" "$scene" -o "$output" --listen "tcp://*:$port" --min-servers "$min_servers" \
  --stats "$stats" ${key_args[@]+"${key_args[@]}"} ${extra_args[@]+"${extra_args[@]}"} &
dispatch_pid=$!

# Servers stay up for any number of scenes, so they are stopped once the
# dispatcher is done. --kill-on-bad-exit=0: one node failing does not end the
# render; the dispatcher re-sends that server's buckets.
srun --ntasks="$SLURM_NTASKS" --kill-on-bad-exit=0 \
  "${bin}reyes-server" --connect "tcp://$host:$port" ${thread_args[@]+"${thread_args[@]}"} ${key_args[@]+"${key_args[@]}"} &
servers_pid=$!

stop() {
  kill -TERM "$dispatch_pid" "$servers_pid" 2>/dev/null || true
}
trap 'stop; wait; exit 143' TERM INT

# Whichever ends first: the dispatcher (done or failed), or every server (a
# bad binary, a wrong address), which would leave the dispatcher waiting.
wait -n || true
if kill -0 "$dispatch_pid" 2>/dev/null; then
  echo "netreyes: the servers ended before the render; stopping the dispatcher" >&2
  stop
  wait || true
  exit 1
fi
status=0
wait "$dispatch_pid" || status=$?
kill -TERM "$servers_pid" 2>/dev/null || true
wait "$servers_pid" 2>/dev/null || true
echo "netreyes: dispatcher exited with status $status; statistics in $stats"
exit "$status"
