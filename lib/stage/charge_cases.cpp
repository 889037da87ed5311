#include "stage/charge_cases.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "io/config_error.hpp"
#include "io/format_double.hpp"

namespace uwx {

namespace {

constexpr double kTntDensity = 1630.0;  // JwlEos default rho0 (TNT)

const char* rmax_name(int r) {
  return r == 0 ? "mean" : r == 1 ? "rayleigh_plesset" : r == 2 ? "empirical" : "keller_miksis";
}

}  // namespace

double charge_radius(double mass) {
  return std::cbrt(3.0 * mass / (4.0 * std::numbers::pi * kTntDensity));
}

std::string shock_case_yaml(const CaseConfig& c) {
  const ChargeConfig& q = c.charge;
  const double rc = charge_radius(q.mass);
  // dx = rc / N: the charge's edge falls between two shells, and its lattice mass is the
  // charge's to -1/(4 N^2) (midpoint rule of 4 pi r^2 dr).
  const double want = q.shock_spacing > 0 ? q.shock_spacing : rc / 40.0;
  const long n = std::max(4L, std::lround(rc / want));
  const double dx = rc / static_cast<double>(n);
  const double outer = 100.0 * rc;  // the wall's reflection returns long after the transition
  const double scale = std::cbrt(q.mass / 0.0602);  // times scale as W^(1/3) (CASE 1: 60.2 g)
  const double t_end = 2.0e-3 * scale;
  const TransitionConfig& t = q.transition;
  const auto f = [](double x) { return format_double(x); };
  std::ostringstream y;
  y << "# The shock stage of the charge of " << c.source
    << " (written by uwx; docs/input.md \"charge\"):\n"
    << "# " << f(q.mass) << " kg of TNT, radius " << f(rc)
    << " m, in free-field water, 1D spherical.\n"
    << "case: " << c.name << "_shock\n"
    << "dimension: 1\n"
    << "stage: shock\n"
    << "domain:\n"
    << "  lo: [0.0]\n"
    << "  hi: [" << f(outer) << "]\n"
    << "  geometry: spherical\n"
    << "  walls: {x_lo: free_slip, x_hi: free_slip}\n"
    << "particles:\n"
    << "  spacing: " << f(dx) << "\n"
    << "  kernel: gaussian\n"
    << "  h_over_spacing: 1.2\n"
    << "  h_floor: 0.5\n"
    << "materials:\n"
    << "  tnt: {eos: jwl, density: " << f(kTntDensity) << "}\n"
    << "  water: {eos: mie_gruneisen, density: 1000}\n"
    << "fill:\n"
    << "  - {material: tnt, lo: [0.0], hi: [" << f(rc) << "]}\n"
    << "  - {material: water, lo: [" << f(rc) << "], hi: [" << f(outer) << "]}\n"
    << "physics:\n"
    << "  density: continuity\n"
    << "  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}\n"
    << "detonation: {mode: programmed, point: [0.0]}\n"
    << "transition:\n"
    << "  depth: " << f(t.depth) << "\n"
    << "  tolerance: " << f(t.tolerance) << "\n"
    << "  k1: " << f(t.k1) << "\n"
    << "  rmax: " << rmax_name(t.rmax) << "\n"
    << "  water_density: " << f(t.water_density) << "\n"
    << "  water_sound_speed: " << f(t.water_sound_speed) << "\n"
    << "  atmospheric_pressure: " << f(t.atmospheric_pressure) << "\n"
    << "  gravity: " << f(t.gravity) << "\n"
    << "time: {end: " << f(t_end) << ", cfl: 0.25}\n"
    << "output: {interval: " << f(t_end / 20) << ", diagnostics_interval: " << f(1e-6 * scale)
    << "}\n";
  return y.str();
}

CaseConfig bubble_case_with(const CaseConfig& c, const bubble::BubbleSizing& s) {
  CaseConfig b = c;
  const ChargeConfig& q = c.charge;
  const double r = s.r_max_used;
  // The bubble must stay inside the domain, except across a face through its centre (a mirror
  // wall there is a symmetry plane: an octant or half of the bubble is modelled).
  for (int d = 0; d < c.dimension; ++d) {
    const double tol = 1e-9 * (c.hi[d] - c.lo[d]);
    const bool on_lo = std::abs(q.centre[d] - c.lo[d]) <= tol;
    const bool on_hi = std::abs(q.centre[d] - c.hi[d]) <= tol;
    if ((!on_lo && q.centre[d] - r < c.lo[d]) || (!on_hi && q.centre[d] + r > c.hi[d]))
      throw ConfigError(c.source + ":" + std::to_string(q.line) +
                        ": charge: the sized bubble (Rmax = " + format_double(r) +
                        " m) does not fit in the domain along " + std::string(1, "xyz"[d]));
  }
  FillConfig fill;
  fill.material = q.gas;
  fill.material_index = q.gas_index;
  fill.shape = c.dimension == 3 ? FillShape::sphere : FillShape::circle;
  fill.centre = q.centre;
  fill.radius = r;
  fill.line = q.line;
  // The gas at its absolute P(Rmax), not in balance with the water's P_atm + rho g D; the
  // liquid in the field of the bubble at rest about it.
  fill.inner_pressure = InnerPressure::absolute;
  fill.rayleigh_pressure = c.dimension == 3;
  b.fill.push_back(fill);
  MaterialConfig& gas = b.materials[q.gas_index];
  if (gas.eos == EosType::polytropic) {
    // p = P(Rmax) (rho/rho0)^kappa (thesis eq. 2.43 in density form).
    gas.polytropic.p_ref = s.p_at_r_max;
    gas.sound_speed = gas.polytropic.sound_speed(gas.polytropic.rho0);
  } else {
    // The thesis's form (2.45): Tait with P0 = P(Rmax), c0 = sqrt(gamma P0 / rho0); its
    // background_pressure stays as given.
    gas.sound_speed = std::sqrt(gas.gamma * s.p_at_r_max / gas.density);
  }
  return b;
}

}  // namespace uwx
