#!/usr/bin/env bash
# An experiment plan as a Slurm job array: array task k runs shard k/SHARDS of every run into
# OUT/shard-k; the last shard to finish merges them with `rrtbench table` into OUT/merged.
#
#   sbatch --array=1-SHARDS [sbatch options] scripts/slurm/reproduce.sbatch PLAN SHARDS OUT [REPRODUCE_OPTIONS...]
#
#   mkdir -p results/slurm/paper
#   sbatch --array=1-8 --partition=short --time=00:30:00 --mem=1G --cpus-per-task=4 \
#     --output=results/slurm/paper/%A_%a.log \
#     scripts/slurm/reproduce.sbatch scenarios/experiments/paper.json 8 results/slurm/paper
#
# Submit from the repository root after `make build` (the binary is build/runner/rrtbench; set
# EXE to use another). Paths are relative to the submission directory, which must be on a
# filesystem every node sees.
#
# Requests. The #SBATCH lines below are defaults for a small cluster; options given to sbatch
# override them. --cpus-per-task sets each shard's --jobs (one core when it is not given; results
# do not depend on it), so --jobs is not among REPRODUCE_OPTIONS. The paper's plan takes about 25
# CPU-seconds on one machine (each shard also repeats the collection, about 3 s) and under 100 MB
# a shard, so --time and --mem are generous; on a cluster whose partitions allow less, lower them,
# or the array stays pending (squeue's reason says why: PartitionTimeLimit, PartitionConfig).
#
# Where results land. OUT/shard-k is a complete reproduce directory for shard k (its own
# runs.journal.csv, distributions and tables of its 1/SHARDS of the runs); OUT/shard-k.done marks
# it finished; OUT/merged holds the merged tables, exactly those of one `rrtbench reproduce`
# of the whole plan (apart from the time column).
#
# Resubmitting. Give the same PLAN, SHARDS and OUT, and only the failed indices: a shard resumes
# from its journal (finished runs are not redone), and the last one to finish merges.
#   sbatch --array=3,5 [the same options] scripts/slurm/reproduce.sbatch PLAN 8 OUT
# The indices still missing are the k without OUT/shard-k.done (each task's log names them).
# Every shard computes the collection (Algorithm 1) itself; it is deterministic, so all shards
# hold the same distributions, and `rrtbench table` checks that they do.
#SBATCH --job-name=rrtbench
#SBATCH --time=02:00:00
#SBATCH --mem=1G
set -euo pipefail

usage="usage: sbatch --array=1-SHARDS scripts/slurm/reproduce.sbatch PLAN SHARDS OUT [REPRODUCE_OPTIONS...]"
[[ $# -ge 3 ]] || { echo "reproduce.sbatch: needs PLAN, SHARDS and OUT; $usage" >&2; exit 2; }
PLAN=$1
N=$2
OUT=$3
shift 3
EXE=${EXE:-build/runner/rrtbench}
K=${SLURM_ARRAY_TASK_ID:-}
[[ -n "$K" ]] || { echo "reproduce.sbatch: not an array task (SLURM_ARRAY_TASK_ID is unset); $usage" >&2; exit 2; }
[[ "$N" =~ ^[1-9][0-9]*$ ]] || { echo "reproduce.sbatch: SHARDS must be a positive integer, got '$N'; $usage" >&2; exit 2; }
if ((K < 1 || K > N)); then
  echo "reproduce.sbatch: array index $K is outside 1-$N (SHARDS is $N): submit with --array=1-$N" >&2
  exit 2
fi
[[ -x "$EXE" ]] || { echo "reproduce.sbatch: $EXE is not an executable (run make build, or set EXE)" >&2; exit 2; }
for option in "$@"; do
  case "$option" in
    --jobs | --jobs=* | --shard | --shard=* | --out | --out=* | --plan | --plan=*)
      echo "reproduce.sbatch: $option is set by the script (--jobs from --cpus-per-task; --shard, --out and --plan" \
        "from the array index, SHARDS, OUT and PLAN): leave it out of REPRODUCE_OPTIONS" >&2
      exit 2 ;;
  esac
done

mkdir -p "$OUT"
"$EXE" reproduce --plan "$PLAN" --jobs "${SLURM_CPUS_PER_TASK:-1}" --shard "$K/$N" --out "$OUT/shard-$K" "$@"
touch "$OUT/shard-$K.done"

missing=()
for ((i = 1; i <= N; i++)); do [[ -e "$OUT/shard-$i.done" ]] || missing+=("$i"); done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "shard $K/$N done; still to finish: $(IFS=,; echo "${missing[*]}")"
  exit 0
fi
# Every shard is done: one task merges. The lock is a directory (mkdir is atomic, also on NFS)
# holding the merging job's id. A merge that fails frees it, so resubmitting any index merges
# again; a lock left by a job that was killed while merging is taken over once squeue no longer
# shows that job.
lock="$OUT/.merging"
me="${SLURM_JOB_ID:-$$}"
if ! mkdir "$lock" 2>/dev/null; then
  holder=""
  for _ in 1 2 3 4 5; do  # (the job that made the lock may not have written its id yet)
    holder=$(cat "$lock/job" 2>/dev/null || true)
    [[ -n "$holder" ]] && break
    sleep 1
  done
  if [[ -n "$holder" ]] && squeue -h -j "$holder" 2>/dev/null | grep -q .; then
    echo "shard $K/$N done; job $holder is merging the shards"
    exit 0
  fi
  echo "reproduce.sbatch: taking over the merge lock $lock of job ${holder:-unknown}, which is no longer running"
  rm -rf "$lock"
  mkdir "$lock" || { echo "reproduce.sbatch: cannot take $lock; remove it and resubmit any index" >&2; exit 1; }
fi
echo "$me" >"$lock/job"
shards=()
for ((i = 1; i <= N; i++)); do shards+=("$OUT/shard-$i"); done
if ! "$EXE" table "${shards[@]}" --out "$OUT/merged"; then
  rm -rf "$lock"
  exit 1
fi
rm -rf "$lock"
echo "merged $N shards into $OUT/merged"
