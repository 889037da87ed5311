#pragma once
// Tait equation of state for weakly compressible liquids (thesis eqs. 2.40-2.42):
//   p = P0 [(rho/rho0)^gamma - 1] + p_b,   P0 = c0^2 rho0 / gamma,
// p_b a constant background (atmospheric + hydrostatic at the charge depth in the bubble stage).
#include <cmath>

namespace uwx {

struct TaitEos {
  double rho0 = 1000.0;  ///< reference density [kg/m^3]
  double c0 = 50.0;      ///< reference sound speed [m/s]
  double gamma = 7.0;
  double pb = 0.0;  ///< background pressure [Pa]

  double p0() const { return c0 * c0 * rho0 / gamma; }  // thesis eq. 2.41
  double pressure(double rho) const {                   // thesis eq. 2.42
    return p0() * (std::pow(rho / rho0, gamma) - 1.0) + pb;
  }
  /// c = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2).
  double sound_speed(double rho) const { return c0 * std::pow(rho / rho0, 0.5 * (gamma - 1.0)); }
  /// The work done on a unit mass compressed from rho0 to rho, int_rho0^rho p/rho'^2 drho' (the
  /// liquid's compression energy, background pressure included) [J/kg]:
  ///   P0/rho0 [(rho/rho0)^(gamma-1) - 1]/(gamma - 1) + (p_b - P0) (1/rho0 - 1/rho).
  double energy(double rho) const {
    return p0() / rho0 * (std::pow(rho / rho0, gamma - 1.0) - 1.0) / (gamma - 1.0) +
           (pb - p0()) * (1.0 / rho0 - 1.0 / rho);
  }
  /// The density at which the EOS gives pressure p (inverse of pressure()).
  double density(double p) const { return rho0 * std::pow(1.0 + (p - pb) / p0(), 1.0 / gamma); }
};

}  // namespace uwx
