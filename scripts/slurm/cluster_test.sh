#!/usr/bin/env bash
# `make slurm-test`: scripts/slurm/reproduce.sbatch run by a real Slurm, on a throwaway
# single-node cluster that lives in a temporary directory and is torn down afterwards.
#
#   scripts/slurm/cluster_test.sh [EXE]        (EXE: build/runner/rrtbench)
#
# 1. Starts munged (its own key and socket), slurmctld -D and slurmd -D (Slurm 22.05 from
#    Debian, `scripts/install-deps.sh --with-slurm`) with their own slurm.conf through SLURM_CONF:
#    one node with this machine's CPUs and memory (`slurmd -C`), proctrack/linuxproc, task/none,
#    select/cons_tres, free ports, every state, spool, pid and log file in the temporary
#    directory; no systemd. Waits until sinfo shows the node idle.
# 2. Checks the watcher: a job asking for more CPUs than the node has must be reported as never
#    able to run (it would pend for ever with reason PartitionConfig), not waited for.
# 3. Submits reproduce.sbatch over the quick plan as 4 shards, the way a user resubmits after a
#    failure: array tasks 1-3 first (nothing may be merged: shard 4 is missing), then task 4 alone,
#    which merges, taking over a merge lock left by a job that no longer runs. The script runs with its own #SBATCH requests, so a request this node cannot
#    meet (as a fixed --cpus-per-task=4 on 2 CPUs once was) fails the test with squeue's reason.
# 4. Compares the merged tables with a one-machine `rrtbench reproduce` of the same plan: equal
#    apart from the time column.
# Teardown (also on failure or interrupt): cancels the jobs, stops the daemons, kills any process
# still carrying this cluster's SLURM_CONF, checks none is left, removes the directory.
#
# Exit status: 0 passed (jobs ran and the tables agree), 1 failed, 2 usage, 77 skipped: Slurm or
# munge is not installed, or the cluster did not start on this machine (the reason and the
# daemons' logs are printed). With SLURM_SKIP_OK=1 (CI) a skip for tools that are not installed
# exits 0, still printing SKIPPED; a cluster that is installed but does not start stays 77, so CI
# fails rather than pass without jobs (a broken slurm.conf must not look like a missing Slurm).
set -euo pipefail

repo=$(cd "$(dirname "$0")/../.." && pwd)
EXE=$(realpath -m "${1:-$repo/build/runner/rrtbench}")
PLAN=scenarios/experiments/quick.json
SHARDS=4
START_TIMEOUT_S=${START_TIMEOUT_S:-60}
JOB_TIMEOUT_S=${JOB_TIMEOUT_S:-900}

say() { echo "slurm-test: $*" >&2; }
fail() { say "FAILED: $*"; exit 1; }
skip() {  # the reason; "missing" as a second word when the tools are not installed
  {
    echo "================================================================================"
    echo "slurm-test: SKIPPED (no job was run, nothing was tested): $*"
    echo "================================================================================"
  } >&2
  skipped=1
  [[ "${SLURM_SKIP_OK:-}" == 1 && "${2:-}" == missing ]] && exit 0
  exit 77
}

skipped=0
[[ -x "$EXE" ]] || { say "$EXE is not an executable (run make build)"; exit 2; }
for tool in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (scripts/install-deps.sh --with-slurm)" missing
done

# Where Slurm and munge keep state when not told otherwise: none of it may change.
default_places=(/etc/slurm /etc/munge /var/spool/slurm /var/spool/slurmd /var/spool/slurmctld /var/log/slurm
  /var/log/munge /var/lib/munge /run/munge /run/slurm)
listing() { ls -laR --time-style=full-iso "${default_places[@]}" 2>/dev/null || true; }
before=$(listing)

T=$(mktemp -d "${TMPDIR:-/tmp}/rrtbench-slurm.XXXXXX")
export SLURM_CONF=$T/slurm.conf
pids=()
teardown() {
  local rc=$?
  set +e
  local conf=$SLURM_CONF
  if [[ -e "$conf" ]] && [[ ${#pids[@]} -gt 0 ]]; then
    scancel --quiet --user "$(id -un)" 2>/dev/null
    for _ in $(seq 20); do [[ -z "$(squeue -h -o %i 2>/dev/null)" ]] && break; sleep 0.5; done
  fi
  unset SLURM_CONF  # so that the scan below finds only what the cluster started
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 40); do kill -0 "$p" 2>/dev/null || break; sleep 0.25; done
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  # A job's processes (slurmstepd, the shards) outlive slurmd; they carry this cluster's SLURM_CONF.
  local left=()
  for e in /proc/[0-9]*/environ; do
    local p=${e#/proc/}; p=${p%/environ}
    [[ "$p" == "$$" || "$p" == "$BASHPID" ]] && continue
    if { tr '\0' '\n' <"$e"; } 2>/dev/null | grep -qxF "SLURM_CONF=$conf"; then left+=("$p"); fi
  done
  if [[ ${#left[@]} -gt 0 ]]; then
    say "killing ${#left[@]} process(es) the cluster left: $(ps -o pid=,comm= -p "${left[@]}" | tr '\n' ' ')"
    kill -KILL "${left[@]}" 2>/dev/null
    sleep 0.5
    for p in "${left[@]}" "${pids[@]}"; do
      # (a zombie is dead, only not yet reaped by whoever inherited it)
      if kill -0 "$p" 2>/dev/null && ! grep -q '^State:[[:space:]]*Z' "/proc/$p/status" 2>/dev/null; then
        say "FAILED: process $p is still running after SIGKILL"
        rc=1
      fi
    done
  fi
  if [[ $rc -ne 0 && $skipped -eq 0 && -d "$T/log" ]]; then
    for f in "$T"/log/*.log "$T"/jobs/*.log; do
      [[ -s "$f" ]] && { echo "---- ${f#"$T"/} (last 30 lines)"; tail -n 30 "$f"; } >&2
    done
  fi
  rm -rf "$T"
  if [[ "$(listing)" != "$before" ]]; then
    say "FAILED: the cluster wrote outside its directory: $(diff <(echo "$before") <(listing) | head -n 5)"
    rc=1
  fi
  exit "$rc"
}
trap teardown EXIT
trap 'exit 130' INT TERM

free_port() {
  /usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

# ---- 1. the cluster
mkdir -p "$T"/{munge,state,spool,log,jobs,out}
chmod 700 "$T/munge"
user=$(id -un)
node=$(hostname -s)
mungekey --create --keyfile="$T/munge/munge.key" 2>"$T/log/mungekey.log" ||
  skip "mungekey could not make a key: $(cat "$T/log/mungekey.log")"
munged --foreground --force --socket="$T/munge/munge.socket" --key-file="$T/munge/munge.key" \
  --pid-file="$T/munge/munged.pid" --seed-file="$T/munge/munged.seed" \
  --log-file="$T/log/munged.log" 2>"$T/log/munged.stderr" &
pids+=($!)

hardware=$(slurmd -C | head -n 1 | sed -n 's/^NodeName=[^ ]* //p')
[[ -n "$hardware" ]] || skip "slurmd -C did not describe this machine"
cpus=$(sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' <<<"$hardware")
ctld_port=$(free_port)
slurmd_port=$(free_port)
[[ "$ctld_port" != "$slurmd_port" ]] || slurmd_port=$(free_port)
slurmd_user=$user
[[ $(id -u) -eq 0 ]] && slurmd_user=root
: >"$T/plugstack.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=rrtbenchtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$slurmd_user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/munge/munge.socket
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
PlugStackConfig=$T/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
MinJobAge=600
NodeName=$node NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

for _ in $(seq 40); do [[ -S "$T/munge/munge.socket" ]] && break; sleep 0.25; done
[[ -S "$T/munge/munge.socket" ]] || skip "munged did not start: $(tail -n 5 "$T/log/munged.log")"
slurmctld -D -c -f "$SLURM_CONF" 2>"$T/log/slurmctld.stderr" &
pids+=($!)
slurmd -D -N "$node" -f "$SLURM_CONF" 2>"$T/log/slurmd.stderr" &
pids+=($!)
state=
for _ in $(seq $((START_TIMEOUT_S * 2))); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [[ "$state" == idle ]] && break
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || break 2; done
  sleep 0.5
done
if [[ "$state" != idle ]]; then
  for f in "$T"/log/slurmctld.log "$T"/log/slurmd.log; do
    [[ -s "$f" ]] && { echo "---- ${f#"$T"/} (last 15 lines)"; tail -n 15 "$f"; } >&2
  done
  skip "the node did not come up idle within ${START_TIMEOUT_S} s (sinfo: '${state:-no answer}')"
fi
say "cluster up: node $node ($hardware), slurmctld on port $ctld_port, state in $T"

# ---- the watcher
# Waits until none of job $1's array tasks is pending or running. Fails at once when a task pends
# for a reason that never clears by itself, and after JOB_TIMEOUT_S seconds in any case.
never_runs='PartitionConfig|PartitionNodeLimit|PartitionTimeLimit|ReqNodeNotAvail|BadConstraints|DependencyNeverSatisfied|JobHeldAdmin|JobHeldUser|InvalidQOS|InvalidAccount'
wait_for_job() {
  local job=$1 lines deadline=$((SECONDS + JOB_TIMEOUT_S))
  while ((SECONDS < deadline)); do
    lines=$(squeue -h -j "$job" -t PENDING,RUNNING,CONFIGURING,COMPLETING -o '%i %T %r' 2>&1) ||
      { say "squeue failed: $lines"; return 1; }
    [[ -z "$lines" ]] && return 0
    if grep -Eq "PENDING ($never_runs)" <<<"$lines"; then
      say "job $job can never start on this cluster (squeue: $(grep -E "$never_runs" <<<"$lines" | head -n 1))"
      return 1
    fi
    sleep 1
  done
  say "job $job did not finish within $JOB_TIMEOUT_S s; squeue: $lines"
  return 1
}
# Every array task of job $1 completed with exit code 0.
check_completed() {
  local job=$1 info
  info=$(scontrol -o show job "$job" | sed -n 's/.*JobId=\([0-9]*\).* ArrayTaskId=\([0-9]*\).* JobState=\([A-Z_]*\).* ExitCode=\([0-9:]*\).*/task \2: \3 exit \4/p')
  [[ -n "$info" ]] || { say "scontrol knows no job $job"; return 1; }
  if grep -v 'COMPLETED exit 0:0$' <<<"$info" >&2; then
    say "job $job has array tasks that did not complete (above)"
    return 1
  fi
}

# ---- 2. the watcher catches a job that can never start
cd "$repo"
export EXE
if impossible=$(sbatch --parsable --array=1-1 --cpus-per-task=$((cpus * 2)) --output="$T/jobs/impossible_%a.log" \
  scripts/slurm/reproduce.sbatch "$PLAN" 1 "$T/out/impossible" 2>&1); then
  if JOB_TIMEOUT_S=30 wait_for_job "$impossible" 2>"$T/log/watcher.log"; then
    fail "a job asking for $((cpus * 2)) CPUs on a $cpus-CPU node was waited out, not reported as never starting"
  fi
  grep -q "can never start" "$T/log/watcher.log" || fail "the watcher missed why the job cannot start: $(cat "$T/log/watcher.log")"
  say "watcher check: $(cat "$T/log/watcher.log")"
  scancel "$impossible"
else
  say "watcher check: sbatch itself refused the impossible job: $impossible"
fi

# ---- 3. the job array, resubmitted the way a user would
submit() {  # array indices
  sbatch --parsable --array="$1" --output="$T/jobs/%A_%a.log" \
    scripts/slurm/reproduce.sbatch "$PLAN" "$SHARDS" "$T/out/array" || fail "sbatch refused --array=$1"
}
started=$SECONDS
first=$(submit 1-3)
say "submitted job array $first (shards 1-3 of $SHARDS)"
wait_for_job "$first" || fail "the array did not run"
check_completed "$first" || fail "shards 1-3 did not all complete"
[[ ! -e "$T/out/array/merged" ]] || fail "merged with shard 4 missing"
grep -q "still to finish: 4" "$T"/jobs/"${first}"_*.log || fail "no task's log names shard 4 as still to finish"
# A merge lock left by a job killed while merging (one squeue does not know) must not stop the merge.
mkdir "$T/out/array/.merging" && echo 999999 >"$T/out/array/.merging/job"
second=$(submit 4)
say "submitted job $second (shard 4, the one still missing)"
wait_for_job "$second" || fail "shard 4 did not run"
check_completed "$second" || fail "shard 4 did not complete"
grep -q "merged $SHARDS shards" "$T"/jobs/"${second}"_4.log || fail "shard 4 finished last but did not merge"
grep -q "taking over the merge lock" "$T"/jobs/"${second}"_4.log || fail "shard 4 did not say it took over the stale merge lock"
[[ ! -e "$T/out/array/.merging" ]] || fail "the merge left its lock behind"
say "the array ran and merged in $((SECONDS - started)) s"

# ---- 4. the same plan on one machine
"$EXE" reproduce --plan "$PLAN" --jobs "$cpus" --out "$T/out/one" >"$T/log/one-machine.log" 2>&1 ||
  fail "the one-machine run failed: $(tail -n 5 "$T/log/one-machine.log")"
/usr/bin/python3 - "$T/out/one" "$T/out/array/merged" <<'EOF' || fail "the merged tables differ from a one-machine run"
import os, sys
sys.path.insert(0, os.path.join(os.getcwd(), "scripts"))
from check_baseline import runs_hash
one, merged = sys.argv[1:]
differ = []
if runs_hash(one) != runs_hash(merged):
    differ.append("runs.csv (without its time column)")
names = sorted({os.path.relpath(os.path.join(d, f), one)
                for d, _, fs in os.walk(one) for f in fs
                if f.endswith((".csv", ".json")) and f not in ("runs.csv", "manifest.json", "run_config.json")
                and not d.startswith(os.path.join(one, "ompl"))})
for name in names:
    a, b = os.path.join(one, name), os.path.join(merged, name)
    if not os.path.exists(b):
        differ.append(name + " (missing from the merge)")
    elif open(a, "rb").read() != open(b, "rb").read():
        differ.append(name)
# The merge's OMPL logs are of every run: as many logs, each with as many runs, as one machine's.
def log_runs(d):
    out = {}
    for name in sorted(os.listdir(os.path.join(d, "ompl"))):
        text = open(os.path.join(d, "ompl", name)).read()
        out[name] = sum(1 for line in text.splitlines() if line.endswith("; "))
    return out
if log_runs(one) != log_runs(merged):
    differ.append(f"ompl/ (runs per log {log_runs(merged)} against {log_runs(one)})")
if differ:
    print("slurm-test: differ: " + ", ".join(differ), file=sys.stderr)
    sys.exit(1)
print(f"slurm-test: runs.csv, {len(names)} other tables and the OMPL logs' runs equal a one-machine run's", file=sys.stderr)
EOF
say "passed"
