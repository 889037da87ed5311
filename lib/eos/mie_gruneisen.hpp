#pragma once
// Mie-Grueneisen equation of state of water (thesis eqs. 2.38-2.39), mu = rho/rho0 - 1 and
// E = rho0 e the internal energy per initial volume:
//   mu >= 0: p = rho0 C^2 mu [1 + (1 - g0/2) mu - (a/2) mu^2] / S(mu)^2 + (g0 + a mu) E,
//            S(mu) = 1 - (S1 - 1) mu - S2 mu^2/(mu + 1) - S3 mu^3/(mu + 1)^2
//   mu <  0: p = rho0 C^2 mu + (g0 + a mu) E
// The two branches meet at mu = 0 with the same value and slope (rho0 C^2).
// Sound speed from c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho with dp/drho|_e = (dp/dmu)/rho0 and
// dp/de|_rho = (g0 + a mu) rho0 (docs/theory.md).
//
// Default set: LS-DYNA AWG water (C = 1500 m/s, S1 = 1.75, S2 = S3 = 0, g0 = 0.28, a = 0), the
// one Us-up set confirmed in stored material (undex_constants.csv, MG_WATER_AWG); it gives the
// planar CJ TNT-water interface pressure 14.56 GPa (tnt_cj_and_water_interface_computed.csv).
//
// PolynomialWaterEos: the polynomial form (confirmed alternative, mySPH water_polynomial_eos):
//   mu >= 0: p = A1 mu + A2 mu^2 + A3 mu^3 + (B0 + B1 mu) rho0 e
//   mu <  0: p = A1 mu + B0 rho0 e    (the quadratic, cubic and B1 terms dropped in tension)
#include <algorithm>
#include <cmath>

namespace uwx {

struct MieGruneisenEos {
  double rho0 = 1000.0;  ///< [kg/m^3]
  double C = 1500.0;     ///< bulk sound speed [m/s]
  double S1 = 1.75, S2 = 0.0, S3 = 0.0;
  double gamma0 = 0.28;
  double a = 0.0;

  double pressure(double rho, double e) const {
    const double mu = rho / rho0 - 1.0, E = rho0 * e;
    const double k = rho0 * C * C;
    if (mu < 0) return k * mu + (gamma0 + a * mu) * E;
    const double s = denominator(mu);
    return k * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu - 0.5 * a * mu * mu) / (s * s) +
           (gamma0 + a * mu) * E;
  }
  double dp_drho(double rho, double e) const {
    const double mu = rho / rho0 - 1.0, E = rho0 * e;
    const double k = rho0 * C * C;
    if (mu < 0) return (k + a * E) / rho0;
    const double s = denominator(mu), mp1 = mu + 1.0;
    const double n = k * mu * (1.0 + (1.0 - 0.5 * gamma0) * mu - 0.5 * a * mu * mu);
    const double dn = k * (1.0 + 2.0 * (1.0 - 0.5 * gamma0) * mu - 1.5 * a * mu * mu);
    const double ds = -(S1 - 1.0) - S2 * mu * (mu + 2.0) / (mp1 * mp1) -
                      S3 * mu * mu * (mu + 3.0) / (mp1 * mp1 * mp1);
    return (dn / (s * s) - 2.0 * n * ds / (s * s * s) + a * E) / rho0;
  }
  double dp_de(double rho, double) const { return (gamma0 + a * (rho / rho0 - 1.0)) * rho0; }
  double sound_speed(double rho, double e) const {
    const double c2 = dp_drho(rho, e) + pressure(rho, e) / (rho * rho) * dp_de(rho, e);
    return std::sqrt(std::max(c2, 0.0));
  }

 private:
  double denominator(double mu) const {
    const double mp1 = mu + 1.0;
    return 1.0 - (S1 - 1.0) * mu - S2 * mu * mu / mp1 - S3 * mu * mu * mu / (mp1 * mp1);
  }
};

struct PolynomialWaterEos {
  double rho0 = 1000.0;
  double A1 = 2.19e9, A2 = 9.224e9, A3 = 8.767e9;  ///< [Pa]
  double B0 = 0.4934, B1 = 1.3937;

  double pressure(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    if (mu < 0) return A1 * mu + B0 * rho0 * e;
    return A1 * mu + A2 * mu * mu + A3 * mu * mu * mu + (B0 + B1 * mu) * rho0 * e;
  }
  double dp_drho(double rho, double e) const {
    const double mu = rho / rho0 - 1.0;
    if (mu < 0) return A1 / rho0;
    return (A1 + 2.0 * A2 * mu + 3.0 * A3 * mu * mu + B1 * rho0 * e) / rho0;
  }
  double dp_de(double rho, double) const {
    const double mu = rho / rho0 - 1.0;
    return (mu < 0 ? B0 : B0 + B1 * mu) * rho0;
  }
  double sound_speed(double rho, double e) const {
    const double c2 = dp_drho(rho, e) + pressure(rho, e) / (rho * rho) * dp_de(rho, e);
    return std::sqrt(std::max(c2, 0.0));
  }
};

}  // namespace uwx
