#include "bubble/rayleigh_plesset.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "bubble/dopri5.hpp"

namespace uwx::bubble {

namespace {

using State = OdeState<2>;  // (R, R')

void check_params(const RpParams& p) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(name) + " must be a positive number");
  };
  auto non_negative = [](double v, const char* name) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(name) + " must be a number >= 0");
  };
  non_negative(p.p0, "P0");
  positive(p.r0, "R0");
  positive(p.rho, "rho");
  non_negative(p.p_atm, "P_atm");
  non_negative(p.g, "g");
  non_negative(p.depth, "depth");
  positive(p.gamma, "gamma");
  non_negative(p.mu, "viscosity");
  non_negative(p.sigma, "surface tension");
  if (p.keller_miksis) positive(p.c, "c");
  const bool image = p.boundary != RpParams::Boundary::none;
  if (image) positive(p.standoff, "the stand-off");
  if (!(p.far_field > 0.0)) throw std::invalid_argument("the far-field radius must be positive");
  if (p.keller_miksis && (image || std::isfinite(p.far_field)))
    throw std::invalid_argument("a boundary's image and a far field are Rayleigh-Plesset terms");
  if (image && p.standoff < p.r0)
    throw std::invalid_argument("the stand-off must be at least R0 (the bubble would cross it)");
  if (std::isfinite(p.far_field) && p.far_field <= 2.0 * (p.r0 + p.standoff))
    throw std::invalid_argument("the far field must lie beyond the bubble and its image");
}

std::string at(double t, const State& y) {
  std::ostringstream s;
  s.precision(6);
  s << "t = " << t << " s, R = " << y[0] << " m, R' = " << y[1] << " m/s";
  return s.str();
}

}  // namespace

double RpParams::gas_pressure(double r) const {
  return p0 * std::pow(r0 / r, 3.0 * gamma);  // thesis eq. 2.43
}

double RpParams::energy_factor_slope() const {
  const double s = boundary == Boundary::rigid_wall ? 1.0 : -1.0;
  const double image = boundary == Boundary::none ? 0.0 : s / (2.0 * standoff);
  const double sources = boundary == Boundary::none ? 1.0 : 1.0 + s;
  return image - (std::isfinite(far_field) ? sources / far_field : 0.0);
}

double RpParams::energy_factor(double r) const {
  return 1.0 + energy_factor_slope() * r;
}

double RpParams::acceleration(double r, double rdot) const {
  const double pb = gas_pressure(r);
  const double p_liquid = pb - 2.0 * sigma / r - 4.0 * mu * rdot / r;
  if (!keller_miksis) {  // thesis eq. 2.44 (F = 1) with the image terms, solved for R''
    const double f = energy_factor(r), df = energy_factor_slope();
    return ((p_liquid - p_ref()) / rho - (1.5 * f + 0.5 * r * df) * rdot * rdot) / (f * r);
  }
  // Keller-Miksis: dp_L/dt = -3 gamma P_B R'/R + 2 sigma R'/R^2 - 4 mu (R''/R - R'^2/R^2); the
  // R'' of the viscous term moves to the left-hand side.
  const double m = rdot / c;
  const double dpl_rest = -3.0 * gamma * pb * rdot / r + 2.0 * sigma * rdot / (r * r) +
                          4.0 * mu * rdot * rdot / (r * r);
  const double rhs = (1.0 + m) * (p_liquid - p_ref()) / rho + r / (rho * c) * dpl_rest -
                     1.5 * (1.0 - m / 3.0) * rdot * rdot;
  return rhs / ((1.0 - m) * r + 4.0 * mu / (rho * c));
}

RpResult solve_rayleigh_plesset(const RpParams& p, const RpOptions& opt) {
  check_params(p);
  if (!(opt.rtol > 0.0) || !(opt.max_step > 0.0))
    throw std::invalid_argument("rtol and max_step must be positive");
  auto f = [&p](double, const State& y) { return State{y[1], p.acceleration(y[0], y[1])}; };

  State y{p.r0, 0.0};
  State dydt = f(0.0, y);
  const double a0 = dydt[1];
  if (!std::isfinite(a0)) throw std::invalid_argument("the initial state gives a non-finite R''");
  if (a0 == 0.0)
    throw std::invalid_argument("the initial state is in equilibrium (P_B - 2 sigma/R0 = P_ref)");
  const bool expanding = a0 > 0.0;

  // Scales: the time to cross R0 at the initial acceleration, and the velocity it reaches.
  const double t_scale = std::sqrt(p.r0 / std::abs(a0));
  const State atol{opt.rtol * p.r0, opt.rtol * p.r0 / t_scale};
  double h = std::min(1e-3 * t_scale, opt.max_step);

  RpResult res;
  auto record = [&](double t, const State& s) {
    if (opt.history) res.history.push_back({t, s[0], s[1], p.gas_pressure(s[0])});
  };
  record(0.0, y);

  // Zero of R' inside the step (t, y) -> (t + h, y1): sign(R'(t)) != sign(R'(t + h)). Re-takes
  // the step with size s and finds s by the Illinois variant of regula falsi.
  auto locate = [&](double t, const State& y0, const State& d0, double hs, const State& y1) {
    double lo = 0.0, g_lo = y0[1], hi = hs, g_hi = y1[1];
    State at_hi = y1;
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * (t + hi);
         ++it) {
      double s = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
      if (!(s > lo && s < hi)) s = 0.5 * (lo + hi);
      const State ys = dopri5_step(f, t, y0, d0, s).y;
      const double gs = ys[1];
      if (gs == 0.0) return std::pair{t + s, ys};
      if ((gs > 0.0) == (g_lo > 0.0)) {
        lo = s, g_lo = gs;
        if (side == -1) g_hi *= 0.5;
        side = -1;
      } else {
        hi = s, g_hi = gs, at_hi = ys;
        if (side == 1) g_lo *= 0.5;
        side = 1;
      }
    }
    return std::pair{t + hi, at_hi};
  };

  double t = 0.0;
  bool found_first = false;
  std::size_t tries = 0;
  while (true) {
    if (++tries > opt.max_steps)
      throw std::runtime_error("Rayleigh-Plesset: no " +
                               std::string(found_first ? "second" : "first") + " extremum within " +
                               std::to_string(opt.max_steps) + " steps (" + at(t, y) +
                               "); the bubble collapses too far " +
                               "(too little gas pressure) or the tolerance is too tight");
    if (h < 1e-14 * std::max(t, t_scale))
      throw std::runtime_error("Rayleigh-Plesset: the step size underflows at " + at(t, y) +
                               "; the bubble collapses towards R = 0 (too little gas pressure?)");
    const auto step = dopri5_step(f, t, y, dydt, h);
    const bool finite = std::isfinite(step.y[0]) && std::isfinite(step.y[1]) &&
                        std::isfinite(step.dydt[1]) && step.y[0] > 0.0;
    const double en = finite ? dopri5_error_norm(step.err, y, step.y, atol, opt.rtol)
                             : std::numeric_limits<double>::quiet_NaN();
    if (!(en <= 1.0)) {
      h = dopri5_next_step(h, en);
      continue;
    }
    ++res.steps;
    // An extremum: R' changes sign from the start's direction (first) or against it (second).
    const bool sign_before = y[1] > 0.0 || (y[1] == 0.0 && expanding != found_first);
    const bool sign_after = step.y[1] > 0.0;
    if (sign_before != sign_after) {
      const auto [te, ye] = locate(t, y, dydt, h, step.y);
      const bool is_max = sign_before;
      (is_max ? res.r_max : res.r_min) = ye[0];
      (is_max ? res.t_r_max : res.t_min) = te;
      if (found_first) {
        record(te, ye);
        res.period = te;
        break;
      }
      found_first = true;
      // Continue from the located extremum, so that the next step starts with R' = 0 on the
      // far side (sign_before then follows the new direction).
      y = ye;
      y[1] = 0.0;
      t = te;
      dydt = f(t, y);
      record(t, y);
      continue;
    }
    t += h;
    y = step.y;
    dydt = step.dydt;
    record(t, y);
    h = std::min(dopri5_next_step(h, en), opt.max_step);
  }
  res.p_at_r_max = p.gas_pressure(res.r_max);
  return res;
}

double image_kelvin_impulse(const RpParams& p, const std::vector<RpSample>& history, double t_end) {
  if (p.boundary == RpParams::Boundary::none) return 0.0;
  const double s = p.boundary == RpParams::Boundary::rigid_wall ? 1.0 : -1.0;
  const auto force = [&](const RpSample& q) {
    const double m = q.r * q.r * q.rdot;  // the source strength R^2 R'
    return s * std::numbers::pi * p.rho * m * m / (p.standoff * p.standoff);
  };
  double impulse = 0.0;
  for (std::size_t k = 1; k < history.size() && history[k - 1].t < t_end; ++k) {
    const RpSample& a = history[k - 1];
    const RpSample& b = history[k];
    const double tb = std::min(b.t, t_end);
    const double fb =
        b.t <= t_end ? force(b) : force(a) + (force(b) - force(a)) * (tb - a.t) / (b.t - a.t);
    impulse += 0.5 * (force(a) + fb) * (tb - a.t);
  }
  return impulse;
}

}  // namespace uwx::bubble
