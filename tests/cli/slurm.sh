# The Slurm job array of docs/cluster.md on a single-node cluster started
# here: a private munged and slurmctld/slurmd (Debian slurm-wlm and munge,
# tools/deps.sh slurm) on their own ports, state and logs in a temporary
# directory; the array runs one shard per task, `rideq merge` of the shards
# must give the bytes of a single run (sweep.csv, sweep.json, manifest.json,
# report.html and plots/).  When Slurm is not installed, not run as root, or
# the node is not up within 30 s, the test says why and passes: it checks the
# recipe where it can run, and never hangs (every wait has a timeout; the
# daemons are stopped by their pid on exit).
set -eu
R=${RIDEQ:-build/rideq}
case $R in /*) ;; *) R=$PWD/$R ;; esac
skip() { echo "skip: $*"; exit 77; } # 77: shown as skipped by tests/run.sh
for c in munged mungekey slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$c" >/dev/null 2>&1 || skip "$c is not installed (tools/deps.sh slurm)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd runs jobs as root only here; not root"
T=$(mktemp -d)
# our daemons only: the pid from their pid file, if that process is still the daemon
ours() { # PIDFILE NAME
  [ -s "$1" ] && pid=$(cat "$1") && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$2" ]
}
stop() {
  [ -n "${SLURM_CONF:-}" ] && timeout 10 scancel --quiet --name=rideq-sweep >/dev/null 2>&1 || true
  for sig in TERM KILL; do
    for d in "slurmd.pid slurmd" "slurmctld.pid slurmctld" "munge/pid munged"; do
      set -- $d
      if ours "$T/$1" "$2"; then kill -s "$sig" "$pid" 2>/dev/null || true; fi
    done
    [ "$sig" = TERM ] && sleep 1
  done
  rm -rf "$T"
}
trap stop EXIT
mkdir -p "$T/munge" "$T/state" "$T/spool" "$T/log" "$T/shards"
# munge: a key and a socket of our own
timeout 10 mungekey -c -f -k "$T/munge/key" >/dev/null 2>&1 || skip "mungekey failed"
timeout 10 munged --force --key-file="$T/munge/key" --socket="$T/munge/sock" --pid-file="$T/munge/pid" \
  --log-file="$T/munge/log" --seed-file="$T/munge/seed" >/dev/null 2>&1 || skip "munged does not start"
# ports from the process id, so concurrent suites do not meet
P=$((20000 + ($$ % 15000) * 2))
H=$(hostname -s)
cat > "$T/slurm.conf" <<EOF
ClusterName=rideqtest
SlurmctldHost=$H(127.0.0.1)
SlurmctldPort=$P
SlurmdPort=$((P + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$T/munge/sock
CredType=cred/munge
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$H NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$H Default=YES MaxTime=10 State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
timeout 20 slurmctld -f "$SLURM_CONF" -i >/dev/null 2>&1 || skip "slurmctld does not start"
timeout 20 slurmd -f "$SLURM_CONF" -N "$H" >/dev/null 2>&1 || skip "slurmd does not start"
up=0
for i in $(seq 30); do
  if timeout 5 sinfo -h -N -o %t 2>/dev/null | grep -q idle; then up=1; break; fi
  sleep 1
done
[ "$up" -eq 1 ] || { tail -5 "$T/log/slurmctld.log" "$T/log/slurmd.log" 2>/dev/null || true; skip "the node is not idle after 30 s"; }
echo "single-node Slurm up (ports $P, $((P + 1)))"

cat > "$T/s.yaml" <<EOF
rideq: 1
kind: study
use: $PWD/examples/helicopter/study.yaml
name: slurm-test
sweep:
  lhs:
    samples: 6
    seed: 4
    params:
      study.m_msa: {from: 5, to: 25}
      study.f_target: {from: 24, to: 25.5}
EOF
# the job script of docs/cluster.md, with this test's paths
cat > "$T/job.sh" <<EOF
#!/bin/sh
#SBATCH --job-name=rideq-sweep
#SBATCH --array=1-3
#SBATCH --cpus-per-task=1
#SBATCH --time=00:05:00
#SBATCH --output=$T/log/%x-%A_%a.out
set -eu
N=\${SLURM_ARRAY_TASK_COUNT:-3}
K=\$SLURM_ARRAY_TASK_ID
"$R" sweep "$T/s.yaml" --shard "\$K/\$N" --jobs "\$SLURM_CPUS_PER_TASK" --quiet -o "$T/shards/shard-\$K"
EOF
timeout 300 sbatch --wait --quiet "$T/job.sh" || { cat "$T"/log/*.out 2>/dev/null || true; echo "the array job failed" >&2; exit 1; }
[ "$(ls "$T/shards")" = "shard-1
shard-2
shard-3" ]
"$R" merge "$T"/shards/shard-* -o "$T/merged" --quiet
"$R" sweep "$T/s.yaml" -o "$T/single" --jobs 2 --quiet
for f in sweep.csv sweep.json manifest.json report.html; do cmp "$T/single/$f" "$T/merged/$f"; done
[ "$(ls "$T/single/plots")" = "$(ls "$T/merged/plots")" ]
for f in "$T"/single/plots/*.svg; do cmp "$f" "$T/merged/plots/$(basename "$f")"; done
grep -q '"complete": true' "$T/merged/sweep.json"
echo "slurm: 3 array tasks merged into the bytes of a single run"
