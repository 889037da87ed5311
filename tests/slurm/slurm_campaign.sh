#!/usr/bin/env bash
# A real Slurm on this machine: munged, slurmctld and slurmd started here with a one-node
# configuration (this host, its CPUs) in a scratch folder, on ports of their own. The campaign
# tests/slurm/campaign.yaml (four CI-sized explosion runs) is run twice: with `--local 2`, each
# run in one go, and submitted with `--slurm` as a job array whose one-minute limit is shorter
# than each run, so that every run is warned (SIGUSR1), checkpoints, is requeued by its task and
# continues from its checkpoint. Passes when every Slurm run finished after at least two segments
# and its bubble.csv is byte for byte the local run's; `status` and `collect` are checked too.
# Exit 77 (CTest's skip) saying why, when the Slurm daemons are not installed or cannot start.
#   slurm_campaign.sh UWX_CAMPAIGN UWX SOURCE_DIR WORK_DIR
set -uo pipefail
uwxc=$1 uwx=$2 src=$3 work=$4
skip() { echo "SKIP slurm_campaign: $*"; exit 77; }
fail() { echo "FAIL slurm_campaign: $*"; exit 1; }

for p in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" >/dev/null || skip "$p is not installed (scripts/install-deps --slurm installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs (CI runs as root)"

rm -rf "$work"
mkdir -p "$work"/{state,spool,log,munge}
work=$(cd "$work" && pwd)
host=$(hostname -s)
cpus=$(nproc)
# Ports of this test's own, away from a Slurm that may run here already.
port=$((20000 + $$ % 20000))

dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 700 "$work/munge"
chmod 600 "$work/munge/munge.key"
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<EOF
ClusterName=uwxtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobRequeue=1
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MinJobAge=3600
InactiveLimit=0
KillWait=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

cleanup() {
  scancel --quiet -u root 2>/dev/null
  for f in slurmd.pid slurmctld.pid munge/pid; do
    [ -f "$work/$f" ] && kill "$(cat "$work/$f")" 2>/dev/null
  done
}
trap cleanup EXIT

munged --socket="$work/munge/socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/pid" --log-file="$work/munge/log" --seed-file="$work/munge/seed" \
  --force || skip "munged did not start: $(tail -n 3 "$work/munge/log" 2>/dev/null)"
slurmctld -f "$SLURM_CONF" || skip "slurmctld did not start: $(tail -n 5 "$work/log/slurmctld.log")"
slurmd -f "$SLURM_CONF" || skip "slurmd did not start: $(tail -n 5 "$work/log/slurmd.log")"
up=0
for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -qx idle; then up=1; break; fi
  sleep 0.5
done
[ $up -eq 1 ] || skip "the node did not come up idle: $(sinfo 2>&1 | tail -n 2); $(tail -n 5 "$work/log/slurmd.log")"
echo "slurm up: node $host, $cpus CPUs, port $port"

campaign=$src/tests/slurm/campaign.yaml
start=$(date +%s)
"$uwxc" "$campaign" --local 2 -o "$work/local" --uwx "$uwx" > "$work/local.log" 2>&1 ||
  fail "the local campaign failed: $(cat "$work/local.log")"
echo "local campaign: $(( $(date +%s) - start )) s"

start=$(date +%s)
"$uwxc" "$campaign" --slurm -o "$work/slurm" --uwx "$uwx" > "$work/submit.log" 2>&1 ||
  fail "submitting failed: $(cat "$work/submit.log")"
cat "$work/submit.log"
# Slurm holds a requeued job for two minutes before it may start again (its begin time); the
# test does not wait for that: it releases them at once.
# Not `squeue` alone to see whether jobs remain: it lists pending, running and completing jobs,
# and a job that is being requeued is for a moment none of these (REQUEUED).
unfinished() {
  squeue -h -r -t all -o %T 2>/dev/null |
    grep -v -x -E 'COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|BOOT_FAIL|DEADLINE|PREEMPTED'
}
ok=0
quiet=0
for _ in $(seq 1 600); do
  for j in $(squeue -h -r -t PD -o "%i %r" | awk '$2 == "BeginTime" {print $1}'); do
    scontrol update JobId="$j" StartTime=now 2>/dev/null
  done
  if [ -z "$(unfinished)" ]; then quiet=$((quiet + 1)); else quiet=0; fi
  if [ $quiet -ge 3 ]; then ok=1; break; fi
  sleep 1
done
"$uwxc" status "$work/slurm" > "$work/status.log" 2>&1
cat "$work/status.log"
[ $ok -eq 1 ] || fail "the jobs were still in the queue after 10 minutes"
echo "slurm campaign: $(( $(date +%s) - start )) s"

for run in "$work"/local/run_*; do
  id=$(basename "$run")
  s=$work/slurm/$id
  grep -q "^status: finished" "$s/provenance.txt" 2>/dev/null ||
    fail "$id did not finish under Slurm: $(tail -n 5 "$work/slurm/slurm/task_$((10#${id#run_})).out" 2>/dev/null)"
  segments=$(grep -c "^program: uwx" "$s/provenance.txt")
  requeues=$(grep -c "scontrol requeue" "$work/slurm/slurm/task_$((10#${id#run_})).out")
  [ "$segments" -ge 2 ] && [ "$requeues" -ge 1 ] ||
    fail "$id ran in $segments segment(s), $requeues requeue(s): the limit did not interrupt it"
  cmp -s "$run/bubble.csv" "$s/bubble.csv" ||
    fail "$id: bubble.csv differs from the uninterrupted local run's"
  echo "ok   $id: $segments segments, $requeues requeue(s), bubble.csv identical"
done
grep -q "4 finished" "$work/status.log" || fail "status does not report 4 finished runs"

"$uwxc" collect "$work/slurm" --no-plots > "$work/collect.log" 2>&1 ||
  fail "collect failed: $(cat "$work/collect.log")"
rows=$(tail -n +2 "$work/slurm/campaign.csv" | grep -c ",finished,")
[ "$rows" -eq 4 ] || fail "campaign.csv has $rows finished rows, not 4: $(cat "$work/slurm/campaign.csv")"
echo "ok   slurm_campaign"
