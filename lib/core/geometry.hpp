#pragma once
// One-dimensional runs with planar, cylindrical or spherical symmetry (docs/theory.md "Shock-stage
// equations", 1D cylinder and sphere). A 1D particle at radius r stands for a slab, a cylindrical
// shell or a spherical shell; its SPH ("line") mass m = rho dr changes as the shell moves, m r^a =
// const (a = 0, 1, 2), the divergence gains the term a u/r, and the real mass, volume and energy of
// the shell are m, V, m e times the measure 2 pi r (cylinder) or 4 pi r^2 (sphere).
#include <cmath>
#include <numbers>

namespace uwx {

enum class Geometry { planar = 0, cylindrical = 1, spherical = 2 };

/// The exponent a of r in the shell measure.
inline int geometry_exponent(Geometry g) {
  return static_cast<int>(g);
}

/// Real measure per unit line measure at radius r: 1, 2 pi r, 4 pi r^2.
inline double shell_measure(Geometry g, double r) {
  switch (g) {
    case Geometry::cylindrical:
      return 2.0 * std::numbers::pi * r;
    case Geometry::spherical:
      return 4.0 * std::numbers::pi * r * r;
    case Geometry::planar:
    default:
      return 1.0;
  }
}

/// (r0/r)^a: the factor on the line mass of a shell moved from r0 to r (m r^a = const).
inline double line_mass_factor(Geometry g, double r0, double r) {
  switch (g) {
    case Geometry::cylindrical:
      return r0 / r;
    case Geometry::spherical:
      return (r0 / r) * (r0 / r);
    case Geometry::planar:
    default:
      return 1.0;
  }
}

}  // namespace uwx
