#!/usr/bin/env bash
# One shard of a suite per array task: sbatch --array=0-(N-1) shard.sbatch SUITE OUT ARGS...
# Runs `invdrive run SUITE --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT --resume
# --out OUT/shard-I ARGS...` (ARGS: --planner, --weights, --loop-config, ...). Resubmitting the
# same array skips every run already written with the same provenance.
#SBATCH --job-name=invdrive-shard
#SBATCH --cpus-per-task=2
#SBATCH --output=%x-%A_%a.out
set -euo pipefail
suite="$1" out="$2"
shift 2
# sbatch runs a copy of this script, so the binary comes from the environment (submit exports
# it) or the submit folder's build.
INVDRIVE="${INVDRIVE:-$SLURM_SUBMIT_DIR/build/tools/invdrive}"
i="$SLURM_ARRAY_TASK_ID" n="${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX + 1))}"
mode="${INVDRIVE_MODE:-run}"  # run, or dataset for dataset collection
rc=0
"$INVDRIVE" "$mode" "$suite" --shard "$i/$n" --resume --workers "${SLURM_CPUS_PER_TASK:-1}" \
    --out "$out/shard-$i" "$@" || rc=$?
# Exit 1 means the shard finished with failed runs (recorded in its results): not a job failure.
[ "$rc" -le 1 ] || exit "$rc"
