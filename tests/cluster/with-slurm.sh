#!/usr/bin/env bash
# Runs a command while a one-node Slurm of our own runs on this machine:
# munged, slurmctld and slurmd, with their key, socket, configuration,
# state, spool, pid and log files all in DIR and ports of their own
# (shared/cluster/SLURM-LOCAL.md). SLURM_CONF points COMMAND at it.
#
#   tests/cluster/with-slurm.sh DIR -- COMMAND...
#
# Needs root (slurmd). The daemons stop when COMMAND ends, however it ends.
# Exit 77, with a line starting "SKIPPED:" on stderr, when they cannot start.
set -euo pipefail
[ $# -ge 3 ] && [ "$2" = -- ] || { echo "usage: with-slurm.sh DIR -- COMMAND..." >&2; exit 2; }
dir=$(cd "$1" && pwd)
shift 2
skip() { echo "SKIPPED: $*" >&2; exit 77; }
[ "$(id -u)" = 0 ] || skip "a one-node Slurm needs root (slurmd)"
for tool in munged mungekey munge slurmctld slurmd sbatch sinfo scancel; do
  command -v "$tool" > /dev/null || skip "no $tool (Debian packages slurm-wlm and munge)"
done

pids=()
stop() {
  local pid
  scancel --full --quiet --user "$(id -un)" 2> /dev/null || true
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2> /dev/null || true; done
}
trap stop EXIT

mkdir -m 0700 "$dir/munge" "$dir/state" "$dir/spool"
mungekey --create --keyfile "$dir/munge/munge.key"
# --force: munged wants every user able to reach its socket; this one is for
# our own daemons, as root, only.
munged --foreground --force --key-file "$dir/munge/munge.key" --socket "$dir/munge/socket" \
  --pid-file "$dir/munge/munged.pid" --log-file "$dir/munge/munged.log" --seed-file "$dir/munge/munged.seed" \
  2> "$dir/munge/munged.err" &
pids+=($!)
munge_works() {
  munge --socket "$dir/munge/socket" --no-input 2> /dev/null |
    unmunge --socket "$dir/munge/socket" --metadata "$dir/munge/check" --output "$dir/munge/check" 2> /dev/null
}
for _ in $(seq 1 50); do
  munge_works && break
  kill -0 "${pids[0]}" 2> /dev/null || skip "munged did not start: $(tail -n 1 "$dir/munge/munged.err")"
  sleep 0.2
done
munge_works || skip "munged does not answer: $(tail -n 1 "$dir/munge/munged.err")"

. "$(dirname "$0")/free-port.sh"
host=$(hostname -s)
ctld_port=$(free_port)
node_port=$(free_port)
[ "$node_port" != "$ctld_port" ] || node_port=$((ctld_port + 1))
cat > "$dir/slurm.conf" <<EOF
ClusterName=sweeptest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmUser=root
SlurmdUser=root
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=sweeptest Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$dir/slurm.conf
slurmctld -D 2> "$dir/slurmctld.err" &
pids+=($!)
slurmd -D 2> "$dir/slurmd.err" &
pids+=($!)
# Ready when the node is idle (20 s at most).
for _ in $(seq 1 100); do
  [ "$(sinfo --noheader --format %T 2> /dev/null)" = idle ] && { "$@"; exit; }
  for pid in "${pids[@]}"; do
    kill -0 "$pid" 2> /dev/null ||
      skip "a Slurm daemon did not start: $(tail -q -n 1 "$dir"/slurm*.err "$dir"/slurm*.log 2> /dev/null | tr '\n' ' ')"
  done
  sleep 0.2
done
skip "the Slurm node did not become idle: $(tail -q -n 1 "$dir"/slurm*.log 2> /dev/null | tr '\n' ' ')"
