#pragma once
// A stage too small to share: run on rank 0 of the communicator alone while the other ranks wait
// without spinning. A 1D case (the explosion's shock stage: 4,000 shells) costs a few ms a step;
// shared, its halo exchange is several times its compute, and ranks that poll for messages take
// the cores the one with work needs. Its results are those of a run on any rank count (bitwise).
#include <mpi.h>

#include <functional>

#include "stage/simulation.hpp"

namespace uwx {

/// Runs `body` on a communicator of rank 0 of `comm` alone; the others wait (a sleeping poll of
/// MPI_Ibarrier). Every rank returns the summary's stopped_by_signal, particles, steps, t_end,
/// xmf_path, checkpoint and transition (rank 0 the whole summary), and an exception of the body
/// is thrown on every rank: a ConfigError or StateError as such (reported once), others as
/// std::runtime_error. Collective on `comm`.
RunSummary run_on_rank_zero(MPI_Comm comm, const std::function<RunSummary(MPI_Comm)>& body);

/// Blocks until every rank of `comm` has called it, sleeping between looks instead of polling
/// (MPI_Barrier spins a core where Open MPI busy-waits). Collective on `comm`.
void wait_for_all_ranks(MPI_Comm comm);

}  // namespace uwx
