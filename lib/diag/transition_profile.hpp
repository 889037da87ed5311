#pragma once
// The shock stage's state at the transition t* (docs/theory.md "Transition and bubble sizing"):
// every particle's radius, phase, mass, density, pressure, specific internal energy and radial
// velocity — the fields a bubble stage that starts at t* maps onto its particles — and the split
// of the charge's energy at t* among the products and the water, beside the bubble energy of the
// sized maximum, P_ref (4/3) pi Rmax^3 (the work the bubble does against the ambient pressure
// as it grows to Rmax; Cole 1948 §8). A 1D sphere or cylinder weighs each particle by its shell
// (core/geometry.hpp), so the masses and energies are the whole charge's.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "core/particles.hpp"
#include "decomp/ordered_sum.hpp"
#include "io/csv.hpp"

namespace uwx {

/// Energies at t* [J (per m^(3-D))], summed in id order (the same bits on any rank count).
struct TransitionEnergy {
  double products_mass = 0.0;      ///< sum m over the products [kg]
  double products_internal = 0.0;  ///< sum m e over the products
  double products_kinetic = 0.0;   ///< sum m |v|^2/2 over the products
  double water_internal = 0.0;     ///< sum m e over the water (e = 0 at the start)
  double water_kinetic = 0.0;      ///< sum m |v|^2/2 over the water
  double total() const {
    return products_internal + products_kinetic + water_internal + water_kinetic;
  }
};

/// One particle of the profile.
struct ProfileRow {
  double r, phase, mass, rho, p, e, v;  ///< v: the velocity along x (1D: radial)
};

/// The profile of the owned particles of every rank in order of radius, and its energies
/// (summed in id order; collective, the same on every rank). `geometry` weighs a particle by its
/// shell.
template <int D>
std::vector<ProfileRow> transition_profile(const ParticleSet<D>& ps, Geometry geometry,
                                           MPI_Comm comm, TransitionEnergy& energy) {
  std::vector<IdValues<7>> mine;
  mine.reserve(ps.n_owned);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double m = ps.m[i] * shell_measure(geometry, ps.x[i][0]);
    mine.push_back({ps.id[i],
                    {ps.x[i].norm(), static_cast<double>(ps.phase[i]), m, ps.rho[i], ps.p[i],
                     ps.e[i], ps.v[i][0]}});
  }
  std::vector<ProfileRow> rows;
  energy = {};
  const std::vector<IdValues<7>> all = gather_by_id<7>(std::move(mine), comm);
  rows.reserve(all.size());
  for (const auto& a : all) {
    const ProfileRow row{a.v[0], a.v[1], a.v[2], a.v[3], a.v[4], a.v[5], a.v[6]};
    const double kinetic = 0.5 * row.mass * row.v * row.v;
    if (row.phase == static_cast<double>(Phase::gas)) {
      energy.products_mass += row.mass;
      energy.products_internal += row.mass * row.e;
      energy.products_kinetic += kinetic;
    } else {
      energy.water_internal += row.mass * row.e;
      energy.water_kinetic += kinetic;
    }
    rows.push_back(row);
  }
  // In order of radius: next to the products two water particles can have crossed (1D SPH
  // particles are not kept in order), and a remap wants r increasing.
  std::stable_sort(rows.begin(), rows.end(),
                   [](const ProfileRow& a, const ProfileRow& b) { return a.r < b.r; });
  return rows;
}

/// transition_profile.csv's columns.
inline std::vector<std::string> transition_profile_columns() {
  return {"r", "phase", "mass", "density", "pressure", "internal_energy", "velocity"};
}

/// Write the rows to `path` (collective; rank 0 writes).
inline void write_transition_profile(const std::string& path, const std::vector<ProfileRow>& rows,
                                     MPI_Comm comm) {
  CsvWriter csv(path, transition_profile_columns(), comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  for (const ProfileRow& r : rows) csv.row({r.r, r.phase, r.mass, r.rho, r.p, r.e, r.v});
}

/// The bubble energy of a maximum of radius r_max against the ambient pressure p_ref [J].
inline double bubble_energy(double r_max, double p_ref) {
  return p_ref * 4.0 / 3.0 * std::numbers::pi * r_max * r_max * r_max;
}

}  // namespace uwx
