#pragma once
// The largest pressure over all ranks and where it is (the pressure front of a 1D detonation
// or shock): ties go to the smallest global id, so the answer does not depend on the ranks.
#include <mpi.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "core/particles.hpp"

namespace uwx {

template <int D>
struct PressurePeak {
  double p = -std::numeric_limits<double>::infinity();  ///< [Pa]
  Vec<D> x = Vec<D>::Zero();                            ///< position of that particle [m]
  std::uint64_t id = 0;
};

/// Over the owned particles with material index `mat` (all materials when mat < 0).
template <int D>
PressurePeak<D> measure_pressure_peak(const ParticleSet<D>& ps, MPI_Comm comm, int mat = -1) {
  PressurePeak<D> best;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    if (mat >= 0 && ps.mat[i] != mat) continue;
    if (ps.p[i] > best.p || (ps.p[i] == best.p && ps.id[i] < best.id)) {
      best.p = ps.p[i];
      best.x = ps.x[i];
      best.id = ps.id[i];
    }
  }
  int size = 1;
  MPI_Comm_size(comm, &size);
  if (size == 1) return best;
  // Gather every rank's candidate and pick the same one everywhere.
  double mine[D + 2];
  mine[0] = best.p;
  mine[1] = static_cast<double>(best.id);
  for (int d = 0; d < D; ++d) mine[2 + d] = best.x[d];
  std::vector<double> all(static_cast<std::size_t>(size) * (D + 2));
  MPI_Allgather(mine, D + 2, MPI_DOUBLE, all.data(), D + 2, MPI_DOUBLE, comm);
  PressurePeak<D> g;
  for (int r = 0; r < size; ++r) {
    const double* q = all.data() + static_cast<std::size_t>(r) * (D + 2);
    const auto id = static_cast<std::uint64_t>(q[1]);
    if (q[0] > g.p || (q[0] == g.p && id < g.id)) {
      g.p = q[0];
      g.id = id;
      for (int d = 0; d < D; ++d) g.x[d] = q[2 + d];
    }
  }
  return g;
}

}  // namespace uwx
