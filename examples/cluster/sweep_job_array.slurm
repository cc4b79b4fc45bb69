#!/bin/bash
# A sweep as a Slurm job array: task i of n runs `enskog sweep --shard i/n`, all into one
# output directory on a shared file system. The task that finishes last leaves the
# complete results.csv (the same as a serial sweep's); resubmitting skips finished points.
#   sbatch --array=0-7 examples/cluster/sweep_job_array.slurm examples/sweep_restitution.toml
#SBATCH --job-name=enskog-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
set -euo pipefail
sweep=${1:?usage: sbatch --array=0-(n-1) sweep_job_array.slurm SWEEP.toml [OUT]}
out=${2:-out/$(basename "$sweep" .toml)}
exec build/release/enskog sweep "$sweep" --out "$out" --quiet \
  --shard "${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}" --parallel "${SLURM_CPUS_PER_TASK:-1}"
