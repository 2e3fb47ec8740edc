#!/usr/bin/env bash
# Merges the shards of one array: sbatch --dependency=afterany:ARRAY_JOB merge.sbatch OUT N.
# Writes OUT/merged (results.json, results.csv, report.md, or a dataset's index.json and shards);
# exits 2 naming any shard run that is missing or duplicated.
#SBATCH --job-name=invdrive-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=%x-%j.out
set -euo pipefail
out="$1" n="$2"
INVDRIVE="${INVDRIVE:-$SLURM_SUBMIT_DIR/build/tools/invdrive}"
dirs=()
for ((i = 0; i < n; ++i)); do dirs+=("$out/shard-$i"); done
exec "$INVDRIVE" merge "${dirs[@]}" --out "$out/merged"
