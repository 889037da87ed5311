#pragma once
// The state of the gas (detonation products or bubble gas: phase == gas) as a whole: its volume
// V = Σ m/ρ, the volume-weighted mean pressure Σ p V / Σ V, the centroid Σ x V / Σ V — what the
// transition criterion (thesis §2.6) and the bubble diagnostics read. Sums in global-id order
// (decomp/ordered_sum.hpp): the same bits on any number of ranks.
#include <mpi.h>

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.hpp"
#include "core/particles.hpp"
#include "decomp/ordered_sum.hpp"

namespace uwx {

struct GasState {
  std::uint64_t count = 0;           ///< gas particles
  double volume = 0.0;               ///< Σ m/ρ [m^D]
  double mean_pressure = 0.0;        ///< Σ p V / Σ V [Pa] (0 without gas)
  std::array<double, 3> centroid{};  ///< Σ x V / Σ V [m] (0 without gas)
};

/// Collective over `comm`; the owned particles of `ps` only. A 1D cylinder or sphere weighs each
/// particle by its shell (V = Σ 4π r² m/ρ; the centroid is then the centre, 0). `gas` picks the
/// particles (every gas by default).
template <int D>
GasState measure_gas(const ParticleSet<D>& ps, MPI_Comm comm, Geometry geometry = Geometry::planar,
                     BubbleGas gas = {}) {
  constexpr int K = 2 + D;  // V, p V, x V
  std::vector<IdValues<K>> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    if (!gas(ps.phase[i], ps.mat[i])) continue;
    IdValues<K> e{ps.id[i], {}};
    const double v = ps.m[i] / ps.rho[i] * shell_measure(geometry, ps.x[i][0]);
    e.v[0] = v;
    e.v[1] = ps.p[i] * v;
    if (geometry == Geometry::planar)
      for (int d = 0; d < D; ++d) e.v[2 + d] = ps.x[i][d] * v;
    mine.push_back(e);
  }
  unsigned long long n = mine.size();
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  const std::array<double, K> s = ordered_sum<K>(std::move(mine), comm);
  GasState g;
  g.count = n;
  g.volume = s[0];
  if (s[0] > 0) {
    g.mean_pressure = s[1] / s[0];
    for (int d = 0; d < D; ++d) g.centroid[d] = s[2 + d] / s[0];
  }
  return g;
}

}  // namespace uwx
