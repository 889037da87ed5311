// The Dormand-Prince integrator (order, error control) and the Rayleigh-Plesset / Keller-Miksis
// solver: analytic limits (Rayleigh collapse, Minnaert frequency with surface tension), energy
// conservation, the Keller-Miksis -> Rayleigh-Plesset limit, damping, errors, and the thesis's
// CASE 1 (§3.4, Table 3.3).
#include "bubble/rayleigh_plesset.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bubble/dopri5.hpp"
#include "bubble/empirical.hpp"

namespace uwx::bubble {
namespace {

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// Thesis §3.4 CASE 1: the transition state of 60.2 g TNT at 3.5 m.
RpParams case1() {
  RpParams p;
  p.p0 = 80.330e6;
  p.r0 = 0.0446498;
  p.depth = 3.5;
  return p;
}

// x'' = -x from (1, 0) to t = 1 in n fixed steps: the error of x(1) = cos 1.
double oscillator_error(int n) {
  auto f = [](double, const OdeState<2>& y) { return OdeState<2>{y[1], -y[0]}; };
  OdeState<2> y{1.0, 0.0};
  OdeState<2> d = f(0.0, y);
  const double h = 1.0 / n;
  for (int k = 0; k < n; ++k) {
    const auto s = dopri5_step(f, k * h, y, d, h);
    y = s.y;
    d = s.dydt;
  }
  return std::abs(y[0] - std::cos(1.0));
}

TEST(RayleighPlessetIntegrator, FifthOrder) {
  const double e1 = oscillator_error(10), e2 = oscillator_error(20), e3 = oscillator_error(40);
  EXPECT_NEAR(std::log2(e1 / e2), 5.0, 0.25);
  EXPECT_NEAR(std::log2(e2 / e3), 5.0, 0.25);
  EXPECT_LT(e3, 1e-9);
}

TEST(RayleighPlessetIntegrator, ErrorEstimateIsFourthOrderLocal) {
  // The embedded estimate of one step from t = 0 scales as h^5 (local error of the 4th-order pair).
  auto f = [](double t, const OdeState<1>& y) { return OdeState<1>{std::cos(t) * y[0]}; };
  const OdeState<1> y{1.0};
  const double a = std::abs(dopri5_step(f, 0.3, y, f(0.3, y), 0.2).err[0]);
  const double b = std::abs(dopri5_step(f, 0.3, y, f(0.3, y), 0.1).err[0]);
  EXPECT_NEAR(std::log2(a / b), 5.0, 0.4);
}

TEST(RayleighPlessetIntegrator, ToleranceConvergence) {
  RpOptions loose, tight;
  loose.rtol = 1e-7;
  tight.rtol = 1e-11;
  const auto a = solve_rayleigh_plesset(case1(), loose);
  const auto b = solve_rayleigh_plesset(case1(), tight);
  EXPECT_LT(rel(a.r_max, b.r_max), 1e-6);
  EXPECT_LT(rel(a.t_r_max, b.t_r_max), 1e-6);
  EXPECT_LT(rel(a.t_min, b.t_min), 1e-6);
  EXPECT_GT(b.steps, a.steps);
}

TEST(RayleighPlesset, RayleighCollapseTime) {
  // An empty cavity of radius Rmax at rest collapses in 0.91468 Rmax sqrt(rho / dp) (Rayleigh
  // 1917). A trace of gas stops the collapse at a finite radius (R_min ~ 6e-4 Rmax for
  // P0 = 1e-3 dp, 3e-5 Rmax for 1e-4 dp) and delays it slightly; the delay shrinks with P0.
  RpParams p;
  p.r0 = 1.0;
  p.p_atm = 1e5;
  p.depth = 0.0;
  const double t_rayleigh = 0.914681 * 1.0 * std::sqrt(1000.0 / 1e5);
  p.p0 = 100.0;
  const auto a = solve_rayleigh_plesset(p);
  p.p0 = 10.0;
  const auto r = solve_rayleigh_plesset(p);
  EXPECT_LT(rel(a.t_min, t_rayleigh), 1.5e-3) << "t_min = " << a.t_min;
  EXPECT_LT(rel(r.t_min, t_rayleigh), 2e-4) << "t_min = " << r.t_min;
  EXPECT_LT(rel(r.t_min, t_rayleigh), 0.5 * rel(a.t_min, t_rayleigh));
  EXPECT_LT(r.r_min, 1e-4);
  // The start collapses, so the period ends at the next maximum, back at R0.
  EXPECT_DOUBLE_EQ(r.period, r.t_r_max);
  EXPECT_LT(rel(r.r_max, 1.0), 1e-6);
  EXPECT_LT(rel(r.t_r_max, 2.0 * r.t_min), 1e-6);
}

TEST(RayleighPlesset, EmptyCavityCollapseIsAClearError) {
  RpParams p;
  p.r0 = 1.0;
  p.p0 = 0.0;  // no gas: R -> 0 in finite time
  RpOptions o;
  o.max_steps = 20000;
  try {
    solve_rayleigh_plesset(p, o);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("Rayleigh-Plesset"), std::string::npos) << e.what();
  }
}

TEST(RayleighPlesset, MinnaertFrequencyWithSurfaceTension) {
  // Small oscillation about equilibrium Re (gas pressure pe = P_ref + 2 sigma/Re):
  // omega^2 = (3 gamma pe - 2 sigma/Re) / (rho Re^2).
  const double re = 1e-4, sigma = 0.0725, pref = 101325.0, eps = 1e-3;
  RpParams p;
  p.sigma = sigma;
  p.r0 = re * (1.0 + eps);
  const double pe = pref + 2.0 * sigma / re;
  p.p0 = pe * std::pow(1.0 + eps, -3.0 * p.gamma);
  const double omega = std::sqrt((3.0 * p.gamma * pe - 2.0 * sigma / re) / (1000.0 * re * re));
  const auto r = solve_rayleigh_plesset(p);
  EXPECT_LT(rel(r.period, 2.0 * std::numbers::pi / omega), 1e-4) << r.period;
  EXPECT_NEAR(r.r_min / re - 1.0, -eps, 0.02 * eps);
  // Without the surface tension the frequency is Minnaert's, and differs.
  RpParams q = p;
  q.sigma = 0.0;
  q.p0 = pref * std::pow(1.0 + eps, -3.0 * q.gamma);
  const auto s = solve_rayleigh_plesset(q);
  const double minnaert = std::sqrt(3.0 * q.gamma * pref / (1000.0 * re * re));
  EXPECT_LT(rel(s.period, 2.0 * std::numbers::pi / minnaert), 1e-4);
  EXPECT_GT(rel(s.period, r.period), 1e-3);
}

TEST(RayleighPlesset, EnergyIsConserved) {
  // 2 pi rho R^3 R'^2 + 4/3 pi R^3 P_ref + P_B V / (gamma - 1) is constant without viscosity.
  RpOptions o;
  o.history = true;
  const RpParams p = case1();
  const auto r = solve_rayleigh_plesset(p, o);
  auto energy = [&](const RpSample& s) {
    const double v = sphere_volume(s.r);
    return 2.0 * std::numbers::pi * p.rho * s.r * s.r * s.r * s.rdot * s.rdot + v * p.p_ref() +
           s.p_gas * v / (p.gamma - 1.0);
  };
  const double e0 = energy(r.history.front());
  double worst = 0.0;
  for (const auto& s : r.history) worst = std::max(worst, rel(energy(s), e0));
  EXPECT_LT(worst, 1e-7);
  // Undamped: the minimum is back at R0, at twice the time of the maximum.
  EXPECT_LT(rel(r.r_min, p.r0), 1e-6);
  EXPECT_LT(rel(r.t_min, 2.0 * r.t_r_max), 1e-7);
  EXPECT_DOUBLE_EQ(r.period, r.t_min);
  // History: t increasing, R within [R0, Rmax].
  for (std::size_t k = 1; k < r.history.size(); ++k) {
    ASSERT_GT(r.history[k].t, r.history[k - 1].t);
    ASSERT_LE(r.history[k].r, r.r_max * (1.0 + 1e-12));
  }
}

TEST(RayleighPlesset, Case1AgainstTheThesis) {
  // Thesis §3.4: Rmax = 0.5640 m, half period 0.04565 s.
  const auto r = solve_rayleigh_plesset(case1());
  EXPECT_LT(rel(r.r_max, 0.5640), 0.005) << r.r_max;
  EXPECT_LT(rel(r.t_r_max, 0.04565), 0.02) << r.t_r_max;
  // The values this solver gives (docs/validation.md), to 1e-5.
  EXPECT_NEAR(r.r_max, 0.564057, 6e-6);
  EXPECT_NEAR(r.t_r_max, 0.0463250, 5e-7);
  EXPECT_NEAR(r.p_at_r_max, adiabatic_pressure(80.330e6, 0.0446498, r.r_max), 1e-9);
}

TEST(RayleighPlesset, KellerMiksisTendsToRayleighPlesset) {
  const auto rp = solve_rayleigh_plesset(case1());
  RpParams km = case1();
  km.keller_miksis = true;
  km.c = 1e9;
  const auto a = solve_rayleigh_plesset(km);
  EXPECT_LT(rel(a.r_max, rp.r_max), 1e-6);
  EXPECT_LT(rel(a.t_r_max, rp.t_r_max), 1e-6);
  EXPECT_LT(rel(a.t_min, rp.t_min), 1e-6);
  // In water (c = 1500 m/s) the radiated sound takes energy: a smaller Rmax, and the bubble
  // does not collapse back to R0.
  km.c = 1500.0;
  const auto b = solve_rayleigh_plesset(km);
  EXPECT_LT(b.r_max, rp.r_max);
  EXPECT_GT(b.r_min, 1.05 * km.r0);
}

TEST(RayleighPlesset, ViscosityDamps) {
  const auto rp = solve_rayleigh_plesset(case1());
  RpParams p = case1();
  p.mu = 1.0;  // a thousand times water's, so that the effect is visible
  const auto v = solve_rayleigh_plesset(p);
  EXPECT_LT(v.r_max, rp.r_max);
  EXPECT_GT(v.r_min, p.r0);
  // With Keller-Miksis too (the viscous R'' term on the left-hand side), c -> infinity.
  p.keller_miksis = true;
  p.c = 1e9;
  const auto k = solve_rayleigh_plesset(p);
  EXPECT_LT(rel(k.r_max, v.r_max), 1e-6);
  EXPECT_LT(rel(k.r_min, v.r_min), 1e-5);
}

TEST(RayleighPlesset, BadParameters) {
  RpParams p = case1();
  p.r0 = -1.0;
  EXPECT_THROW(solve_rayleigh_plesset(p), std::invalid_argument);
  p = case1();
  p.rho = 0.0;
  EXPECT_THROW(solve_rayleigh_plesset(p), std::invalid_argument);
  p = case1();
  p.p0 = p.p_ref();  // at rest in equilibrium: nothing to integrate
  EXPECT_THROW(solve_rayleigh_plesset(p), std::invalid_argument);
}

}  // namespace
}  // namespace uwx::bubble

namespace uwx::bubble {
namespace {

// A nearly empty cavity (P0 = 1e-4 dp) of Rmax = 1 m at rest, at stand-off gamma from a plane
// boundary: the collapse time over the unbounded one's.
double prolongation(RpParams::Boundary b, double gamma, double far_field = INFINITY) {
  RpParams p;
  p.r0 = 1.0;
  p.p_atm = 1e5;
  p.p0 = 10.0;
  const double free = solve_rayleigh_plesset(p).t_min;
  p.boundary = b;
  p.standoff = gamma;
  p.far_field = far_field;
  return solve_rayleigh_plesset(p).t_min / free;
}

}  // namespace

TEST(RayleighPlesset, AWallProlongsTheCollapseAsRattraySays) {
  // To first order in 1/gamma, k = 1 + 0.205/gamma (Rattray 1951); the image model's next
  // orders make it a little larger close to the wall.
  for (const double g : {20.0, 50.0}) {
    const double k = prolongation(RpParams::Boundary::rigid_wall, g);
    EXPECT_NEAR((k - 1.0) * g, 0.205, 0.205 * 0.05) << "gamma " << g;
  }
  EXPECT_GT(prolongation(RpParams::Boundary::rigid_wall, 2.0), 1.09);
  EXPECT_LT(prolongation(RpParams::Boundary::rigid_wall, 2.0), 1.11);
}

TEST(RayleighPlesset, AFreeSurfaceShortensItByAsMuch) {
  for (const double g : {20.0, 50.0}) {
    const double k = prolongation(RpParams::Boundary::free_surface, g);
    EXPECT_NEAR((1.0 - k) * g, 0.205, 0.205 * 0.05) << "gamma " << g;
  }
}

TEST(RayleighPlesset, TheImagesKelvinImpulseOverACollapse) {
  // A nearly empty cavity far from the boundary (gamma = 50, where the image hardly changes
  // R(t)): I gamma^2 / (Rmax^3 sqrt(rho dp)) = pi sqrt(2/3) B(7/6, 3/2) / 3 = 0.4672 over the
  // Rayleigh collapse (from R^4 R'^2 = (2 dp / 3 rho) Rmax^3 R (1 - R^3 / Rmax^3)), towards a
  // wall and away from a free surface; none without a boundary.
  for (const auto b : {RpParams::Boundary::rigid_wall, RpParams::Boundary::free_surface}) {
    RpParams p;
    p.r0 = 1.0;
    p.p_atm = 1e5;
    p.p0 = 10.0;
    p.boundary = b;
    p.standoff = 50.0;
    RpOptions o;
    o.history = true;
    o.max_step = 1e-5;
    const RpResult r = solve_rayleigh_plesset(p, o);
    const double unit = std::sqrt(p.rho * (p.p_ref() - p.p0)) / (50.0 * 50.0);
    const double sign = b == RpParams::Boundary::rigid_wall ? 1.0 : -1.0;
    EXPECT_NEAR(sign * image_kelvin_impulse(p, r.history, r.t_min) / unit, 0.4672, 0.4672 * 0.01);
    // Most of it comes late: by half the collapse time (R still ~0.87 Rmax) less than 0.2.
    EXPECT_LT(sign * image_kelvin_impulse(p, r.history, 0.5 * r.t_min) / unit, 0.2);
    p.boundary = RpParams::Boundary::none;
    EXPECT_EQ(image_kelvin_impulse(p, r.history, r.t_min), 0.0);
  }
}

TEST(RayleighPlesset, AConstantPressureFarFieldTakesTheWallsImageWithIt) {
  // A constant pressure at R_o shortens the collapse; with the wall's image twice as much (the
  // far field sees both sources), so the wall's prolongation over the same far field shrinks:
  // by 2 d / R_o to first order.
  const double free_far = prolongation(RpParams::Boundary::none, 0.0, 10.0);
  EXPECT_LT(free_far, 1.0);
  const double wall = prolongation(RpParams::Boundary::rigid_wall, 3.0);
  const double wall_far = prolongation(RpParams::Boundary::rigid_wall, 3.0, 20.0) /
                          prolongation(RpParams::Boundary::none, 0.0, 20.0);
  EXPECT_LT(wall_far, wall);
  EXPECT_NEAR((wall_far - 1.0) / (wall - 1.0), 1.0 - 2.0 * 3.0 / 20.0, 0.05);
  RpParams p;
  p.r0 = 1.0;
  p.p0 = 10.0;
  p.keller_miksis = true;
  p.boundary = RpParams::Boundary::rigid_wall;
  p.standoff = 2.0;
  EXPECT_THROW(solve_rayleigh_plesset(p), std::invalid_argument);  // a Rayleigh-Plesset term
}

}  // namespace uwx::bubble
