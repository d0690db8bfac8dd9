#!/usr/bin/env bash
# The paper's plan as a Slurm job array: task k of N runs shard k/N of every run into its own
# directory; the last array task to finish merges the shards with `rrtbench table`.
#
#   sbatch --array=1-8 scripts/slurm/reproduce.sbatch            # 8 shards
#   PLAN=scenarios/experiments/quick.json TRIALS=4 sbatch --array=1-4 scripts/slurm/reproduce.sbatch
#
# Run from the repository root after `make build` (the binary is build/runner/rrtbench). Every
# shard computes the collection (Algorithm 1) itself; it is deterministic, so all shards hold
# the same distributions and `rrtbench table` checks that they do. A shard that was cut short
# resumes when resubmitted with the same array index.
#SBATCH --job-name=rrtbench
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --output=results/slurm/%A_%a.log
set -euo pipefail

EXE=${EXE:-build/runner/rrtbench}
PLAN=${PLAN:-scenarios/experiments/paper.json}
OUT=${OUT:-results/slurm/${SLURM_ARRAY_JOB_ID:?run with sbatch --array}}
K=${SLURM_ARRAY_TASK_ID:?run with sbatch --array}
N=${SLURM_ARRAY_TASK_COUNT:?run with sbatch --array}
TRIALS_ARG=()
[[ -n "${TRIALS:-}" ]] && TRIALS_ARG=(--trials "$TRIALS")

mkdir -p "$OUT"
"$EXE" reproduce --plan "$PLAN" "${TRIALS_ARG[@]}" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$K/$N" --out "$OUT/shard-$K"
touch "$OUT/shard-$K.done"

# The last shard to finish merges (a lock makes sure only one does).
done_count=$(ls "$OUT"/shard-*.done 2>/dev/null | wc -l)
if [[ "$done_count" -eq "$N" ]] && mkdir "$OUT/.merging" 2>/dev/null; then
  shards=()
  for ((i = 1; i <= N; i++)); do shards+=("$OUT/shard-$i"); done
  "$EXE" table "${shards[@]}" --out "$OUT/merged"
  echo "merged $N shards into $OUT/merged"
fi
