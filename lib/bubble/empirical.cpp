#include "bubble/empirical.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace uwx::bubble {

double max_radius(double w, double depth, const BubbleConstants& c) {
  return c.k_r * std::cbrt(w / (depth + c.depth_offset));  // thesis eq. 2.2
}

double first_period(double w, double depth, const BubbleConstants& c) {
  return c.k_t * std::cbrt(w) / std::pow(depth + c.depth_offset, 5.0 / 6.0);
}

double k1_law_pressure(double w, double volume, const BubbleConstants& c) {
  return c.k1 * std::pow(w / volume, c.gamma_g);  // thesis eq. 2.1
}

double k1_law_volume(double w, double p, const BubbleConstants& c) {
  return w * std::pow(c.k1 / p, 1.0 / c.gamma_g);
}

double k1_from_state(double w, double p0, double r0, double gamma_g) {
  return p0 / std::pow(w / sphere_volume(r0), gamma_g);
}

double adiabatic_pressure(double p0, double r0, double r, double gamma_g) {
  return p0 * std::pow(r0 / r, 3.0 * gamma_g);  // thesis eq. 2.43
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}
double sphere_radius(double v) {
  return std::cbrt(3.0 * v / (4.0 * std::numbers::pi));
}

double peak_pressure(const ShockLaw& law, double w, double r) {
  return law.k_p * std::pow(std::cbrt(w) / r, law.alpha);
}

double shock_impulse(double w, double r) {
  const double w13 = std::cbrt(w);
  return kColeImpulseK * w13 * std::pow(w13 / r, kColeImpulseExponent);
}

double decay_constant(const ShockLaw& law, double w, double r) {
  const double w13 = std::cbrt(w);
  return law.k_theta * w13 * std::pow(w13 / r, law.beta);
}

double shock_pressure(const ShockLaw& law, double w, double r, double t) {
  return peak_pressure(law, w, r) * std::exp(-t / decay_constant(law, w, r));
}

const ShockLaw& zamyshlyayev_law(double r, double r_charge) {
  const double q = r / r_charge;
  if (!(q >= 6.0 && q <= 240.0))
    throw std::invalid_argument("Zamyshlyayev's law holds for 6 to 240 charge radii, got " +
                                std::to_string(q));
  return q < 12.0 ? kZamyshlyayevNear : kZamyshlyayevFar;
}

}  // namespace uwx::bubble
