#!/usr/bin/env bash
# Integration test of `granclock sweep --slurm` against a real single-node Slurm (Debian 12:
# slurmctld, slurmd, slurm-client; `scripts/install-deps --slurm`). It starts its own slurmctld and
# slurmd with a configuration in a temporary directory (own ports, no munge: auth/none), submits a
# small flux-model sweep as a job array, waits, collects, and compares with the same sweep run
# locally; then checks that a re-submission redoes only an incomplete run. It stops only the
# daemons it started, by PID. Missing Slurm binaries are a failure, not a skip.
#   usage: slurm_integration.sh GRANCLOCK_EXE
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"
EXE=$(readlink -f "${1:?usage: slurm_integration.sh GRANCLOCK_EXE}")

fail() {
  echo "slurm_integration: FAIL: $*" >&2
  exit 1
}
note() { echo "slurm_integration: $*"; }

for b in slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$b" >/dev/null ||
    fail "'$b' not found. This test needs a real Slurm: run 'scripts/install-deps --slurm' (Debian 12 packages slurmctld slurmd slurm-client)"
done
[[ -x "$EXE" ]] || fail "granclock executable '$EXE' not found"

WORK=$(mktemp -d "${TMPDIR:-/tmp}/granclock-slurm.XXXXXX")
CTLD_PID=""
SLURMD_PID=""
STATUS=1

stop_daemons() {
  # Only the two daemons started below; slurmd's job steps end with their jobs.
  for pid in $SLURMD_PID $CTLD_PID; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in $SLURMD_PID $CTLD_PID; do
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid" 2>/dev/null || true; fi
    wait "$pid" 2>/dev/null || true
  done
}
cleanup() {
  stop_daemons
  if [[ $STATUS -ne 0 ]]; then
    for log in slurmctld.log slurmd.log; do
      echo "----- $log (last 40 lines)" >&2
      tail -n 40 "$WORK/$log" >&2 2>/dev/null || true
    done
    for f in "$WORK"/slurm/slurm/task-*.out; do
      [[ -f "$f" ]] && { echo "----- $f" >&2; cat "$f" >&2; }
    done
  fi
  if [[ -n "${GRANCLOCK_KEEP_TEST_DIRS:-}" ]]; then note "kept $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

# Two free TCP ports, so that a Slurm already running on this machine is left alone.
port_in_use() {
  local hex
  hex=$(printf ':%04X ' "$1")
  grep -qi "$hex" /proc/net/tcp /proc/net/tcp6 2>/dev/null
}
pick_port() {
  local p
  for _ in $(seq 1 100); do
    p=$((20000 + RANDOM % 20000))
    if ! port_in_use "$p" && [[ "$p" != "${1:-}" ]]; then echo "$p"; return; fi
  done
  fail "no free TCP port found"
}
CTLD_PORT=$(pick_port)
SLURMD_PORT=$(pick_port "$CTLD_PORT")

HOST=$(hostname -s)
USER_NAME=$(id -un)
NODE_LINE=$(slurmd -C | head -n 1)
NODE=$(sed -E 's/^NodeName=([^ ]+).*/\1/' <<<"$NODE_LINE")
mkdir -p "$WORK/state" "$WORK/spool"
export SLURM_CONF="$WORK/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# Written by tests/sweep/slurm_integration.sh: a throw-away single-node cluster.
ClusterName=granclocktest
SlurmctldHost=$HOST(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
AuthType=auth/none
CredType=cred/none
SlurmUser=$USER_NAME
SlurmdUser=$USER_NAME
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/slurmctld.log
SlurmdLogFile=$WORK/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
EnforcePartLimits=ALL
MinJobAge=600
$NODE_LINE NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=granclocktest Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF

note "starting slurmctld and slurmd (ports $CTLD_PORT, $SLURMD_PORT) in $WORK"
slurmctld -D -f "$SLURM_CONF" >"$WORK/slurmctld.out" 2>&1 &
CTLD_PID=$!
slurmd -D -f "$SLURM_CONF" -N "$NODE" >"$WORK/slurmd.out" 2>&1 &
SLURMD_PID=$!
state=""
for _ in $(seq 1 300); do
  state=$(sinfo -h -n "$NODE" -o %T 2>/dev/null || true)
  [[ "$state" == idle* ]] && break
  kill -0 "$CTLD_PID" 2>/dev/null || fail "slurmctld exited: $(cat "$WORK/slurmctld.out")"
  kill -0 "$SLURMD_PID" 2>/dev/null || fail "slurmd exited: $(cat "$WORK/slurmd.out")"
  sleep 0.1
done
[[ "$state" == idle* ]] || fail "node $NODE not idle after 30 s (state '$state')"
note "node $NODE is $state"

# Six flux-model points across states, two replicas each (an ensemble); every key the runs depend
# on is set here.
PLAN="$WORK/plan.toml"
cat >"$PLAN" <<'EOF'
[sweep]
model = "flux"
replicas = 2
axes.drive.v_prime = [0.6, 0.85, 1.2]
axes.gas.phi_h = [0.1, 0.3]

[run]
t_end = 40000.0
t_skip = 10000.0
dt_sample = 50.0

[flux]
integrator = "rk4"
dt = 0.5
noise_K = 2.8
EOF

note "local reference sweep"
"$EXE" sweep "$PLAN" --out "$WORK/local" -j 2 >"$WORK/local.log" 2>&1 || fail "local sweep: $(cat "$WORK/local.log")"
"$EXE" sweep "$PLAN" --out "$WORK/local" --collect --no-plot >/dev/null || fail "local collect"

note "Slurm job array"
t0=$(date +%s%N)
timeout 300 "$EXE" sweep "$PLAN" --out "$WORK/slurm" --slurm --partition granclocktest --time 00:05:00 --wait \
  >"$WORK/submit.log" 2>&1 || fail "submission: $(cat "$WORK/submit.log")"
t1=$(date +%s%N)
cat "$WORK/submit.log"
grep -q -- "--array=0-11" "$WORK/submit.log" || fail "expected a 12-task array"
note "array submitted and finished in $(((t1 - t0) / 1000000)) ms"
"$EXE" sweep "$PLAN" --out "$WORK/slurm" --collect >"$WORK/collect.log" 2>&1 || fail "collect: $(cat "$WORK/collect.log")"
[[ -s "$WORK/slurm/phase_diagram.png" ]] || fail "no phase_diagram.png"
[[ -s "$WORK/slurm/phase_diagram_lifetime.png" ]] || fail "no phase_diagram_lifetime.png"

# Same table (the last column, runtime_s, is wall-clock time).
strip() { sed -E 's/,[^,]*$//' "$1"; }
diff <(strip "$WORK/local/phase_diagram.csv") <(strip "$WORK/slurm/phase_diagram.csv") ||
  fail "the Slurm table differs from the local one"
[[ $(wc -l <"$WORK/slurm/phase_diagram.csv") -eq 13 ]] || fail "expected 12 rows"
# The ensembles (shares, intervals, lifetimes per point) hold no wall time: identical files.
diff "$WORK/local/phase_diagram_states.csv" "$WORK/slurm/phase_diagram_states.csv" ||
  fail "the Slurm ensembles differ from the local ones"
ls "$WORK"/slurm/slurm/task-*_{0..11}.out >/dev/null || fail "missing task logs"
grep -l '"SLURM_ARRAY_TASK_ID"' "$WORK"/slurm/runs/*/complete.json | wc -l | grep -qx 12 ||
  fail "complete.json does not record the array task"
note "tables agree"

# Idempotent re-submission: nothing to do; then only the run that lost its marker is redone.
"$EXE" sweep "$PLAN" --out "$WORK/slurm" --slurm --partition granclocktest >"$WORK/again.log" 2>&1 ||
  fail "re-submission: $(cat "$WORK/again.log")"
grep -q "nothing to submit" "$WORK/again.log" || fail "a complete sweep was submitted again: $(cat "$WORK/again.log")"
victim=$(sed -n '4p' "$WORK/slurm/runs.csv" | cut -d, -f4)  # run index 2
rm "$WORK/slurm/runs/$victim/complete.json"
timeout 300 "$EXE" sweep "$PLAN" --out "$WORK/slurm" --slurm --partition granclocktest --wait \
  >"$WORK/redo.log" 2>&1 || fail "re-submission: $(cat "$WORK/redo.log")"
grep -q -- "--array=2" "$WORK/redo.log" || fail "expected an array of task 2 only: $(cat "$WORK/redo.log")"
for d in "$WORK"/slurm/runs/*/; do
  starts=$(grep -c ' start ' "$d/history.log")
  if [[ "$(basename "$d")" == "$victim" ]]; then want=2; else want=1; fi
  [[ $starts -eq $want ]] || fail "$(basename "$d") started $starts times (expected $want)"
done
"$EXE" sweep "$PLAN" --out "$WORK/slurm" --collect --no-plot >/dev/null || fail "collect"
diff <(strip "$WORK/local/phase_diagram.csv") <(strip "$WORK/slurm/phase_diagram.csv") ||
  fail "the table changed after the re-submission"

# An impossible request fails at submission (EnforcePartLimits=ALL) instead of pending forever.
if "$EXE" sweep "$PLAN" --out "$WORK/bad" --slurm --partition granclocktest --cpus-per-task 4096 >"$WORK/bad.log" 2>&1; then
  fail "an impossible request was accepted: $(cat "$WORK/bad.log")"
fi
note "impossible request refused: $(grep -o 'sbatch failed.*' "$WORK/bad.log" | head -c 200)"

STATUS=0
note "PASS"
