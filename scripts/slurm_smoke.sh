#!/usr/bin/env bash
# Campaigns on a real scheduler (issue 16 item 4): starts a one-node Slurm cluster on this machine
# (munged, slurmctld and slurmd, all in a temporary folder with their own key, sockets, ports,
# state and logs), submits the documented array job scripts/paper.sbatch over suites/small.json
# with SHARDS array tasks (sbatch options and POLYMTSP_SUITE / POLYMTSP_OUT / POLYMTSP_BIN override
# its paper-sized defaults), waits for it, checks that every task completed and that every run of
# the suite is recorded exactly once (per run key, hence per cell) in the shards' run files,
# resubmits task 2 alone (it must skip every recorded run), merges the shards with bench-report,
# and stops every daemon it started (trap on exit). docs/BENCH.md quotes its output.
#
# Usage: scripts/slurm_smoke.sh [POLYMTSP_BINARY]          (default: build/polymtsp)
# Environment: SLURM_SMOKE_SHARDS (array tasks, >= 2, default 3), SLURM_SMOKE_TIMEOUT (seconds to
# wait for the job, default 900), SLURM_SMOKE_KEEP=1 keeps the temporary folder.
# Installs Debian's slurm-wlm and munge when they are missing (apt-get; root or sudo). Needs no
# systemd and no cgroups (proctrack/linuxproc, task/none): it runs in a container. Exit 0 on
# success, 1 with "slurm_smoke: error: ..." (and the daemons' log tails) otherwise.
set -euo pipefail
export LC_ALL=C  # sort, join and comm agree on one order
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=$(realpath -m "${1:-$ROOT/build/polymtsp}")
SUITE="$ROOT/suites/small.json"
SHARDS=${SLURM_SMOKE_SHARDS:-3}
TIMEOUT=${SLURM_SMOKE_TIMEOUT:-900}

say() { echo "slurm_smoke: $*"; }
die() {
  echo "slurm_smoke: error: $*" >&2
  exit 1
}
if ! [[ "$SHARDS" =~ ^[0-9]+$ ]] || ((SHARDS < 2)); then die "SLURM_SMOKE_SHARDS must be an integer >= 2, got '$SHARDS'"; fi
if ! [[ "$TIMEOUT" =~ ^[1-9][0-9]*$ ]]; then die "SLURM_SMOKE_TIMEOUT must be a positive integer (seconds), got '$TIMEOUT'"; fi
[ -x "$BIN" ] || die "no polymtsp binary at $BIN (build it first: scripts/build.sh)"
[ -f "$SUITE" ] || die "no suite at $SUITE"

install_packages() {
  local missing=()
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  local sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  # The packages' post-install scripts may try to start the system services; without an init
  # system (containers) invoke-rc.d refuses, which is what we want: our daemons are our own.
  $sudo apt-get update -qq || die "apt-get update failed"
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null || die "apt-get install ${missing[*]} failed"
}
install_packages
for tool in munged mungekey munge unmunge slurmctld slurmd sbatch squeue scontrol sinfo python3; do
  command -v "$tool" >/dev/null || die "$tool not found after installing slurm-wlm and munge"
done

tmp=$(mktemp -d /tmp/polymtsp-slurm.XXXXXX)
# munged wants its socket's folders searchable by all; the key itself stays readable by us only.
chmod 711 "$tmp"
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/logs" "$tmp/runs"
chmod 711 "$tmp/munge"
daemon_pids=()
jobid=""
failed=1

# Log tails of the daemons, for a failure's diagnosis.
show_logs() {
  for f in "$tmp"/munged.log "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/logs/*; do
    [ -s "$f" ] || continue
    echo "---- $f (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}

# Stops what this script started: the job (if any), then the daemons by their own pids, newest
# first (slurmd, slurmctld, munged); SIGTERM, then SIGKILL after 10 s. $1: the exit status.
# Output goes to the script's own stdout/stderr (fds 3 and 4), whatever redirection was active
# when a signal arrived.
cleanup() {
  local rc=${1:-$?}
  trap - EXIT INT TERM
  exec 1>&3 2>&4
  if [ -n "$jobid" ] && [ -S "$tmp/munge/munge.socket" ]; then timeout 10 scancel "$jobid" 2>/dev/null || true; fi
  if ((rc != 0 || failed)); then show_logs; fi
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; i--)); do
    local p=${daemon_pids[i]}
    kill -TERM "$p" 2>/dev/null || continue
    for _ in $(seq 100); do
      kill -0 "$p" 2>/dev/null || break
      sleep 0.1
    done
    kill -0 "$p" 2>/dev/null && kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null || true
  done
  if [ "${SLURM_SMOKE_KEEP:-0}" = 1 ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
  exit "$rc"
}
exec 3>&1 4>&2
trap cleanup EXIT
trap 'echo "slurm_smoke: interrupted" >&4; cleanup 130' INT
trap 'echo "slurm_smoke: terminated" >&4; cleanup 143' TERM
# Every daemon runs under a watchdog: should this script die without its trap (SIGKILL), the
# daemons still end after the job's time budget and a margin.
watchdog=(timeout --kill-after=10 $((TIMEOUT + 300)))

# Waits up to $1 seconds for the command "${@:2}" to succeed.
wait_for() {
  local limit=$1
  shift
  local end=$((SECONDS + limit))
  until "$@" >/dev/null 2>&1; do
    ((SECONDS < end)) || return 1
    sleep 0.5
  done
}

# --- munge: a key and a socket of our own
mungekey --create --keyfile="$tmp/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
"${watchdog[@]}" munged -F --force --socket="$tmp/munge/munge.socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/munged.log" \
  >>"$tmp/munged.log" 2>&1 &
daemon_pids+=($!)
wait_for 20 bash -c "munge -S '$tmp/munge/munge.socket' -n | unmunge -S '$tmp/munge/munge.socket'" ||
  die "munged did not answer on $tmp/munge/munge.socket within 20 s"
say "munged up (pid ${daemon_pids[0]})"

# --- slurm.conf: this host as controller and only node, ports that are free now
read -r ctl_port node_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
# The node line from slurmd's own view of the hardware (CPUs, sockets, cores, memory), so that
# slurmd registers without a mismatch.
node_line=$(slurmd -C | head -n 1 | sed 's/^NodeName=[^ ]* //; s/ UpTime=.*//')
[ -n "$node_line" ] || die "slurmd -C printed no node description"
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=polymtsp-smoke
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=3600
NodeName=$host NodeAddr=127.0.0.1 $node_line State=UNKNOWN
PartitionName=smoke Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

"${watchdog[@]}" slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
daemon_pids+=($!)
wait_for 30 scontrol ping || die "slurmctld did not answer on port $ctl_port within 30 s"
"${watchdog[@]}" slurmd -D -f "$SLURM_CONF" -N "$host" >>"$tmp/slurmd.log" 2>&1 &
daemon_pids+=($!)
node_idle() { sinfo -h -n "$host" -o %T | grep -qx idle; }
wait_for 60 node_idle || die "node $host not idle within 60 s (sinfo: $(sinfo -h -o '%T %E' 2>&1 | head -1))"
say "slurmctld (pid ${daemon_pids[1]}, port $ctl_port) and slurmd (pid ${daemon_pids[2]}, port $node_port) up; node $host idle: $node_line"

# --- the documented array job, resized for this suite and machine
jobid=$(sbatch --parsable --chdir="$ROOT" --array="1-$SHARDS" --cpus-per-task=1 --mem=500M --time=30 \
  --output="$tmp/logs/%x-%a.out" \
  --export="ALL,POLYMTSP_BIN=$BIN,POLYMTSP_SUITE=$SUITE,POLYMTSP_OUT=$tmp/runs" \
  "$ROOT/scripts/paper.sbatch") || die "sbatch refused the array job"
jobid=${jobid%%;*}
say "submitted array job $jobid (tasks 1-$SHARDS) of scripts/paper.sbatch over suites/small.json"
start=$SECONDS
job_done() { [ -z "$(squeue -h -j "$jobid" -o %i 2>/dev/null)" ]; }
wait_for "$TIMEOUT" job_done || die "job $jobid not finished within $TIMEOUT s (squeue: $(squeue -h -j "$jobid" -o '%i %T %R' | tr '\n' ';'))"
say "job $jobid finished after $((SECONDS - start)) s"

# "ID STATE EXIT" per task of array job $1 (slurmctld keeps finished jobs for MinJobAge).
task_states() {
  scontrol -o show job "$1" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .* ExitCode=\([0-9:]*\) .*/\1 \2 \3/p' | sort -n
}
# Dies unless the $2 tasks of array job $1 all COMPLETED with exit code 0.
expect_completed() {
  local states
  states=$(task_states "$1")
  say "job $1 tasks (id state exit): $(echo "$states" | paste -sd';' | sed 's/;/; /g')"
  [ "$(echo "$states" | grep -c ' COMPLETED 0:0$')" -eq "$2" ] || die "not every task of job $1 completed with exit code 0"
}
expect_completed "$jobid" "$SHARDS"

# --- every run of the suite exactly once, in the file of its own shard
"$BIN" bench "$SUITE" --list | sed 's/  seed=.*//' | sort >"$tmp/expected"
total=$(wc -l <"$tmp/expected")
for i in $(seq "$SHARDS"); do
  f="$tmp/runs/runs-$i-of-$SHARDS.jsonl"
  [ -f "$f" ] || die "shard $i wrote no $f"
  # Shard I of N runs the runs r (0-based, in --list order) with r mod N = I - 1 (docs/BENCH.md).
  "$BIN" bench "$SUITE" --list | sed 's/  seed=.*//' | awk -v i="$i" -v n="$SHARDS" '(NR - 1) % n == i - 1' |
    sort >"$tmp/expected-$i"
  grep -o '"key":"[^"]*"' "$f" | sed 's/"key":"//; s/"$//' | sort >"$tmp/got-$i"
  cmp -s "$tmp/expected-$i" "$tmp/got-$i" ||
    die "shard $i recorded $(wc -l <"$tmp/got-$i") runs, its slice has $(wc -l <"$tmp/expected-$i"): $(comm -3 "$tmp/expected-$i" "$tmp/got-$i" | head -3 | tr '\n' ' ')"
  say "shard $i/$SHARDS: $(wc -l <"$f") runs in $(basename "$f")"
done
sort -m "$tmp"/got-* >"$tmp/got"
dups=$(uniq -d "$tmp/got" | wc -l)
((dups == 0)) || die "$dups runs recorded more than once: $(uniq -d "$tmp/got" | head -3 | tr '\n' ' ')"
cmp -s "$tmp/expected" "$tmp/got" || die "the shards hold $(wc -l <"$tmp/got") runs, the suite $total"
valid=$(cat "$tmp"/runs/runs-*-of-"$SHARDS".jsonl | grep -c '"valid":true' || true)
((valid == total)) || die "$valid of $total runs are valid"
say "per cell (problem|solver: runs recorded / in the suite):"
cut -d'|' -f1,2 "$tmp/expected" | uniq -c >"$tmp/cells-expected"
cut -d'|' -f1,2 "$tmp/got" | sort | uniq -c >"$tmp/cells-got"
sort -k2 "$tmp/cells-expected" >"$tmp/ce"
sort -k2 "$tmp/cells-got" >"$tmp/cg"
join -1 2 -2 2 "$tmp/ce" "$tmp/cg" | while read -r cell want got; do
  echo "  $cell: $got / $want"
  [ "$got" = "$want" ] || exit 1
done || die "a cell has another run count than the suite"
[ "$(join -1 2 -2 2 "$tmp/ce" "$tmp/cg" | wc -l)" -eq "$(wc -l <"$tmp/ce")" ] || die "a cell of the suite has no runs"

# --- a resubmitted task (docs/BENCH.md: rerunning a task with the same index resumes it) runs
# nothing again. Its array has one task, so the shard count is given (POLYMTSP_SHARDS).
before=$(md5sum <"$tmp/runs/runs-2-of-$SHARDS.jsonl")
jobid=$(sbatch --parsable --chdir="$ROOT" --array=2 --cpus-per-task=1 --mem=500M --time=10 \
  --output="$tmp/logs/resubmitted-%a.out" \
  --export="ALL,POLYMTSP_BIN=$BIN,POLYMTSP_SUITE=$SUITE,POLYMTSP_OUT=$tmp/runs,POLYMTSP_SHARDS=$SHARDS" \
  "$ROOT/scripts/paper.sbatch") || die "sbatch refused the resubmitted task"
jobid=${jobid%%;*}
wait_for "$TIMEOUT" job_done || die "resubmitted job $jobid not finished within $TIMEOUT s"
expect_completed "$jobid" 1
grep -q "shard 2/$SHARDS: 0 to do" "$tmp/logs/resubmitted-2.out" ||
  die "the resubmitted task 2 did not skip its recorded runs: $(head -n 2 "$tmp/logs/resubmitted-2.out")"
[ "$(md5sum <"$tmp/runs/runs-2-of-$SHARDS.jsonl")" = "$before" ] || die "the resubmitted task 2 changed runs-2-of-$SHARDS.jsonl"
say "resubmitted task 2 (job $jobid): $(grep -m1 'runs in all' "$tmp/logs/resubmitted-2.out")"

# --- the merge
"$BIN" bench-report "$tmp/runs" --out "$tmp/report" --no-pictures >"$tmp/report.log" 2>&1 ||
  die "bench-report failed: $(tail -n 3 "$tmp/report.log")"
if grep -qiE 'missing|duplicate|warning' "$tmp/report.log"; then die "bench-report warns: $(grep -iE 'missing|duplicate|warning' "$tmp/report.log" | head -3)"; fi
[ -s "$tmp/report/REPORT.md" ] || die "bench-report wrote no REPORT.md"
say "bench-report merged $total runs from $SHARDS shards: $(head -n 1 "$tmp/report.log")"
say "OK: $total runs of suites/small.json, each exactly once, over $SHARDS Slurm array tasks ($SECONDS s in all)"
failed=0
