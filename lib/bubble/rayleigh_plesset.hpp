#pragma once
// Spherical bubble in an unbounded liquid from a gas state at rest (thesis §2.6, eq. 2.44):
//   R R'' + 3/2 R'^2 = (p_L - P_ref) / rho,   p_L = P_B - 2 sigma / R - 4 mu R' / R,
//   P_B = P0 (R0 / R)^(3 gamma),   P_ref = P_atm + rho g D;
// or, with the liquid's compressibility, Keller & Miksis (1980):
//   (1 - R'/c) R R'' + 3/2 (1 - R'/(3c)) R'^2 = (1 + R'/c) (p_L - P_ref) / rho + R/(rho c) dp_L/dt.
// Near a plane boundary at distance d (the bubble spherical and fixed, its image a source of
// the same sign behind a rigid wall, of the opposite sign above a free surface: Rattray 1951,
// Blake & Gibson 1987) the liquid's kinetic energy is 2 pi rho R^3 R'^2 F(R) with
//   F = 1 + s R / (2 d) - N R / R_o,   s = +1 (wall), -1 (free surface),
// the last term a liquid that ends at a constant pressure at R_o (N = 1 + s with an image: the
// far field sees the bubble and its image as one source; 1 without), and Lagrange's equation is
//   F R R'' + (3/2 F + R F'/2) R'^2 = (p_L - P_ref) / rho;
// F = 1 is eq. 2.44. To first order in 1/gamma (gamma = d / Rmax) the empty cavity's collapse
// takes 1 + s 0.205 / gamma times the Rayleigh time (Rattray 1951).
// Integrated with Dormand-Prince 5(4) (bubble/dopri5.hpp) under error control; the extrema are the
// zeros of R', located to round-off by re-taking the step with a shorter size (Illinois method).
#include <cstddef>
#include <limits>
#include <vector>

namespace uwx::bubble {

struct RpParams {
  double p0 = 0.0;          ///< initial gas pressure [Pa]
  double r0 = 0.0;          ///< initial radius [m], the bubble at rest
  double rho = 1000.0;      ///< liquid density [kg/m^3]
  double p_atm = 101325.0;  ///< pressure at the free surface [Pa]
  double g = 9.81;          ///< gravity [m/s^2]
  double depth = 0.0;       ///< depth of the bubble centre below the free surface [m]
  double gamma = 1.25;      ///< polytropic exponent of the gas (3 gamma = 3.75 in radius)
  double mu = 0.0;          ///< liquid dynamic viscosity [Pa s]
  double sigma = 0.0;       ///< surface tension [N/m]
  bool keller_miksis = false;
  double c = 1500.0;  ///< liquid sound speed [m/s] (Keller-Miksis only)
  /// A plane boundary at `standoff` [m] from the centre (Rayleigh-Plesset only): its image.
  enum class Boundary { none, rigid_wall, free_surface } boundary = Boundary::none;
  double standoff = 0.0;
  /// The radius of a constant-pressure far field [m] (Rayleigh-Plesset only; inf: none).
  double far_field = std::numeric_limits<double>::infinity();

  double p_ref() const { return p_atm + rho * g * depth; }
  double gas_pressure(double r) const;  // P_B, thesis eq. 2.43
  /// R'' at (R, R').
  double acceleration(double r, double rdot) const;
  /// The kinetic-energy factor F(R) of the image and far-field terms and its derivative.
  double energy_factor(double r) const;
  double energy_factor_slope() const;
};

struct RpOptions {
  double rtol = 1e-10;                ///< relative tolerance of the steps
  std::size_t max_steps = 2'000'000;  ///< accepted + rejected steps before giving up
  bool history = false;               ///< keep (t, R, R', P_B) at every accepted step
  double max_step = std::numeric_limits<double>::infinity();  ///< [s], e.g. for a smooth history
};

struct RpSample {
  double t, r, rdot, p_gas;
};

/// The first maximum and the first minimum of R(t) after t = 0 (zeros of R'). The start at rest
/// is itself an extremum; the period is the time to the next extremum of its kind: t_min for an
/// expanding start, t_r_max for a collapsing one.
struct RpResult {
  double r_max = 0.0, t_r_max = 0.0;
  double r_min = 0.0, t_min = 0.0;
  double period = 0.0;
  double p_at_r_max = 0.0;  ///< gas pressure at Rmax, P0 (R0 / Rmax)^(3 gamma)
  std::size_t steps = 0;    ///< accepted steps
  std::vector<RpSample> history;
};

/// Integrates from R0 at rest through the first maximum and the next minimum (expanding start)
/// or through the first minimum and the next maximum (collapsing start). Throws
/// std::invalid_argument for a bad parameter or a state in equilibrium, std::runtime_error when
/// the step count runs out or the step underflows (a collapse to R -> 0 without enough gas).
RpResult solve_rayleigh_plesset(const RpParams& p, const RpOptions& opt = {});

/// The Kelvin impulse that the boundary's image gives the bubble from the history's start to
/// t_end [N s], along the normal towards the boundary (> 0: towards a rigid wall; < 0: away from
/// a free surface). The image, a source of the bubble's strength m = R^2 R' at 2 d, makes the
/// flow m / (2 d)^2 at the bubble, and the force on a source of flux 4 pi m in a stream U is
/// -rho 4 pi m U (Lagally), so dI/dt = s pi rho R^4 R'^2 / d^2 (Blake & Cerone 1982, Blake
/// 1988; first order in 1/gamma). Over a Rayleigh collapse it is 0.467 Rmax^3 sqrt(rho dp) /
/// gamma^2, half the whole life's 4.789 zeta with zeta = 0.195 / gamma^2 (Supponen et al. 2016).
/// The trapezoid rule over the samples (RpOptions::history, with a bounded max_step); 0 without
/// a boundary.
double image_kelvin_impulse(const RpParams& p, const std::vector<RpSample>& history, double t_end);

}  // namespace uwx::bubble
