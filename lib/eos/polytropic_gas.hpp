#pragma once
// Polytropic (adiabatic) gas for the bubble stage (docs/theory.md "Bubble-stage equations of
// state", which says why it is the explosion bubble's default):
//   p = P_ref (rho/rho0)^kappa,   c = sqrt(kappa p / rho),
// the density form of the adiabatic law p = P0 (R0/R)^(3 kappa) (thesis eq. 2.43; rho ~ R^-3),
// with P_ref the gas pressure at rho0 (the bubble at Rmax: P_Rmax = P0 (R0/Rmax)^3.75) and
// kappa = 1.25 for TNT detonation products. The Tait form of the thesis (eq. 2.45),
// P_Rmax [(rho/rho0)^gamma - 1] + p_b, is TaitEos with P0 = P_Rmax; with p_b = P_Rmax it equals
// this law with kappa = gamma.
#include <cmath>

namespace uwx {

struct PolytropicGasEos {
  double rho0 = 1.0;     ///< reference density [kg/m^3]
  double p_ref = 1.0e5;  ///< pressure at rho0 [Pa]
  double kappa = 1.25;   ///< adiabatic exponent

  double pressure(double rho) const { return p_ref * std::pow(rho / rho0, kappa); }
  /// c = sqrt(dp/drho) = sqrt(kappa p / rho).
  double sound_speed(double rho) const { return std::sqrt(kappa * pressure(rho) / rho); }
  /// Internal energy per unit mass, p / ((kappa - 1) rho): int_0^rho p/rho'^2 drho', the work
  /// the gas has taken in from vacuum along its adiabat [J/kg].
  double energy(double rho) const { return pressure(rho) / ((kappa - 1.0) * rho); }
  /// The density at which the law gives pressure p > 0 (inverse of pressure()).
  double density(double p) const { return rho0 * std::pow(p / p_ref, 1.0 / kappa); }
};

}  // namespace uwx
