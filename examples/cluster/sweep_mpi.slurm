#!/bin/bash
# A sweep over MPI ranks: rank r runs the points whose index is r modulo R, with the
# node's cores shared among its ranks; rank 0 gathers every rank's outcomes over MPI and
# writes results.csv. The output directory must be on a file system all nodes see.
#   sbatch examples/cluster/sweep_mpi.slurm examples/sweep_restitution.toml
#SBATCH --job-name=enskog-sweep-mpi
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=8
#SBATCH --time=02:00:00
set -euo pipefail
sweep=${1:?usage: sbatch sweep_mpi.slurm SWEEP.toml [OUT]}
out=${2:-out/$(basename "$sweep" .toml)}
exec mpirun build/release/enskog sweep "$sweep" --out "$out" --quiet
