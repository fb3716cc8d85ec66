#!/usr/bin/env bash
# Tests tools/slurm-sweep.sh against a real Slurm controller (issue 18). Starts a single-node
# Slurm on this machine (munged, slurmctld and slurmd from Debian's munge and slurm-wlm, run
# directly, no systemd), with this host as the controller and its only node (CPUs=2), all
# state, spool, sockets and logs in a temporary folder. Then it submits
#   tools/slurm-sweep.sh submit 4 configs/experiments/smoke.xml OUT
# waits (bounded) for the array and the merge job, and checks that the merged CSV equals a
# single-machine `collbing batch` of the same sweep row for row, wall_seconds aside. The
# daemons it started are always stopped, also on failure or Ctrl-C.
#
#   tools/test-slurm.sh                  from anywhere; uses build/apps/collbing
#   COLLBING=path/to/collbing tools/test-slurm.sh
#
# Needs root (slurmd runs jobs as their owner) and the packages of tools/setup-debian.sh.
# SLURM_TEST_TIMEOUT (seconds, default 600) bounds the wait for the jobs; SLURM_TEST_KEEP=1
# keeps the temporary folder (logs, CSVs) for a look after a failure. Exit status: 0 when the
# CSVs agree, 1 when the test fails, 2 when it cannot run here.
set -euo pipefail
cd "$(dirname "$0")/.."

COLLBING=$(realpath -m "${COLLBING:-build/apps/collbing}")
timeout_s=${SLURM_TEST_TIMEOUT:-600}
experiment=configs/experiments/smoke.xml
shards=4

say() { echo "test-slurm: $*"; }
fail() { say "FAILED: $*" >&2; exit 1; }
cannot() { say "cannot run: $*" >&2; exit 2; }

[[ $(id -u) == 0 ]] || cannot "run as root: slurmd starts the jobs as their owner"
[[ -x "$COLLBING" ]] || cannot "$COLLBING is not built (cmake --build build --target collbing)"
for tool in munged slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$tool" >/dev/null || cannot "$tool is missing: run tools/setup-debian.sh"
done

tmp=$(mktemp -d /tmp/collbing-slurm-test.XXXXXX)
pids=()      # munged, slurmctld, slurmd, in start order
ctld_up=0    # slurmctld answered: jobs may exist

cleanup() {
  local rc=$?
  set +e
  trap - EXIT INT TERM
  if ((ctld_up)); then
    # Jobs first, so that no job step outlives its slurmd.
    timeout 10 scancel --quiet --full --user=root 2>/dev/null
    for _ in $(seq 1 30); do
      [[ -z $(timeout 5 squeue --noheader 2>/dev/null) ]] && break
      sleep 1
    done
  fi
  local i pid
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    kill "${pids[i]}" 2>/dev/null
  done
  # Job steps of this cluster (and nothing else): their environment names this slurm.conf.
  for pid in $(grep -lx slurmstepd /proc/[0-9]*/comm 2>/dev/null | cut -d/ -f3); do
    if tr '\0' '\n' 2>/dev/null <"/proc/$pid/environ" | grep -qxF "SLURM_CONF=$SLURM_CONF"; then
      say "stopping job step process $pid" >&2
      kill -KILL "$pid" 2>/dev/null
    fi
  done
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    for _ in $(seq 1 50); do
      kill -0 "${pids[i]}" 2>/dev/null || break
      sleep 0.2
    done
    if kill -0 "${pids[i]}" 2>/dev/null; then
      say "process ${pids[i]} did not stop on SIGTERM; killing it" >&2
      kill -KILL "${pids[i]}" 2>/dev/null
    fi
    wait "${pids[i]}" 2>/dev/null
  done
  if ((rc != 0)); then
    for log in "$tmp"/log/*.log; do
      [[ -s "$log" ]] || continue
      echo "---- last lines of $log" >&2
      tail -n 25 "$log" >&2
    done
  fi
  if [[ "${SLURM_TEST_KEEP:-0}" == 1 ]]; then
    say "kept $tmp"
  else
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'say "interrupted" >&2; exit 130' INT TERM

# A TCP port at or above $1 that nothing on this host listens on (bash's /dev/tcp: no ss needed).
free_port() {
  local port=$1
  while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do
    port=$((port + 1))
  done
  echo "$port"
}

# waits up to $1 seconds for the command after it to succeed
wait_for() {
  local limit=$1
  shift
  local start=$SECONDS
  until "$@" >/dev/null 2>&1; do
    ((SECONDS - start < limit)) || return 1
    sleep 0.5
  done
}

mkdir -p "$tmp"/{munge,socket,state,spool,log,run}
# munged wants its key private and the folders on the way to its socket searchable by all.
chmod 711 "$tmp" "$tmp/socket"
chmod 700 "$tmp/munge"

# --- munge: its own key and socket, so that nothing of the machine's munge is used or touched.
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/socket/munge.socket
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" \
  --seed-file="$tmp/munge/munged.seed" >>"$tmp/log/munged.log" 2>&1 &
pids+=($!)
wait_for 10 test -S "$socket" || fail "munged did not start"

# --- slurm.conf: this host is the controller and the only node, in partition "sweeps".
node=$(hostname -s)
memory=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
ctld_port=$(free_port 16817)
slurmd_port=$(free_port $((ctld_port + 1)))
export SLURM_CONF=$tmp/slurm.conf
: >"$tmp/plugstack.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=collbing-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
PlugStackConfig=$tmp/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
DependencyParameters=kill_invalid_depend
ReturnToService=2
MinJobAge=600
KillWait=5
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 CPUs=2 RealMemory=$memory State=UNKNOWN
PartitionName=sweeps Nodes=$node Default=NO MaxTime=INFINITE State=UP
EOF

slurmctld -D -f "$SLURM_CONF" >>"$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
wait_for 30 scontrol ping || fail "slurmctld did not answer"
ctld_up=1
slurmd -D -f "$SLURM_CONF" -N "$node" >>"$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
node_idle() { sinfo --noheader --nodes="$node" --format=%t | grep -qx idle; }
wait_for 60 node_idle || fail "node $node did not become idle: $(sinfo --noheader 2>&1)"
say "single-node Slurm up: $node, controller port $ctld_port, $tmp"

# --- the sweep on the cluster
out=$tmp/out
# As a site would: the node has 2 CPUs, fewer than the script's default of 4 per task, and the
# cluster has no default partition, so a job without --partition is refused.
submitted=$(SWEEP_CPUS=2 SWEEP_SBATCH_OPTIONS="--partition=sweeps" \
  tools/slurm-sweep.sh submit "$shards" "$experiment" "$out" 2>&1) ||
  fail "submit: $submitted"
say "$submitted"
[[ $submitted =~ array\ job\ ([0-9]+).*merge\ job\ ([0-9]+) ]] || fail "no job ids in: $submitted"
array_job=${BASH_REMATCH[1]}
merge_job=${BASH_REMATCH[2]}

# --- the same sweep on this machine, while the cluster works
"$COLLBING" batch "$experiment" --out "$tmp/whole.csv" --jobs 1 --progress none \
  >"$tmp/log/batch.log" 2>&1 || fail "collbing batch on this machine: $(cat "$tmp/log/batch.log")"

start=$SECONDS
while queue=$(squeue --noheader --jobs="$array_job,$merge_job" --format="%i %T %r" 2>&1) &&
  [[ -n $queue ]]; do
  # Pending for a reason that never clears: fail now instead of at the time limit.
  if grep -qE ' PENDING (PartitionConfig|PartitionNodeLimit|PartitionTimeLimit|BadConstraints|DependencyNeverSatisfied|launch_failed_requeued_held|JobHeldAdmin)$' <<<"$queue"; then
    fail "a job cannot start: $queue"
  fi
  ((SECONDS - start < timeout_s)) || fail "jobs still queued after ${timeout_s}s: $queue"
  sleep 1
done
say "array and merge jobs left the queue after $((SECONDS - start)) s"

# Every array task and the merge job must have completed with exit code 0.
field() { { grep -oE "(^| )$1=[^ ]*" <<<"$2" || true; } | head -n 1 | cut -d= -f2; }
records=$(scontrol --oneliner show job "$array_job"; scontrol --oneliner show job "$merge_job")
tasks=0 checked=0
while read -r record; do
  [[ -n $record ]] || continue
  task=$(field ArrayTaskId "$record")
  state=$(field JobState "$record")
  code=$(field ExitCode "$record")
  if [[ -n $task ]]; then
    name="array task ${array_job}_$task" log=$out/slurm-${array_job}_$task.out
    tasks=$((tasks + 1))
  else
    name="merge job $merge_job" log=$(ls "$out"/merge-*.out 2>/dev/null | head -n 1)
  fi
  if [[ $state != COMPLETED || $code != 0:0 ]]; then
    [[ -f $log ]] && tail -n 20 "$log" >&2
    fail "$name ended $state (exit code $code)"
  fi
  checked=$((checked + 1))
done <<<"$records"
((tasks == shards && checked == shards + 1)) ||
  fail "expected $shards array tasks and a merge job, found: $records"

# --- the comparison: every column but wall_seconds, row for row
[[ -f "$out.csv" ]] || fail "the merge job wrote no $out.csv"
for i in $(seq 1 "$shards"); do
  [[ -s "$out/shard-$i-of-$shards.csv" ]] || fail "shard $i wrote no $out/shard-$i-of-$shards.csv"
done
without_wall() {
  awk -F, -v OFS=, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_seconds") w = i }
                    { if (w) $w = ""; print }' "$1"
}
if ! diff <(without_wall "$tmp/whole.csv") <(without_wall "$out.csv") >"$tmp/diff.txt"; then
  cat "$tmp/diff.txt" >&2
  fail "the merged CSV differs from the single-machine sweep"
fi
rows=$(($(wc -l <"$out.csv") - 1))
expected=$("$COLLBING" batch "$experiment" --dry-run | tail -n +2 | wc -l)
((rows == expected)) || fail "$out.csv has $rows rows, the sweep has $expected runs"
say "PASSED: $shards array tasks and the merge job completed; $out.csv equals the single-machine" \
  "sweep row for row ($rows rows, wall_seconds aside)"
