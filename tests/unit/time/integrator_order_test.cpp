// The time integrators on the harmonic oscillator a = -omega^2 x (issue 16 item 7):
//  - the modified predictor-corrector of lib/time/predictor_corrector.hpp (thesis eqs. 2.34-2.35)
//    driven as StageCore::step_predictor_corrector drives it: a^n at x^n, advance_from_start by
//    dt/2, a at x^{n+1/2}, advance_from_start by dt from the step's start;
//  - the position-Verlet drift-kick-drift of StageCore::step_position_verlet, written out here.
// For the oscillator one step of either is a linear map of (x, v); its entries, with
// s = (omega dt)^2, are derived in the comments and checked to rounding.
//
// The predictor-corrector as written (x^{n+1} = x^n + dt v^{n+1}) is FIRST order: its x^{n+1}
// = (1 - s + s^2/4) x^n + ... against the exact (1 - s/2 + ...) x^n, a local error s x/2 =
// O(dt^2), and its map has determinant 1 - s/2 < 1 (the amplitude is damped by sqrt(1 - s/2) a
// step, a numerical damping rate omega^2 dt/4). The order test pins that measured order, 1.
// Position Verlet is second order and symplectic (determinant 1): its energy stays bounded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/particles.hpp"
#include "time/predictor_corrector.hpp"

namespace uwx {
namespace {

constexpr double kOmega = 2.0 * std::numbers::pi;  // period 1

template <int D>
void oscillator_acceleration(const ParticleSet<D>& ps, std::vector<Vec<D>>& a) {
  a.resize(ps.n_owned);
  for (std::size_t i = 0; i < ps.n_owned; ++i) a[i] = -kOmega * kOmega * ps.x[i];
}

/// One step of the modified predictor-corrector, in StageCore::step_predictor_corrector's order
/// (no walls, summation density: rho is left alone).
template <int D>
void step_predictor_corrector(ParticleSet<D>& ps, StepStart<D>& start, double dt) {
  std::vector<Vec<D>> a;
  const std::vector<double> drho(ps.n_owned, 0.0);
  oscillator_acceleration(ps, a);  // a^n at x^n
  start.save(ps);
  advance_from_start(ps, start, a, drho, false, 0.5 * dt);  // thesis eq. 2.34
  oscillator_acceleration(ps, a);                           // at x^{n+1/2}
  advance_from_start(ps, start, a, drho, false, dt);        // thesis eq. 2.35
}

/// One drift-kick-drift step as StageCore::step_position_verlet takes it: x* = x + dt/2 v,
/// v += dt a(x*), x = x* + dt/2 v.
template <int D>
void step_position_verlet(ParticleSet<D>& ps, double dt) {
  std::vector<Vec<D>> a;
  for (std::size_t i = 0; i < ps.n_owned; ++i) ps.x[i] += (0.5 * dt) * ps.v[i];
  oscillator_acceleration(ps, a);  // at x*
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    ps.v[i] += dt * a[i];
    ps.x[i] += (0.5 * dt) * ps.v[i];
  }
}

/// Three 3D oscillators with different amplitudes and phases.
ParticleSet<3> three_oscillators() {
  ParticleSet<3> ps;
  ps.resize(3);
  ps.n_owned = 3;
  ps.x = {Vec<3>(1.0, -0.5, 0.2), Vec<3>(0.0, 0.3, -1.2), Vec<3>(-0.7, 0.0, 0.4)};
  ps.v = {Vec<3>(0.3, 2.0, -1.0), Vec<3>(-4.0, 0.0, 1.5), Vec<3>(0.0, -2.5, 3.0)};
  for (std::size_t i = 0; i < 3; ++i) ps.rho[i] = 1000.0;
  return ps;
}

/// max over particles of sqrt(|x - x_exact|^2 + |v - v_exact|^2/omega^2) at time t.
double oscillator_error(const ParticleSet<3>& ps, const ParticleSet<3>& ps0, double t) {
  double err = 0.0;
  const double c = std::cos(kOmega * t), s = std::sin(kOmega * t);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const Vec<3> xe = c * ps0.x[i] + (s / kOmega) * ps0.v[i];
    const Vec<3> ve = -kOmega * s * ps0.x[i] + c * ps0.v[i];
    err = std::max(err, std::sqrt((ps.x[i] - xe).squaredNorm() +
                                  (ps.v[i] - ve).squaredNorm() / (kOmega * kOmega)));
  }
  return err;
}

/// Global errors at t_end = 1 (one period) for dt = 1/100, 1/200, 1/400; returns the two observed
/// orders log2(e(dt)/e(dt/2)).
template <class Step>
std::vector<double> observed_orders(const char* name, Step&& step) {
  const ParticleSet<3> ps0 = three_oscillators();
  std::vector<double> errors;
  for (const int n : {100, 200, 400}) {
    ParticleSet<3> ps = ps0;
    const double dt = 1.0 / n;
    for (int k = 0; k < n; ++k) step(ps, dt);
    errors.push_back(oscillator_error(ps, ps0, n * dt));
  }
  std::vector<double> orders;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    if (k > 0) orders.push_back(std::log2(errors[k - 1] / errors[k]));
    std::printf("%s: dt = 1/%d  error %.6e", name, 100 << k, errors[k]);
    if (k > 0) std::printf("  order %.4f", orders.back());
    std::printf("\n");
  }
  return orders;
}

/// One step's map of (x, v) for the 1D oscillator: column 0 from (1, 0), column 1 from (0, 1).
struct Map2 {
  double xx, xv, vx, vv;  // x' = xx x + xv v, v' = vx x + vv v
  double det() const { return xx * vv - xv * vx; }
};
template <class Step>
Map2 one_step_map(double dt, Step&& step) {
  ParticleSet<1> ps;
  ps.resize(2);
  ps.n_owned = 2;
  ps.x[0][0] = 1.0;
  ps.v[0][0] = 0.0;
  ps.x[1][0] = 0.0;
  ps.v[1][0] = 1.0;
  step(ps, dt);
  return {ps.x[0][0], ps.x[1][0], ps.v[0][0], ps.v[1][0]};
}

TEST(IntegratorPredictorCorrector, AdvanceFromStartFollowsEqs234And235) {
  // v = v^n + frac dt a, then x = x^n + frac dt v with the NEW v (the "modified" part), rho only
  // with the continuity density, all from the saved start (not from the current state), owned
  // particles only. Dyadic numbers: every result is exact.
  ParticleSet<2> ps;
  ps.resize(3);
  ps.n_owned = 2;
  ps.x = {Vec<2>(1.0, 2.0), Vec<2>(-3.0, 0.5), Vec<2>(9.0, 9.0)};  // [2]: a ghost
  ps.v = {Vec<2>(0.5, -0.25), Vec<2>(2.0, 1.0), Vec<2>(7.0, 7.0)};
  ps.rho = {1000.0, 1024.0, 5.0};
  StepStart<2> start;
  start.save(ps);
  ASSERT_EQ(start.x.size(), 2u);
  ASSERT_EQ(start.v.size(), 2u);
  ASSERT_EQ(start.rho.size(), 2u);
  const std::vector<Vec<2>> a = {Vec<2>(4.0, -8.0), Vec<2>(-16.0, 2.0)};
  const std::vector<double> drho = {16.0, -32.0};
  const double dt = 0.125;

  // Predict (frac = dt/2 = 1/16), summation density: rho stays what the particle has.
  ps.x[0] = Vec<2>(100.0, 100.0);  // the current state must not be used
  ps.v[0] = Vec<2>(100.0, 100.0);
  ps.rho[0] = 1234.0;
  advance_from_start(ps, start, a, drho, false, 0.5 * dt);
  EXPECT_EQ(ps.v[0], Vec<2>(0.5 + 4.0 / 16, -0.25 - 8.0 / 16));  // (0.75, -0.75)
  EXPECT_EQ(ps.x[0], Vec<2>(1.0 + 0.75 / 16, 2.0 - 0.75 / 16));  // new v
  EXPECT_EQ(ps.v[1], Vec<2>(2.0 - 16.0 / 16, 1.0 + 2.0 / 16));   // (1, 1.125)
  EXPECT_EQ(ps.x[1], Vec<2>(-3.0 + 1.0 / 16, 0.5 + 1.125 / 16));
  EXPECT_EQ(ps.rho[0], 1234.0);
  EXPECT_EQ(ps.rho[1], 1024.0);
  EXPECT_EQ(ps.x[2], Vec<2>(9.0, 9.0));  // the ghost is left alone
  EXPECT_EQ(ps.v[2], Vec<2>(7.0, 7.0));

  // Correct (frac = dt = 1/8) from the start, continuity density.
  advance_from_start(ps, start, a, drho, true, dt);
  EXPECT_EQ(ps.v[0], Vec<2>(0.5 + 4.0 / 8, -0.25 - 8.0 / 8));  // (1, -1.25)
  EXPECT_EQ(ps.x[0], Vec<2>(1.0 + 1.0 / 8, 2.0 - 1.25 / 8));
  EXPECT_EQ(ps.rho[0], 1000.0 + 16.0 / 8);
  EXPECT_EQ(ps.rho[1], 1024.0 - 32.0 / 8);
  EXPECT_EQ(ps.rho[2], 5.0);
}

TEST(IntegratorPredictorCorrector, OneStepMapOfTheOscillator) {
  // s = (omega dt)^2. Predict: v* = v - (dt/2) omega^2 x, x* = x + (dt/2) v* = (1 - s/4) x +
  // (dt/2) v. Correct: v' = v - dt omega^2 x* = -omega^2 dt (1 - s/4) x + (1 - s/2) v,
  // x' = x + dt v' = (1 - s + s^2/4) x + dt (1 - s/2) v. det = (1 - s/2) (1 - s + s^2/4 + s -
  // s^2/4) = 1 - s/2: the scheme contracts phase space (the exact flow and Verlet keep it).
  for (const double dt : {0.01, 0.05}) {
    const double s = kOmega * kOmega * dt * dt;
    const Map2 m = one_step_map(dt, [](ParticleSet<1>& ps, double h) {
      StepStart<1> start;
      step_predictor_corrector(ps, start, h);
    });
    EXPECT_NEAR(m.xx, 1.0 - s + 0.25 * s * s, 1e-15) << "dt " << dt;
    EXPECT_NEAR(m.xv, dt * (1.0 - 0.5 * s), 1e-15 * dt) << "dt " << dt;
    EXPECT_NEAR(m.vx, -kOmega * kOmega * dt * (1.0 - 0.25 * s), 1e-14 * kOmega * kOmega * dt);
    EXPECT_NEAR(m.vv, 1.0 - 0.5 * s, 1e-15) << "dt " << dt;
    EXPECT_NEAR(m.det(), 1.0 - 0.5 * s, 1e-14) << "dt " << dt;
  }
}

TEST(IntegratorPredictorCorrector, ObservedOrderOnTheOscillatorIsOne) {
  // Measured: errors 1.33e-1, 6.80e-2, 3.44e-2 at dt = 1/100, 1/200, 1/400 (orders 0.966,
  // 0.983): first order, from x^{n+1} = x^n + dt v^{n+1} (see the top of the file), not 2.
  // (Position Verlet on the same oscillators: 1.46e-3, 3.65e-4, 9.12e-5.)
  StepStart<3> start;
  const std::vector<double> orders = observed_orders(
      "predictor-corrector",
      [&](ParticleSet<3>& ps, double dt) { step_predictor_corrector(ps, start, dt); });
  for (const double p : orders) EXPECT_NEAR(p, 1.0, 0.1);
}

TEST(IntegratorPositionVerlet, OneStepMapIsSymplectic) {
  // x* = x + (dt/2) v, v' = v - dt omega^2 x* = -omega^2 dt x + (1 - s/2) v,
  // x' = x* + (dt/2) v' = (1 - s/2) x + dt (1 - s/4) v; det = (1 - s/2)^2 + s (1 - s/4) = 1.
  for (const double dt : {0.01, 0.05}) {
    const double s = kOmega * kOmega * dt * dt;
    const Map2 m =
        one_step_map(dt, [](ParticleSet<1>& ps, double h) { step_position_verlet(ps, h); });
    EXPECT_NEAR(m.xx, 1.0 - 0.5 * s, 1e-15) << "dt " << dt;
    EXPECT_NEAR(m.xv, dt * (1.0 - 0.25 * s), 1e-15 * dt) << "dt " << dt;
    EXPECT_NEAR(m.vx, -kOmega * kOmega * dt, 1e-14 * kOmega * kOmega * dt) << "dt " << dt;
    EXPECT_NEAR(m.vv, 1.0 - 0.5 * s, 1e-15) << "dt " << dt;
    EXPECT_NEAR(m.det(), 1.0, 1e-14) << "dt " << dt;
  }
}

TEST(IntegratorPositionVerlet, ObservedOrderOnTheOscillatorIsTwo) {
  const std::vector<double> orders = observed_orders(
      "position Verlet", [](ParticleSet<3>& ps, double dt) { step_position_verlet(ps, dt); });
  for (const double p : orders) EXPECT_NEAR(p, 2.0, 0.1);
}

TEST(IntegratorPositionVerlet, EnergyStaysBoundedOverAThousandPeriods) {
  // 1000 periods at dt = 1/50. The map keeps Htilde = ((1 - s/4) v^2 + omega^2 x^2)/2 exactly,
  // so E = (v^2 + omega^2 x^2)/2 only oscillates: |E/E0 - 1| <= 1/(1 - s/4) - 1 = s/(4 - s)
  // (0.40 % here), no drift.
  const double dt = 1.0 / 50, s = kOmega * kOmega * dt * dt;
  ParticleSet<3> ps = three_oscillators();
  const auto energy = [&](std::size_t i, double kin_factor) {
    return 0.5 * (kin_factor * ps.v[i].squaredNorm() + kOmega * kOmega * ps.x[i].squaredNorm());
  };
  std::vector<double> e0, h0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    e0.push_back(energy(i, 1.0));
    h0.push_back(energy(i, 1.0 - 0.25 * s));
  }
  double max_de = 0.0, max_dh = 0.0;
  for (int k = 0; k < 50 * 1000; ++k) {
    step_position_verlet(ps, dt);
    for (std::size_t i = 0; i < ps.n_owned; ++i) {
      max_de = std::max(max_de, std::abs(energy(i, 1.0) / e0[i] - 1.0));
      max_dh = std::max(max_dh, std::abs(energy(i, 1.0 - 0.25 * s) / h0[i] - 1.0));
    }
  }
  std::printf(
      "position Verlet, 1000 periods: max |E/E0 - 1| %.4e (bound %.4e), "
      "max |Htilde/Htilde0 - 1| %.2e\n",
      max_de, s / (4.0 - s), max_dh);
  EXPECT_LE(max_de, s / (4.0 - s));
  EXPECT_GT(max_de, 0.25 * s / (4.0 - s));  // E itself is not the invariant
  EXPECT_LT(max_dh, 1e-11);
}

}  // namespace
}  // namespace uwx
