#pragma once
// Particles on the wrong side of a liquid-gas interface: the interface is the zero level of a
// signed distance phi(x), positive on the gas side; a gas particle with phi < -margin lies in the
// liquid, a liquid particle with phi > margin in the gas. Flat interface at height y0:
// phi = y - y0; a bubble of radius R about c: phi = R - |x - c|.
#include <mpi.h>

#include <cstdint>

#include "core/particles.hpp"

namespace uwx {

struct Penetration {
  std::uint64_t gas_in_liquid = 0;  ///< gas particles with phi < -margin
  std::uint64_t liquid_in_gas = 0;  ///< liquid particles with phi > margin
  std::uint64_t total() const { return gas_in_liquid + liquid_in_gas; }
};

/// Collective over `comm`, the owned particles only. Phase::gas is the gas, every other phase
/// the liquid.
template <int D, class Phi>
Penetration count_penetration(const ParticleSet<D>& ps, const Phi& phi, double margin,
                              MPI_Comm comm) {
  std::uint64_t local[2] = {0, 0}, global[2];
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double f = phi(ps.x[i]);
    if (ps.phase[i] == static_cast<std::uint8_t>(Phase::gas)) {
      if (f < -margin) ++local[0];
    } else if (f > margin) {
      ++local[1];
    }
  }
  MPI_Allreduce(local, global, 2, MPI_UINT64_T, MPI_SUM, comm);
  return {global[0], global[1]};
}

}  // namespace uwx
