#pragma once
// Jones-Wilkins-Lee equation of state of detonation products (thesis eq. 2.37):
//   p = A (1 - w eta/R1) exp(-R1/eta) + B (1 - w eta/R2) exp(-R2/eta) + w eta rho0 e,
// eta = rho/rho0, e the specific internal energy [J/kg] (so w eta rho0 e = w rho e).
// Sound speed from c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho (docs/theory.md):
//   dp/drho|_e = A [-w/(R1 rho0) + (1 - w eta/R1) R1 rho0/rho^2] exp(-R1/eta) + (same in B, R2)
//                + w e,
//   dp/de|_rho = w rho.
// As eta -> 0 the exponentials vanish and the products are an ideal gas with gamma = 1 + w:
// p -> w rho e, c^2 -> w (1 + w) e. Defaults: TNT (undex_constants.csv; Liu et al. 2003).
#include <algorithm>
#include <cmath>

namespace uwx {

struct JwlEos {
  double rho0 = 1630.0;  ///< density of the unreacted explosive [kg/m^3]
  double A = 3.712e11;   ///< [Pa]
  double B = 3.231e9;    ///< [Pa]
  double R1 = 4.15;
  double R2 = 0.95;
  double omega = 0.30;
  double e0 = 4.29e6;  ///< chemical energy released by the detonation [J/kg]
  double D = 6930.0;   ///< detonation velocity [m/s] (programmed burn)

  double pressure(double rho, double e) const {
    const double eta = rho / rho0;
    return A * (1.0 - omega * eta / R1) * std::exp(-R1 / eta) +
           B * (1.0 - omega * eta / R2) * std::exp(-R2 / eta) + omega * rho * e;
  }
  /// dp/drho at constant e.
  double dp_drho(double rho, double e) const {
    const double eta = rho / rho0, r2 = rho * rho;
    return A * (-omega / (R1 * rho0) + (1.0 - omega * eta / R1) * R1 * rho0 / r2) *
               std::exp(-R1 / eta) +
           B * (-omega / (R2 * rho0) + (1.0 - omega * eta / R2) * R2 * rho0 / r2) *
               std::exp(-R2 / eta) +
           omega * e;
  }
  /// dp/de at constant rho.
  double dp_de(double rho, double) const { return omega * rho; }
  /// Density of the Chapman-Jouguet state: on the products Hugoniot from the unreacted state
  /// (rho0, p = 0, e = 0), e = e0 + p (1/rho0 - 1/rho)/2 (explicit in p, JWL being linear in e),
  /// the point where the Rayleigh-line speed D^2 = p/(rho0^2 (1/rho0 - 1/rho)) is least
  /// (a scan in steps of rho0/20000). TNT: 2228 kg/m^3, p = 21.0 GPa, D = 6929 m/s.
  double cj_density() const {
    double d2_min = 1e300, rho_cj = rho0;
    for (double rho = rho0 * 1.0001; rho < 3.0 * rho0; rho += rho0 / 20000.0) {
      const double dv = 1.0 / rho0 - 1.0 / rho;
      const double p = pressure(rho, e0) / (1.0 - 0.5 * omega * rho * dv);
      const double d2 = p / (rho0 * rho0 * dv);
      if (p > 0 && d2 < d2_min) {
        d2_min = d2;
        rho_cj = rho;
      }
    }
    return rho_cj;
  }
  /// c = sqrt(dp/drho|_e + p/rho^2 dp/de|_rho), 0 where that is negative (strong tension).
  double sound_speed(double rho, double e) const {
    const double c2 = dp_drho(rho, e) + pressure(rho, e) * omega / rho;
    return std::sqrt(std::max(c2, 0.0));
  }
};

}  // namespace uwx
