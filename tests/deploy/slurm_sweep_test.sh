#!/usr/bin/env bash
# A planned sweep through a real single-node Slurm cluster (Debian's slurm-wlm and munge) on
# 127.0.0.1, with the recipe of deploy/slurm: 16 points as an array of 8 tasks, one of them
# cancelled (scancel) while it renders. Checks that gather then names exactly that task, that
# no partial file counts as done, that resubmitting the named task completes the sweep with
# every point once and every SHA-256 right, and that the result is bit-identical to an
# uninterrupted run of the same plan.
#
# usage: slurm_sweep_test.sh SPECTRA_BINARY DEPLOY_SLURM_DIR SCENE.xml
# Exit 0: passed; 77: skipped, with the reason (the daemons cannot start here); else failed.
# Every wait is bounded; the whole test takes about 30 s.
set -uo pipefail
spectra=$1
recipe=$2
scene=$3
work=$(mktemp -d /tmp/spectra_slurm_test_XXXXXX)
export SLURM_CONF="$work/slurm.conf"

cleanup() {
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
  sleep 0.5
  rm -rf "$work"
}
trap cleanup EXIT

logs() {
  for f in "$work"/slurmctld.log "$work"/slurmd.log "$work"/munge/munged.log "$work"/logs/*; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 20 "$f"; }
  done
}
skip() { echo "SKIPPED: $*"; logs; exit 77; }
fail() { echo "FAILED: $*"; logs; exit 1; }

# wait_for SECONDS DESCRIPTION COMMAND...: polls COMMAND every 0.1 s until it succeeds.
wait_for() {
  local seconds=$1 what=$2
  shift 2
  local deadline=$((SECONDS + seconds))
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -ge $deadline ] && return 1
    sleep 0.1
  done
  echo "ok: $what"
}

for tool in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/setup installs slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs (this is uid $(id -u))"

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port)
slurmd_port=$(free_port)
[ "$ctld_port" != "$slurmd_port" ] || slurmd_port=$((ctld_port + 1))
node=$(hostname -s)

mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/logs"
chmod 700 "$work/munge"
head -c 1024 /dev/urandom >"$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --force --socket="$work/munge/munge.sock" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" || skip "munged does not start"
wait_for 10 "munged serves" test -S "$work/munge/munge.sock" || skip "munged made no socket within 10 s"

cat >"$SLURM_CONF" <<CONF
ClusterName=spectratest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MinJobAge=300
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=10 State=UP
CONF
slurmctld -i -f "$SLURM_CONF" || skip "slurmctld does not start"
slurmd -f "$SLURM_CONF" || skip "slurmd does not start"
node_idle() { [ "$(sinfo -h -n "$node" -o %t 2>/dev/null)" = "idle" ]; }
wait_for 30 "node $node idle" node_idle || skip "the node did not become idle within 30 s ($(sinfo -h -o '%t %E' 2>&1))"

# --- plan: 16 points in 8 tasks
plan="$work/plan"
# One by one (--point-by-point): the test kills a task between its two points.
"$spectra" sweep plan "$scene" --sweep temperature=2000:9500:500 --spp 256 --points-per-task 2 --point-by-point -o "$plan" ||
  fail "sweep plan"
cp -a "$plan" "$work/plan_uninterrupted"

array_gone() { [ -z "$(squeue -h -j "$1" 2>/dev/null)" ]; }
task_running() { [ "$(squeue -h -r -j "$1" -o %T 2>/dev/null)" = "RUNNING" ]; }
submit_array() {  # submit_array INDICES: prints the array job id
  sbatch --parsable --array="$1" --cpus-per-task=1 --chdir="$work" -o "$work/logs/%A_%a.out" \
    --export="ALL,PLAN_DIR=$plan,SPECTRA=$spectra" "$recipe/sweep.sbatch"
}

job=$(submit_array "0-7%2") || fail "sbatch of the array"
echo "ok: array job $job submitted"
# Task 5 renders points 10 and 11: it is cancelled once point 10 is recorded, while point 11
# renders (about 0.8 s at 256 spp on one core).
victim=5
point_file() {
  python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['points'][int(sys.argv[2])]['file'][:-4])" "$plan/plan.json" "$1"
}
first=$(point_file 10)
second=$(point_file 11)
wait_for 60 "point 10 recorded" test -e "$plan/results/$first.json" || fail "task $victim did not record point 10 within 60 s"
scancel "${job}_$victim" || fail "scancel ${job}_$victim"
echo "ok: scancel ${job}_$victim"
wait_for 90 "array job $job done" array_gone "$job" || fail "the array did not finish within 90 s"

# --- the killed task: gather names it, and nothing of it counts as done unless it is whole
"$spectra" sweep status "$plan" | tee "$work/status.txt"
out="$work/out"
missing=$("$spectra" sweep gather "$plan" -o "$out")
rc=$?
[ $rc -eq 1 ] || fail "gather after the cancel exited $rc, not 1 (did task $victim finish before scancel?)"
[ "$missing" = "$victim" ] || fail "gather named tasks '$missing', not '$victim'"
[ ! -e "$out/manifest.json" ] || fail "an incomplete gather wrote a manifest"
grep -q ", 0 corrupt" "$work/status.txt" || fail "a point is corrupt after the cancel"
grep -q "point 11 (task $victim)" "$work/status.txt" ||
  fail "point 11 is not listed missing (did it finish before scancel?)"
grep -q "point 10 (task" "$work/status.txt" && fail "point 10 was recorded but is not listed done"
[ ! -e "$plan/results/$second.json" ] || fail "point 11 is listed missing but has a record"
echo "ok: gather exits 1 naming task $victim, point 10 kept, point 11 missing; partial files: $(ls -A "$plan/results" | grep -c '^\.partial-' || true)"

# --- resubmit what gather named, then gather
job2=$(submit_array "$missing") || fail "sbatch of the resubmission"
wait_for 60 "resubmitted job $job2 done" array_gone "$job2" || fail "the resubmission did not finish within 60 s"
grep -q "1 points rendered, 1 already done" "$work/logs/${job2}_$victim.out" ||
  fail "the resubmitted task did not resume after point 10: $(cat "$work/logs/${job2}_$victim.out")"
"$spectra" sweep gather "$plan" -o "$out" || fail "gather after the resubmission"

python3 - "$out" <<'PY' || fail "the manifest after the resubmission"
import hashlib, json, sys
out = sys.argv[1]
m = json.load(open(out + "/manifest.json"))
indices = [p["index"] for p in m["points"]]
assert indices == list(range(16)), f"points {indices}, not 0..15 once each"
for p in m["points"]:
    data = open(out + "/" + p["file"], "rb").read()
    assert len(data) == p["size"], p["file"]
    assert hashlib.sha256(data).hexdigest() == p["sha256"], p["file"]
print("ok: 16 points, once each, every SHA-256 matches its file")
PY

# --- the same plan without interruption, outside Slurm: bit-identical
ref="$work/plan_uninterrupted"
for t in 0 1 2 3 4 5 6 7; do
  "$spectra" sweep run "$ref" --task $t -t 2 >/dev/null || fail "uninterrupted run of task $t"
done
"$spectra" sweep gather "$ref" -o "$work/out_uninterrupted" >/dev/null || fail "gather of the uninterrupted run"
for f in "$work/out_uninterrupted"/*.exr; do
  cmp -s "$f" "$out/$(basename "$f")" || fail "$(basename "$f") differs from the uninterrupted run"
done
echo "ok: all 16 EXRs are bit-identical to the uninterrupted run"
echo "PASSED"
