#!/usr/bin/env bash
# Integration test of tools/slurm against a real single-node Slurm (Debian's slurm-wlm): starts
# munged, slurmctld and slurmd on loopback with a configuration in a temporary folder, submits
# the smoke suite with `idm` as a 3-task array plus the dependent merge job (tools/slurm/submit),
# waits for both, and checks that the merged results equal a local run byte for byte except
# timings; then resubmits and checks that no run is done again. The daemons are stopped on every exit.
#   tests/tools/slurm_integration_test.sh INVDRIVE_BINARY
# Exit 0: passed; 1: failed; 77: skipped, with the reason (the packages are missing and cannot be
# installed, or the daemons do not start here).
set -uo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
invdrive="$(readlink -f "${1:?usage: slurm_integration_test.sh INVDRIVE_BINARY}")"
skip() { echo "SKIPPED: $*"; exit 77; }
fail() { echo "FAILED: $*"; exit 1; }

packages=(munge slurmctld slurmd slurm-client)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  [ "$(id -u)" = 0 ] || skip "${missing[*]} not installed and not root to install them"
  echo "installing ${missing[*]}"
  (apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}") \
    >/tmp/invd-slurm-apt.log 2>&1 || skip "apt-get install ${missing[*]} failed (/tmp/invd-slurm-apt.log)"
fi
[ "$(id -u)" = 0 ] || skip "the daemons need root (slurmd runs jobs as their users)"

work="$(mktemp -d /tmp/invd-slurm.XXXXXX)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT

# munge: its own key and socket in $work, so a munged already running is left alone.
mkdir -p "$work/munge" "$work/spool" "$work/state" "$work/log"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1 count=1024 status=none
chmod 700 "$work/munge" && chmod 400 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
/usr/sbin/munged --force --foreground --key-file="$work/munge/munge.key" --socket="$socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
  --seed-file="$work/munge/seed" >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || skip "munged did not start: $(tail -3 "$work/log/munged.log" 2>/dev/null)"

host="$(hostname -s)"
cpus="$(nproc)"
mem=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2))
# Ports away from the defaults, so a Slurm already on this machine is not disturbed.
cat >"$work/slurm.conf" <<EOF
ClusterName=invdrive-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
/usr/sbin/slurmctld -D -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
/usr/sbin/slurmd -D -f "$SLURM_CONF" >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 60); do
  if sinfo -h -o "%T" 2>/dev/null | grep -Eq "^(idle|mixed|allocated)"; then up=1; break; fi
  sleep 0.5
done
[ -n "$up" ] || skip "slurmctld/slurmd did not start: $(tail -3 "$work/log/slurmctld.log" \
  "$work/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"
echo "slurm up: $(sinfo -h -o '%P %D %T %c')"

suite="$here/scenarios/suites/smoke.yaml"
"$invdrive" run "$suite" --planner idm --out "$work/local" >"$work/log/local.log" 2>&1 ||
  fail "the local run failed: $(tail -3 "$work/log/local.log")"

cd "$work" || fail "cd $work"
out="$work/cluster"
line="$(INVDRIVE="$invdrive" "$here/tools/slurm/submit" "$suite" "$out" 3 --planner idm)" ||
  fail "submit failed: $line"
echo "$line"
# Waits for a job to end (at most 10 min); fails unless it completed.
wait_for() {
  local job="$1" logs="${2:-$work/invdrive-*.out}" state=""
  [ -n "$job" ] || fail "no merge job id in: $line"
  for _ in $(seq 600); do
    state="$(scontrol show job "$job" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')"
    case "$state" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
    sleep 1
  done
  [ "$state" = COMPLETED ] ||
    fail "job $job ended ${state:-unknown}: $(tail -n 12 $logs 2>/dev/null)"
}
wait_for "$(echo "$line" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')"

# Timings ("timing") aside, as in SuiteRunner.MergedShardsEqualAOneMachineRun, the merged results equal the local run's.
strip() {
  python3 - "$1" <<'EOF'
import json, sys
def drop(v):
    if isinstance(v, dict):
        return {k: drop(x) for k, x in v.items() if k != "timing"}
    if isinstance(v, list):
        return [drop(x) for x in v]
    return v
print(json.dumps(drop(json.load(open(sys.argv[1]))), sort_keys=True, indent=1))
EOF
}
for i in 0 1 2; do [ -f "$out/shard-$i/results.json" ] || fail "shard $i wrote no results.json"; done
strip "$work/local/results.json" >"$work/local.txt"
strip "$out/merged/results.json" >"$work/merged.txt"
diff -u "$work/local.txt" "$work/merged.txt" >"$work/diff.txt" ||
  fail "merged results differ from the local run: $(head -40 "$work/diff.txt")"
# Resubmitting skips the runs already done (shard.sbatch passes --resume): no scenario result
# is written again, and the new merge still equals the local run.
touch "$work/before-resubmit"
sleep 1
line="$(INVDRIVE="$invdrive" "$here/tools/slurm/submit" "$suite" "$out" 3 --planner idm)" ||
  fail "resubmit failed: $line"
wait_for "$(echo "$line" | sed -n 's/.*merge: job \([0-9]*\).*/\1/p')"
rewritten="$(find "$out"/shard-*/scenarios -type f -newer "$work/before-resubmit")"
[ -z "$rewritten" ] || fail "the resubmitted array ran again: $rewritten"
strip "$out/merged/results.json" >"$work/merged2.txt"
diff -q "$work/local.txt" "$work/merged2.txt" >/dev/null || fail "the second merge differs"

# Data-parallel training through tools/slurm/train: two tasks (ranks) on the one node, a few
# steps on a small dataset without images; rank 0 writes the checkpoint, both ranks log joining.
"$invdrive" dataset "$suite" --no-images --out "$work/data" >"$work/log/data.log" 2>&1 ||
  fail "the training data: $(tail -3 "$work/log/data.log")"
job="$(INVD_TASKS_PER_NODE=2 INVDRIVE="$invdrive" MASTER_PORT=16819 \
  "$here/tools/slurm/train" "$here/planner/configs/cpu-gt.yaml" "$work/data" \
  "$work/train/gt.pt" 1 --steps 4 --batch 2 --threads 1)" || fail "tools/slurm/train: $job"
wait_for "$job" "$work/train/*.out"
[ -f "$work/train/gt.pt" ] && [ -f "$work/train/gt.pt.train.pt" ] ||
  fail "the 2-rank training wrote no checkpoint: $(tail -n 8 "$work"/train/*.out 2>/dev/null)"
ranks="$(grep -c 'train: rank [01] of 2' "$work"/train/gt.pt.slurm-*.out)"
[ "$ranks" = 2 ] || fail "expected 2 ranks in the job's log, got $ranks"

runs=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['scenarios']))" \
  "$out/merged/results.json")
echo "PASSED: 3 Slurm array tasks + merge job equal the local run ($runs runs); a resubmission ran none again; a 2-rank training wrote its checkpoint"
