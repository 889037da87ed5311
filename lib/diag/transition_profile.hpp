#pragma once
// The shock stage's state at the transition t* (docs/theory.md "Transition and bubble sizing"):
// every particle's radius, phase, mass, density, pressure, specific internal energy and radial
// velocity — the fields a bubble stage that starts at t* maps onto its particles, as the
// bubble::RadialProfile that transition_profile.csv is read back into (its energies give the
// split of the charge's energy at t*) — and the bubble energy of the sized maximum,
// P_ref (4/3) pi Rmax^3 (the work the bubble does against the ambient pressure as it grows to
// Rmax; Cole 1948 §8). A 1D sphere or cylinder weighs each particle by its shell
// (core/geometry.hpp), so the masses and energies are the whole charge's.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "bubble/radial_profile.hpp"
#include "core/geometry.hpp"
#include "core/particles.hpp"
#include "decomp/ordered_sum.hpp"
#include "io/csv.hpp"

namespace uwx {

/// The owned particles of every rank as a profile in order of radius (collective; the same on
/// every rank): gathered in id order, then sorted by radius, ties in id order — next to the
/// products two water particles can have crossed (1D SPH particles are not kept in order), and
/// a remap wants r increasing. `geometry` weighs a particle by its shell.
template <int D>
bubble::RadialProfile transition_profile(const ParticleSet<D>& ps, Geometry geometry,
                                         MPI_Comm comm) {
  std::vector<IdValues<7>> mine;
  mine.reserve(ps.n_owned);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double m = ps.m[i] * shell_measure(geometry, ps.x[i][0]);
    const double gas = ps.phase[i] == static_cast<std::uint8_t>(Phase::gas) ? 1.0 : 0.0;
    mine.push_back({ps.id[i], {ps.x[i].norm(), gas, m, ps.rho[i], ps.p[i], ps.e[i], ps.v[i][0]}});
  }
  const std::vector<IdValues<7>> all = gather_by_id<7>(std::move(mine), comm);
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return all[a].v[0] < all[b].v[0]; });
  bubble::RadialProfile q;
  for (const std::size_t k : order) {
    const auto& v = all[k].v;
    q.r.push_back(v[0]);
    q.gas.push_back(v[1] == 1.0);
    q.mass.push_back(v[2]);
    q.rho.push_back(v[3]);
    q.p.push_back(v[4]);
    q.e.push_back(v[5]);
    q.v.push_back(v[6]);
  }
  return q;
}

/// transition_profile.csv's columns (bubble::read_radial_profile reads them back).
inline std::vector<std::string> transition_profile_columns() {
  return {"r", "phase", "mass", "density", "pressure", "internal_energy", "velocity"};
}

/// Write the profile to `path` (collective; rank 0 writes), phase 1 for the products.
inline void write_transition_profile(const std::string& path, const bubble::RadialProfile& q,
                                     MPI_Comm comm) {
  CsvWriter csv(path, transition_profile_columns(), comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  for (std::size_t k = 0; k < q.r.size(); ++k)
    csv.row({q.r[k], q.gas[k] ? 1.0 : 0.0, q.mass[k], q.rho[k], q.p[k], q.e[k], q.v[k]});
}

/// The bubble energy of a maximum of radius r_max against the ambient pressure p_ref [J].
inline double bubble_energy(double r_max, double p_ref) {
  return p_ref * 4.0 / 3.0 * std::numbers::pi * r_max * r_max * r_max;
}

}  // namespace uwx
