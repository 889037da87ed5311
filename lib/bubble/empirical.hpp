#pragma once
// Empirical underwater-explosion formulas (thesis §2.1.2 and §2.6; constants and their sources in
// docs/theory.md). Units: SI throughout, charge mass W in kg, depth D and distances in m.
//   Rmax  = K_R (W / (D + D_off))^(1/3)                     thesis eq. 2.2
//   T     = K_T W^(1/3) / (D + D_off)^(5/6)                 first bubble period
//   p     = K1 (W / V)^gamma_g,  gamma_g = 1.25             thesis eq. 2.1 (the K1 law)
//   p(R)  = P0 (R0 / R)^(3 gamma_g)                         thesis eq. 2.43
//   Pm    = K_p (W^(1/3) / R)^alpha                         shock-wave peak pressure
//   theta = K_theta W^(1/3) (W^(1/3) / R)^beta              shock-wave decay constant
//   p(t)  = Pm exp(-t / theta)                              shock-wave pressure behind the front

namespace uwx::bubble {

/// Constants of the bubble formulas, defaults for TNT.
struct BubbleConstants {
  double k_r = 3.38;           ///< Rmax constant K_R [m^(4/3) kg^(-1/3)]
  double k_t = 2.11;           ///< first-period constant K_T [s m^(5/6) kg^(-1/3)]
  double depth_offset = 10.0;  ///< D_off [m]: the atmosphere as a water head
  double k1 = 1.396e5;         ///< K1 of the gas law [Pa (kg/m^3)^(-gamma_g)]
  double gamma_g = 1.25;       ///< adiabatic exponent of the detonation products
};

/// Maximum bubble radius [m] of a charge of W kg at depth D m (thesis eq. 2.2).
double max_radius(double w, double depth, const BubbleConstants& c = {});
/// First bubble period [s] (the half period, time to Rmax, is half of it).
double first_period(double w, double depth, const BubbleConstants& c = {});

/// Gas pressure [Pa] of W kg of products in a volume V m^3 (thesis eq. 2.1).
double k1_law_pressure(double w, double volume, const BubbleConstants& c = {});
/// The volume [m^3] at which the K1 law gives pressure p (inverse of k1_law_pressure).
double k1_law_volume(double w, double p, const BubbleConstants& c = {});
/// The K1 of a gas state (pressure p0 at radius r0) of W kg: K1 = p0 / (W / V0)^gamma_g.
double k1_from_state(double w, double p0, double r0, double gamma_g = 1.25);

/// Adiabatic gas pressure at radius r from the state (p0, r0) (thesis eq. 2.43 for gamma_g 1.25).
double adiabatic_pressure(double p0, double r0, double r, double gamma_g = 1.25);

/// Volume of a sphere of radius r, and the radius of a sphere of volume v.
double sphere_volume(double r);
double sphere_radius(double v);

/// A similitude law of the shock wave: Pm = k_p s^alpha, theta = k_theta W^(1/3) s^beta,
/// s = W^(1/3) / R.
struct ShockLaw {
  double k_p;      ///< [Pa]
  double alpha;    ///< peak-pressure exponent
  double k_theta;  ///< [s kg^(-1/3)]
  double beta;     ///< decay-constant exponent (negative)
};

/// Cole (1948) for TNT.
inline constexpr ShockLaw kColeTnt{52.16e6, 1.13, 92.5e-6, -0.22};
/// Geers & Hunter (2002) for TNT (1.60 g/cm^3).
inline constexpr ShockLaw kGeersHunterTnt{52.4e6, 1.13, 84.0e-6, -0.23};
/// Zamyshlyayev & Yakovlev (1967) as commonly quoted: near field 6 <= R/Rc < 12 and the far
/// field 12 <= R/Rc <= 240 (Rc the charge radius); the far field is the Geers-Hunter law.
inline constexpr ShockLaw kZamyshlyayevNear{44.1e6, 1.5, 84.0e-6, -0.23};
inline constexpr ShockLaw kZamyshlyayevFar{52.4e6, 1.13, 84.0e-6, -0.23};

/// Cole (1948) impulse of the shock wave of TNT, integrated to 5 theta after the arrival:
/// I = 5.76 kPa s W^(1/3) (W^(1/3)/R)^0.89 (as commonly quoted, e.g. Reid 1996;
/// COLE_IMPULSE of the reference data's undex_constants.csv, marked unconfirmed there; see
/// docs/theory.md "Bubble formulas and Rayleigh–Plesset").
inline constexpr double kColeImpulseK = 5.76e3;  ///< [Pa s kg^(-1/3)]
inline constexpr double kColeImpulseExponent = 0.89;
/// Cole's impulse [Pa s] at distance r m from W kg of TNT.
double shock_impulse(double w, double r);

/// Shock-wave peak pressure [Pa] at distance r m from W kg.
double peak_pressure(const ShockLaw& law, double w, double r);
/// Shock-wave decay constant [s] at distance r m from W kg.
double decay_constant(const ShockLaw& law, double w, double r);
/// Shock-wave pressure [Pa] a time t >= 0 after the front arrives.
double shock_pressure(const ShockLaw& law, double w, double r, double t);

/// Zamyshlyayev's law for the range r / r_charge: the near-field law below 12 charge radii, the
/// far-field law above. Throws std::invalid_argument outside 6..240 charge radii.
const ShockLaw& zamyshlyayev_law(double r, double r_charge);

}  // namespace uwx::bubble
