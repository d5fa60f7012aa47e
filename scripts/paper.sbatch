#!/bin/bash
# Slurm array for the paper suite (docs/BENCH.md): 16 tasks, each resumes its own shard into one
# folder. Each task writes only runs-I-of-16.jsonl and holds an flock on it, so a resubmitted task
# skips what its predecessor recorded and is refused (exit 2) while that one still runs.
#SBATCH --job-name=polymtsp-paper
#SBATCH --array=1-16
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=04:00:00
#SBATCH --output=logs/%x-%a.out
# Slurm opens that file before the task starts and fails the task when logs/ is missing: create
# it first (mkdir -p logs) in the folder you submit from.
# POLYMTSP_BIN, POLYMTSP_SUITE and POLYMTSP_OUT (sbatch --export) run another suite the same way
# (scripts/slurm_smoke.sh: suites/small.json on a one-node cluster). The shard count N is the
# array's task count; resubmitting some tasks alone needs it given, since their array is smaller:
#   sbatch --array=5,9 --export=ALL,POLYMTSP_SHARDS=16 scripts/paper.sbatch
set -euo pipefail
srun "${POLYMTSP_BIN:-build/polymtsp}" bench "${POLYMTSP_SUITE:-suites/paper.json}" --out "${POLYMTSP_OUT:-runs/paper}" \
     --shard "${SLURM_ARRAY_TASK_ID}/${POLYMTSP_SHARDS:-${SLURM_ARRAY_TASK_COUNT}}" \
     --jobs "${SLURM_CPUS_PER_TASK}" --resume
