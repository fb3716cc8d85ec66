#!/usr/bin/env bash
# Runs a collbing sweep on a Slurm cluster as a job array: task I of N runs shard I/N of the
# sweep (`collbing batch --shard I/N`) into its own CSV, and a last job merges the shards.
# Every node runs the same binary; the shard split is deterministic, so the merged file equals
# the sweep run on one machine, row for row (wall_seconds aside). Documented in
# docs/experiments.md.
#
# Submit (array and a merge job that waits for it), from the repository root:
#   tools/slurm-sweep.sh submit 16 configs/experiments/seed-design.xml results/seed-design
# or submit the array yourself and merge later:
#   sbatch --array=1-16 tools/slurm-sweep.sh configs/experiments/seed-design.xml results/seed-design
#   build/apps/collbing merge results/seed-design/shard-*.csv -o results/seed-design.csv
#
# Environment: COLLBING (default build/apps/collbing; every node must reach the same path),
# extra `collbing batch` options after the output folder (e.g. --seeds 100). A task that is
# requeued or rerun resumes its shard file. For `submit`: SWEEP_CPUS sets the CPUs per array
# task (default: the header's 4), SWEEP_SBATCH_OPTIONS adds sbatch options to both jobs (e.g.
# "--partition=short --account=proj42"), and sbatch's own SBATCH_PARTITION, SBATCH_ACCOUNT,
# SBATCH_QOS, SBATCH_TIMELIMIT and SBATCH_MEM_PER_CPU work as usual. The array tasks write their
# logs into OUTDIR. tools/test-slurm.sh runs `submit` against a real single-node Slurm.
#SBATCH --job-name=collbing-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=500M
#SBATCH --time=02:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

COLLBING=${COLLBING:-build/apps/collbing}

usage() {
  cat >&2 <<'EOF'
usage: tools/slurm-sweep.sh submit N EXPERIMENT.xml OUTDIR [batch options...]
       sbatch --array=1-N tools/slurm-sweep.sh EXPERIMENT.xml OUTDIR [batch options...]
EOF
  exit 2
}

if [[ "${1:-}" == "submit" ]]; then
  [[ $# -ge 4 ]] || usage
  shards=$2 experiment=$3 outdir=$4
  shift 4
  [[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "N must be a positive whole number" >&2; exit 2; }
  [[ -x "$COLLBING" ]] || { echo "$COLLBING is not built (or set COLLBING)" >&2; exit 2; }
  [[ -f "$experiment" ]] || { echo "$experiment: no such experiment file" >&2; exit 2; }
  # Absolute paths: the jobs may start in another folder than this one (sbatch --chdir).
  COLLBING=$(realpath "$COLLBING") experiment=$(realpath "$experiment")
  outdir=$(realpath -m "$outdir")
  # Check the sweep before queueing anything: bad input fails here, not on the nodes.
  "$COLLBING" batch "$experiment" --dry-run "$@" >/dev/null
  site=()
  read -ra site <<<"${SWEEP_SBATCH_OPTIONS:-}"
  cpus=()
  if [[ -n "${SWEEP_CPUS:-}" ]]; then
    [[ "$SWEEP_CPUS" =~ ^[1-9][0-9]*$ ]] ||
      { echo "SWEEP_CPUS must be a positive whole number" >&2; exit 2; }
    cpus=(--cpus-per-task="$SWEEP_CPUS")
  fi
  mkdir -p "$outdir"
  array=$(sbatch --parsable --array="1-$shards" "${cpus[@]}" "${site[@]}" \
                 --output="$outdir/slurm-%A_%a.out" --export=ALL,COLLBING="$COLLBING" \
                 "$0" "$experiment" "$outdir" "$@")
  array=${array%%;*}
  printf -v merge_command '%q merge %q/shard-*-of-%d.csv -o %q' \
    "$COLLBING" "$outdir" "$shards" "$outdir.csv"
  merge=$(sbatch --parsable --dependency="afterok:$array" --job-name=collbing-merge "${site[@]}" \
                 --output="$outdir/merge-%j.out" --wrap="$merge_command")
  merge=${merge%%;*}
  echo "submitted array job $array ($shards shards into $outdir/) and merge job $merge ($outdir.csv)"
  # A request the partition can never satisfy stays pending forever: say so now.
  reason=$(squeue --noheader --jobs="$array" --format=%r 2>/dev/null | head -n 1 || true)
  case "$reason" in
    PartitionConfig | PartitionNodeLimit | PartitionTimeLimit | BadConstraints)
      echo "warning: array job $array is pending ($reason): it asks for more than the partition" \
           "has (CPUs per task: SWEEP_CPUS; time: SBATCH_TIMELIMIT). To withdraw it:" \
           "scancel $array $merge" >&2 ;;
  esac
  exit 0
fi

[[ $# -ge 2 ]] || usage
experiment=$1 outdir=$2
shift 2
index=${SLURM_ARRAY_TASK_ID:?not a job array task: submit with sbatch --array=1-N (see the header)}
count=${SLURM_ARRAY_TASK_COUNT:-${SLURM_ARRAY_TASK_MAX:?not a job array task: submit with sbatch --array=1-N}}
if [[ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 || "${SLURM_ARRAY_TASK_MAX:-$count}" != "$count" ]]; then
  echo "the array must be 1-N without gaps (shards are numbered 1..N)" >&2
  exit 2
fi
mkdir -p "$outdir"
exec "$COLLBING" batch "$experiment" --shard "$index/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$outdir/shard-$index-of-$count.csv" --resume --progress lines "$@"
