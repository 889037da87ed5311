#pragma once
// The radial state an explosion's bubble stage starts from with charge.bubble_start: transition
// (docs/theory.md "The bubble stage from the transition"): the 1D spherical shock stage's shells
// at t* (transition_profile.csv, diag/transition_profile.hpp), read back, and their averages
// over the radial extent of a particle of the bubble stage's lattice — a conservative remap, as
// hydrocodes map a 1D solution onto a 3D mesh: the density is the shells' mass over their
// volume (Σm / ΣV), the velocity their momentum over their mass, the pressure their
// volume-weighted mean, each over the shells of the particle's own phase only, so that the
// products and the water do not mix across R0 and the pressure blip SPH leaves at the contact
// (docs/validation.md "The state at the transition") is averaged out over the particle.
#include <mpi.h>

#include <array>
#include <string>
#include <vector>

namespace uwx::bubble {

struct RadialProfile {
  /// The shells in order of radius: radius [m], whole-shell mass [kg], density, pressure,
  /// specific internal energy, radial velocity, and whether the shell is products.
  std::vector<double> r, mass, rho, p, e, v;
  std::vector<bool> gas;

  struct State {
    double rho = 0.0, p = 0.0, v = 0.0;
  };
  /// The average state of the shells of one phase with radius in [a, b]; with none there, the
  /// state of that phase's shell nearest to (a + b)/2.
  State average(double a, double b, bool of_gas) const;
  /// The products' mass and the whole profile's [kg].
  double gas_mass() const;
  double total_mass() const;
  /// Internal and kinetic energy of one phase's shells [J].
  std::array<double, 2> energies(bool of_gas) const;
};

/// transition_profile.csv (collective: rank 0 reads, every rank gets it). Throws
/// std::runtime_error naming the file when it cannot be read or is not such a table.
RadialProfile read_radial_profile(const std::string& path, MPI_Comm comm);

}  // namespace uwx::bubble
