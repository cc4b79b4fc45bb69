// `mpirun -np R enskog sweep SWEEP.toml`: the ranks split the sweep's points as shards
// (rank r runs the points whose index is r modulo R, beside the others in one output
// directory that every rank sees), and rank 0 gathers every rank's outcomes over MPI and
// writes results.csv. MPI is initialised only when the process was started by an MPI
// launcher, so a plain `enskog` never touches it.
#pragma once

#include "enskog/sweep/sweep_runner.hpp"
#include "enskog/sweep/sweep_spec.hpp"

namespace enskog::cli {

// Whether an MPI launcher (mpirun, mpiexec, srun) started this process, from the
// environment it sets (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_RANK).
bool launched_by_mpi();

// Runs the sweep over the MPI ranks; returns the exit status, the same on every rank.
// Throws enskog::Error where this enskog was built without MPI (-DENSKOG_MPI=OFF).
int run_mpi_sweep(const SweepSpec& spec, SweepOptions options);

}  // namespace enskog::cli
