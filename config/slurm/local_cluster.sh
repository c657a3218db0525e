#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for testing the workflow's Slurm profile
# (tests/cluster). Usage:
#   bash config/slurm/local_cluster.sh start DIR   # writes DIR/slurm.conf, starts munged, slurmctld, slurmd
#   bash config/slurm/local_cluster.sh stop DIR    # stops exactly the processes `start` started
# The configuration goes to Slurm's default path, /etc/slurm/slurm.conf, since the job-step plugin
# of snakemake-executor-plugin-slurm drops SLURM_CONF (with every SLURM_* variable but the job's
# identity) before its inner srun; `start` refuses to replace a slurm.conf it did not write, and
# `stop` removes the one it wrote. Needs root (as CI is) and Debian's slurm-wlm and munge
# (installed here when missing). No systemd, no accounting storage: the profile polls job states
# with squeue (config/slurm/profile/config.yaml).
set -euo pipefail
cmd=${1:?start or stop}
dir=$(realpath -m "${2:?a state directory}")
mkdir -p "$dir"

ETC=/etc/slurm/slurm.conf
MARK="# written by config/slurm/local_cluster.sh"

stop() {
  for name in slurmd slurmctld munged; do
    if [ -f "$dir/$name.pid" ]; then
      pid=$(cat "$dir/$name.pid")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
      rm -f "$dir/$name.pid"
    fi
  done
  if [ -f "$ETC" ] && head -1 "$ETC" | grep -qF "$MARK"; then rm -f "$ETC"; fi
}

if [ "$cmd" = stop ]; then stop; exit 0; fi
[ "$cmd" = start ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
fi
node=$(hostname -s)
read -r cpus mem < <(slurmd -C | awk '/^NodeName/ {for (i = 1; i <= NF; i++) {split($i, kv, "="); v[kv[1]] = kv[2]} print v["CPUs"], v["RealMemory"]}')
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chown munge:munge "$dir/munge" 2>/dev/null || true
if [ -f "$ETC" ] && ! head -1 "$ETC" | grep -qF "$MARK"; then
  echo "$ETC exists and is not ours: this machine has a Slurm of its own; not starting a test cluster" >&2
  exit 1
fi
cat > "$dir/slurm.conf" <<CONF
$MARK
ClusterName=derksen-test
SlurmctldHost=$node
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
ReturnToService=2
# finished jobs stay visible to squeue for 10 minutes: the plugin polls with squeue (no accounting
# storage here, so no sacct) at intervals that grow to 180 s, and a job gone from squeue before
# its last poll is lost to it
MinJobAge=600
KillWait=5
OverTimeLimit=0
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmdSpoolDir=$dir/spool
StateSaveLocation=$dir/state
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
NodeName=$node CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$(dirname "$ETC")"
cp "$dir/slurm.conf" "$ETC"
munged --socket="$dir/munge/munge.socket" --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" \
  --seed-file="$dir/munge/seed" --force
for _ in $(seq 50); do [ -f "$dir/munged.pid" ] && break; sleep 0.1; done
slurmctld -D -i >>"$dir/slurmctld.out" 2>&1 &
echo $! > "$dir/slurmctld.pid"
slurmd -D >>"$dir/slurmd.out" 2>&1 &
echo $! > "$dir/slurmd.pid"
for _ in $(seq 120); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then echo "slurm up ($ETC; state and logs in $dir)"; exit 0; fi
  sleep 0.5
done
echo "slurm did not reach an idle node; logs in $dir" >&2
stop
exit 1
