// measure_gas: the volume, mean pressure and centroid of the gas particles, the same bits on any
// number of ranks however the particles are shared.
#include "diag/gas_state.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstring>

namespace uwx {

namespace {

// 1000 particles on a jittered 10^3 lattice, every third one gas; particle k on rank k % size.
ParticleSet<3> particles(int rank, int size, bool all_on_rank0) {
  ParticleSet<3> ps;
  for (std::uint64_t k = 0; k < 1000; ++k) {
    if (all_on_rank0 ? rank != 0 : int(k % size) != rank) continue;
    const std::size_t i = ps.size();
    ps.resize(i + 1);
    ps.x[i] << 0.1 * (k % 10) + 1e-3 * std::sin(k), 0.1 * (k / 10 % 10), 0.1 * (k / 100);
    ps.m[i] = 1.0 + 0.25 * std::cos(double(k));
    ps.rho[i] = 1.0 + 1e-3 * double(k % 7);
    ps.p[i] = 1e5 * (1.0 + std::sin(0.37 * double(k)));
    ps.phase[i] = static_cast<std::uint8_t>(k % 3 == 0 ? Phase::gas : Phase::water);
    ps.id[i] = k;
  }
  ps.n_owned = ps.size();
  return ps;
}

}  // namespace

TEST(GasState, RankCountIndependent) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const GasState spread = measure_gas<3>(particles(rank, size, false), MPI_COMM_WORLD);
  const GasState one = measure_gas<3>(particles(rank, size, true), MPI_COMM_WORLD);
  EXPECT_EQ(spread.count, 334u);
  EXPECT_EQ(std::memcmp(&spread, &one, sizeof spread), 0);
  // Against a direct sum in id order.
  const ParticleSet<3> all = particles(0, 1, false);
  double v = 0, pv = 0, xv = 0;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all.phase[i] == static_cast<std::uint8_t>(Phase::gas)) {
      const double vi = all.m[i] / all.rho[i];
      v += vi;
      pv += all.p[i] * vi;
      xv += all.x[i][0] * vi;
    }
  EXPECT_EQ(spread.volume, v);
  EXPECT_EQ(spread.mean_pressure, pv / v);
  EXPECT_EQ(spread.centroid[0], xv / v);
}

}  // namespace uwx
