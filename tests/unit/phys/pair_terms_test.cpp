// The SPH pair terms of lib/phys/ (issue 16 item 7): for each, the i <-> j (anti)symmetry the
// physics asks for, the sign, and one pair computed by hand from the cited equation. The expected
// values use grad_i W_ij = (dW/dr) x_ij / r with dW/dr of the cubic spline written out below, not
// the library's fac, so they also check the convention grad_i W_ij = fac x_ij of every term.
// Lattice sums (uniform cubic lattice, h = 1.3 dx) check the continuum limits: -V grad p, the
// Laplacian of the viscosity, -rho div u, and the curvature 2/R of a sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kernel/cubic_spline.hpp"
#include "phys/continuity.hpp"
#include "phys/energy.hpp"
#include "phys/interface.hpp"
#include "phys/momentum.hpp"
#include "phys/surface_tension.hpp"
#include "phys/symmetric_kernel.hpp"
#include "phys/viscosity.hpp"

namespace uwx {
namespace {

constexpr double kPi = std::numbers::pi;

/// Cubic B-spline (Monaghan & Lattanzio 1985), written out for the expected values:
///   W = alpha_D/h^D {1 - 1.5 q^2 + 0.75 q^3 (q < 1); 0.25 (2 - q)^3 (1 <= q < 2)}
///   dW/dr = alpha_D/h^(D+1) {-3 q + 2.25 q^2 (q < 1); -0.75 (2 - q)^2 (1 <= q < 2)}
double cubic_alpha(int d) {
  return d == 1 ? 2.0 / 3.0 : d == 2 ? 10.0 / (7.0 * kPi) : 1.0 / kPi;
}
double cubic_w(int d, double r, double h) {
  const double q = r / h, a = cubic_alpha(d) / std::pow(h, d);
  if (q >= 2.0) return 0.0;
  return q < 1.0 ? a * (1.0 - 1.5 * q * q + 0.75 * q * q * q) : a * 0.25 * std::pow(2.0 - q, 3);
}
double cubic_dwdr(int d, double r, double h) {
  const double q = r / h, a = cubic_alpha(d) / std::pow(h, d + 1);
  if (q >= 2.0) return 0.0;
  return q < 1.0 ? a * (-3.0 * q + 2.25 * q * q) : a * (-0.75 * (2.0 - q) * (2.0 - q));
}

/// Each component within rel |b| (|b|: the vector's size, so a zero component is not exempt).
template <int D>
void expect_vec_near(const Vec<D>& a, const Vec<D>& b, double rel, const char* what) {
  for (int k = 0; k < D; ++k) EXPECT_NEAR(a[k], b[k], rel * b.norm()) << what << " component " << k;
}

/// |a - (a.e) e| with e = d/|d|: the part of a across the direction d (0 when a is along d).
double across(const Vec<3>& a, const Vec<3>& d) {
  const Vec<3> e = d.normalized();
  return (a - a.dot(e) * e).norm();
}

/// One 3D pair, water-like, |x_ij| = 1.0607 h (the q >= 1 branch), approaching (u_ij.x_ij < 0),
/// with different volumes, densities and pressures so that a swapped i, j shows.
struct Pair {
  static constexpr int D = 3;
  double h = 1.2e-3;
  CubicSplineKernel<3> kernel{1.2e-3};
  Vec<3> xi{0.3e-3, -0.2e-3, 0.1e-3}, xj{1.1e-3, 0.5e-3, -0.6e-3};
  Vec<3> ui{1.0, -2.0, 0.5}, uj{-3.0, 1.5, 2.0};
  double vol_i = 1.0e-9, vol_j = 0.8e-9;  // V = m/rho [m^3]
  double rho_i = 1000.0, rho_j = 1250.0;
  double p_i = 2.0e5, p_j = 7.5e6;
  double c_i = 1480.0, c_j = 1520.0;

  Vec<3> xij() const { return xi - xj; }
  Vec<3> uij() const { return ui - uj; }
  double r2() const { return xij().squaredNorm(); }
  double r() const { return xij().norm(); }
  double m_i() const { return rho_i * vol_i; }
  double m_j() const { return rho_j * vol_j; }
  double vx() const { return uij().dot(xij()); }
  double fac() const { return kernel.fac_r2(r2()); }  // what the stages pass
  /// grad_i W_ij from the written-out dW/dr: (dW/dr) x_ij / r.
  Vec<3> grad() const { return (cubic_dwdr(3, r(), h) / r()) * xij(); }
};

/// Calls f(x_ij, r^2) for the neighbours j (r < 2h, h = 1.3 dx) of a particle i at the origin
/// of a cubic lattice of spacing dx (x_ij = -x_j).
template <class F>
void for_each_lattice_neighbour(double dx, F&& f) {
  const double h = 1.3 * dx;
  for (int a = -3; a <= 3; ++a)
    for (int b = -3; b <= 3; ++b)
      for (int c = -3; c <= 3; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        const Vec<3> xij = -dx * Vec<3>(a, b, c);
        if (xij.squaredNorm() < 4.0 * h * h) f(xij, xij.squaredNorm());
      }
}

TEST(PairTerms, FixtureIsAnApproachingPairInTheOuterBranch) {
  const Pair s;
  EXPECT_GT(s.r() / s.h, 1.0);
  EXPECT_LT(s.r() / s.h, 2.0);
  EXPECT_LT(s.vx(), 0.0);
  EXPECT_LT(s.fac(), 0.0);
  // The library's fac x_ij is the written-out gradient (the other tests rely on the convention).
  expect_vec_near<3>(s.fac() * s.xij(), s.grad(), 1e-14, "grad W");
}

// ---- phys/momentum.hpp: Hu & Adams (2006) pressure force, thesis eq. 2.25 ------------------

TEST(PairTerms, PressureForceIsAntisymmetric) {
  // F_ji = -F_ij: swap p_i V_i^2 <-> p_j V_j^2 and x_ij -> -x_ij (Newton's third law).
  const Pair s;
  const double a = s.p_i * s.vol_i * s.vol_i, b = s.p_j * s.vol_j * s.vol_j;
  const Vec<3> fij = hu_adams_pressure_force<3>(a, b, s.fac(), s.xij());
  const Vec<3> fji = hu_adams_pressure_force<3>(b, a, s.fac(), -s.xij());
  EXPECT_LT((fij + fji).norm(), 1e-14 * fij.norm());
  EXPECT_GT(fij.norm(), 0.0);
}

TEST(PairTerms, PressureForceRepelsUnderCompressionAndAttractsUnderTension) {
  const Pair s;
  const double a = s.p_i * s.vol_i * s.vol_i, b = s.p_j * s.vol_j * s.vol_j;
  const Vec<3> f = hu_adams_pressure_force<3>(a, b, s.fac(), s.xij());
  EXPECT_GT(f.dot(s.xij()), 0.0);                   // pushes i away from j
  EXPECT_LT(across(f, s.xij()), 1e-14 * f.norm());  // along the line of centres
  EXPECT_LT(hu_adams_pressure_force<3>(-a, -b, s.fac(), s.xij()).dot(s.xij()), 0.0);
}

TEST(PairTerms, PressureForceHandComputed) {
  // Thesis eq. 2.25: m_i dv_i/dt += -(p_i V_i^2 + p_j V_j^2) grad_i W_ij.
  // p_i V_i^2 = 2e5 * 1e-18 = 2e-13, p_j V_j^2 = 7.5e6 * 0.64e-18 = 4.8e-12 (N m^4); q = r/h
  // = 1.06066, dW/dr = -0.75 (2 - q)^2/(pi h^4) = -1.01586e11 /m^4, grad_i W_ij = dW/dr x_ij/r
  // = (6.3851, 5.5869, -5.5869)e10 /m^4 (towards j); the force -5.0e-12 grad_i W_ij
  // = (-0.31925, -0.27935, 0.27935) N, away from j.
  const Pair s;
  const double pv_sum = 2.0e-13 + 4.8e-12;
  const Vec<3> expected = -pv_sum * s.grad();
  const Vec<3> f = hu_adams_pressure_force<3>(s.p_i * s.vol_i * s.vol_i, s.p_j * s.vol_j * s.vol_j,
                                              s.fac(), s.xij());
  expect_vec_near<3>(f, expected, 1e-14, "pressure force");
  EXPECT_NEAR(f[0], -0.31925, 1e-5);  // the number in the comment
}

TEST(PairTerms, PressureForceLatticeSumIsMinusVolumeTimesPressureGradient) {
  // p = p0 + g.x on a uniform lattice: sum_j F_ij = -V grad p = -V g (the constant p0 cancels).
  const double dx = 1e-3, vol = dx * dx * dx, p0 = 1e7;
  const Vec<3> g(3e8, -5e8, 8e8);  // Pa/m
  const CubicSplineKernel<3> k(1.3 * dx);
  Vec<3> f = Vec<3>::Zero();
  for_each_lattice_neighbour(dx, [&](const Vec<3>& xij, double r2) {
    const double pj = p0 + g.dot(-xij);  // x_i = 0, x_j = -x_ij
    f += hu_adams_pressure_force<3>(p0 * vol * vol, pj * vol * vol, k.fac_r2(r2), xij);
  });
  expect_vec_near<3>(f, (-vol * g).eval(), 0.02, "sum F vs -V grad p");  // lattice error 0.7 %
}

// ---- phys/viscosity.hpp: Hu & Adams (2006) viscous force, thesis eq. 2.29 -------------------

TEST(PairTerms, HuAdamsViscousForceIsAntisymmetric) {
  const Pair s;
  const double eta_i = 1.0e-3, eta_j = 1.8e-5, vi2 = s.vol_i * s.vol_i, vj2 = s.vol_j * s.vol_j;
  const double eps2h2 = 0.01 * s.h * s.h;
  const Vec<3> fij =
      hu_adams_viscous_force<3>(eta_i, eta_j, vi2, vj2, s.fac(), s.r2(), eps2h2, s.uij());
  const Vec<3> fji =
      hu_adams_viscous_force<3>(eta_j, eta_i, vj2, vi2, s.fac(), s.r2(), eps2h2, -s.uij());
  EXPECT_GT(fij.norm(), 0.0);
  EXPECT_LT((fij + fji).norm(), 1e-14 * fij.norm());
}

TEST(PairTerms, HuAdamsViscousForceOpposesRelativeVelocity) {
  // The force on i is along -u_ij (it damps the relative motion, whatever the direction of
  // x_ij); an inviscid neighbour (eta_j = 0) exerts none; two inviscid ones give 0, not NaN.
  const Pair s;
  const double vi2 = s.vol_i * s.vol_i, vj2 = s.vol_j * s.vol_j, eps2h2 = 0.01 * s.h * s.h;
  const Vec<3> f =
      hu_adams_viscous_force<3>(1.0e-3, 1.8e-5, vi2, vj2, s.fac(), s.r2(), eps2h2, s.uij());
  EXPECT_LT(f.dot(s.uij()), 0.0);
  EXPECT_LT(across(f, s.uij()), 1e-14 * f.norm());
  const Vec<3> f_sep =  // a receding pair is damped as well
      hu_adams_viscous_force<3>(1.0e-3, 1.8e-5, vi2, vj2, s.fac(), s.r2(), eps2h2, -s.uij());
  EXPECT_GT(f_sep.dot(s.uij()), 0.0);
  const Vec<3> f0 =
      hu_adams_viscous_force<3>(1.0e-3, 0.0, vi2, vj2, s.fac(), s.r2(), eps2h2, s.uij());
  const Vec<3> f00 =
      hu_adams_viscous_force<3>(0.0, 0.0, vi2, vj2, s.fac(), s.r2(), eps2h2, s.uij());
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(f0[k], 0.0);
    EXPECT_EQ(f00[k], 0.0);
  }
}

TEST(PairTerms, HuAdamsViscousForceHandComputed) {
  // Thesis eq. 2.29: m_i dv_i/dt += 2 eta_i eta_j/(eta_i + eta_j) (V_i^2 + V_j^2)
  //                                  (x_ij . grad_i W_ij)/(r^2 + (eps h)^2) u_ij
  // water/air: eta_bar = 2 * 1e-3 * 1.8e-5 / 1.018e-3 = 3.5363e-5 Pa s (the harmonic mean, not
  // the arithmetic 5.09e-4); V_i^2 + V_j^2 = 1.64e-18 m^6; x_ij . grad W = r dW/dr
  // = -1.29297e8 /m^3, over r^2 + 0.01 h^2 = 1.6344e-6 m^2: -7.9110e13 /m^5; the coefficient
  // -4.58807e-9 N s/m times u_ij = (4, -3.5, -1.5) m/s: (-1.83523, 1.60582, 0.68821)e-8 N.
  const Pair s;
  const double eta_i = 1.0e-3, eta_j = 1.8e-5, eps2h2 = 0.01 * s.h * s.h;
  const double eta_bar = 2.0 * eta_i * eta_j / (eta_i + eta_j);
  const double x_grad = s.xij().dot(s.grad());  // = r dW/dr
  const Vec<3> expected = (eta_bar * (1.0e-18 + 0.64e-18) * x_grad / (s.r2() + eps2h2)) * s.uij();
  const Vec<3> f = hu_adams_viscous_force<3>(eta_i, eta_j, s.vol_i * s.vol_i, s.vol_j * s.vol_j,
                                             s.fac(), s.r2(), eps2h2, s.uij());
  expect_vec_near<3>(f, expected, 1e-14, "viscous force");
  EXPECT_NEAR(f[0], -1.83523e-8, 1e-13);
}

TEST(PairTerms, HuAdamsViscousForceLatticeSumIsEtaVolumeLaplacian) {
  // u = (y^2, 0, 0): laplacian u_x = 2, so sum_j F_ij = V eta (2, 0, 0) (Brookshaw's form;
  // eps = 0 here, the lattice has no r = 0 pair).
  const double dx = 1e-3, vol = dx * dx * dx, eta = 1e-3;
  const CubicSplineKernel<3> k(1.3 * dx);
  Vec<3> f = Vec<3>::Zero();
  for_each_lattice_neighbour(dx, [&](const Vec<3>& xij, double r2) {
    const double yj = -xij[1];
    const Vec<3> uij(0.0 - yj * yj, 0.0, 0.0);
    f += hu_adams_viscous_force<3>(eta, eta, vol * vol, vol * vol, k.fac_r2(r2), r2, 0.0, uij);
  });
  expect_vec_near<3>(f, Vec<3>(2.0 * eta * vol, 0.0, 0.0), 0.02, "sum F vs V eta lap u");
}

// ---- phys/viscosity.hpp: Monaghan (1992) Pi_ij, thesis eqs. 2.27-2.28 -----------------------
// Pi_ij = Pi_ji holds by construction (every argument is a pair-symmetric quantity), so it has
// no test of its own; the pair's momentum and energy balance is tested with the heating below.

TEST(PairTerms, MonaghanPiVanishesForRecedingPairs) {
  const Pair s;
  const double hu = s.h, eps2h2 = 0.01 * hu * hu, cbar = 1500, rhobar = 1125;
  EXPECT_EQ(monaghan_pi(-s.vx(), s.r2(), hu, eps2h2, cbar, rhobar, 1.0, 2.0), 0.0);
  EXPECT_EQ(monaghan_pi(0.0, s.r2(), hu, eps2h2, cbar, rhobar, 1.0, 2.0), 0.0);
  EXPECT_GT(monaghan_pi(s.vx(), s.r2(), hu, eps2h2, cbar, rhobar, 1.0, 2.0), 0.0);
  // Each part is positive alone for an approaching pair (phi < 0): -alpha cbar phi and beta phi^2.
  EXPECT_GT(monaghan_pi(s.vx(), s.r2(), hu, eps2h2, cbar, rhobar, 1.0, 0.0), 0.0);
  EXPECT_GT(monaghan_pi(s.vx(), s.r2(), hu, eps2h2, cbar, rhobar, 0.0, 2.0), 0.0);
}

TEST(PairTerms, MonaghanViscousForceOpposesApproach) {
  // The stages' force dv_i/dt = -m_j Pi_ij grad_i W_ij: it pushes an approaching pair apart.
  const Pair s;
  const double pi = monaghan_pi(s.vx(), s.r2(), s.h, 0.01 * s.h * s.h, 0.5 * (s.c_i + s.c_j),
                                0.5 * (s.rho_i + s.rho_j), 1.0, 2.0);
  const Vec<3> ai = -(s.m_j() * pi * s.fac()) * s.xij();
  EXPECT_LT(ai.dot(s.uij()), 0.0);
  EXPECT_GT(ai.dot(s.xij()), 0.0);
}

TEST(PairTerms, MonaghanPiHandComputed) {
  // Thesis eqs. 2.27-2.28 (Monaghan 1992): phi = h u_ij.x_ij/(r^2 + (eps h)^2),
  // Pi = (-alpha cbar phi + beta phi^2)/rhobar.
  // u_ij.x_ij = (4 * -0.8 + -3.5 * -0.7 + -1.5 * 0.7)e-3 = -1.8e-3 m^2/s, r^2 = 1.62e-6 m^2,
  // r^2 + 0.01 h^2 = 1.6344e-6 m^2: phi = 1.2e-3 * -1.8e-3 / 1.6344e-6 = -1.32159 m/s;
  // alpha = 1, beta = 2, cbar = 1500 m/s, rhobar = 1125 kg/m^3:
  // Pi = (1982.38 + 3.49321)/1125 = 1.76522 m^5/(kg s^2).
  const Pair s;
  const double vx = 4.0 * -0.8e-3 + -3.5 * -0.7e-3 + -1.5 * 0.7e-3;
  ASSERT_NEAR(s.vx(), vx, 1e-15);
  const double phi = s.h * vx / (1.62e-6 + 0.01 * 1.44e-6);
  const double expected = (-1.0 * 1500.0 * phi + 2.0 * phi * phi) / 1125.0;
  const double pi = monaghan_pi(s.vx(), s.r2(), s.h, 0.01 * s.h * s.h, 0.5 * (s.c_i + s.c_j),
                                0.5 * (s.rho_i + s.rho_j), 1.0, 2.0);
  EXPECT_NEAR(pi, expected, 1e-14 * expected);
  EXPECT_NEAR(pi, 1.76522, 1e-5);
}

// ---- phys/continuity.hpp: continuity rate, thesis eq. 2.21 ---------------------------------

TEST(PairTerms, ContinuityRateTermSignAndPairSymmetry) {
  // An approaching pair compresses (drho_i/dt > 0), a receding one expands; the kernel-weighted
  // divergence u_ij . grad_i W_ij is the same seen from i and from j (term/V_j = term_ji/V_i).
  const Pair s;
  const double tij = continuity_rate_term<3>(s.vol_j, s.fac(), s.xij(), s.uij());
  const double tji = continuity_rate_term<3>(s.vol_i, s.fac(), -s.xij(), -s.uij());
  EXPECT_GT(tij, 0.0);
  EXPECT_LT(continuity_rate_term<3>(s.vol_j, s.fac(), s.xij(), (-s.uij()).eval()), 0.0);
  EXPECT_NEAR(tij / s.vol_j, tji / s.vol_i, 1e-14 * tij / s.vol_j);
}

TEST(PairTerms, ContinuityRateTermHandComputed) {
  // Thesis eq. 2.21: drho_i/dt = rho_i sum_j V_j u_ij . grad_i W_ij; the pair's term (without
  // rho_i) is V_j u_ij . grad_i W_ij = V_j (dW/dr)/r u_ij . x_ij
  // = 0.8e-9 m^3 * (-7.98131e13 /m^5) * (-1.8e-3 m^2/s) = 114.931 /s.
  const Pair s;
  const double expected = 0.8e-9 * s.uij().dot(s.grad());
  const double t = continuity_rate_term<3>(s.vol_j, s.fac(), s.xij(), s.uij());
  EXPECT_NEAR(t, expected, 1e-14 * expected);
  EXPECT_NEAR(t, 114.931, 1e-3);
}

TEST(PairTerms, ContinuityLatticeSumIsMinusDivergence) {
  // u = lambda x (div u = 3 lambda): sum_j V_j u_ij . grad_i W_ij = -div u, so drho/dt = -rho div
  // u.
  const double dx = 1e-3, vol = dx * dx * dx, lambda = 250.0;
  const CubicSplineKernel<3> k(1.3 * dx);
  double sum = 0.0;
  for_each_lattice_neighbour(dx, [&](const Vec<3>& xij, double r2) {
    sum += continuity_rate_term<3>(vol, k.fac_r2(r2), xij, (lambda * xij).eval());
  });
  EXPECT_NEAR(sum, -3.0 * lambda, 0.02 * 3.0 * lambda);
}

// ---- phys/energy.hpp: pressure work and viscous heating, thesis eqs. 2.25-2.26 ---------------

TEST(PairTerms, PressureWorkBalancesThePressureForce) {
  // Semi-discrete energy conservation of one pair: the kinetic energy rate of the pressure
  // forces, u_i.F_ij + u_j.F_ji, plus the internal energy rate m_i de_i + m_j de_j = 0. The term
  // is the same for i and j (pv_sum and u_ij.x_ij are pair-symmetric).
  const Pair s;
  const double a = s.p_i * s.vol_i * s.vol_i, b = s.p_j * s.vol_j * s.vol_j;
  const Vec<3> fij = hu_adams_pressure_force<3>(a, b, s.fac(), s.xij());
  const Vec<3> fji = hu_adams_pressure_force<3>(b, a, s.fac(), -s.xij());
  const double work_i = pressure_work_term(a + b, s.fac(), s.vx());
  const double work_j = pressure_work_term(b + a, s.fac(), (-s.uij()).dot(-s.xij()));
  const double kinetic = s.ui.dot(fij) + s.uj.dot(fji);
  EXPECT_NEAR(kinetic + work_i + work_j, 0.0, 1e-14 * std::abs(kinetic));
  EXPECT_GT(std::abs(kinetic), 0.0);
}

TEST(PairTerms, PressureWorkHeatsUnderCompression) {
  const Pair s;
  const double pv = s.p_i * s.vol_i * s.vol_i + s.p_j * s.vol_j * s.vol_j;
  EXPECT_GT(pressure_work_term(pv, s.fac(), s.vx()), 0.0);   // approaching: p dV < 0, heats
  EXPECT_LT(pressure_work_term(pv, s.fac(), -s.vx()), 0.0);  // receding: cools
}

TEST(PairTerms, PressureWorkHandComputed) {
  // Thesis eq. 2.25, third line (sigma = -p): m_i de_i/dt += 1/2 (p_i V_i^2 + p_j V_j^2)
  // u_ij . grad_i W_ij = 0.5 * 5.0e-12 N m^4 * 1.43664e11 /(m^3 s) = 0.359159 W.
  const Pair s;
  const double expected = 0.5 * (2.0e-13 + 4.8e-12) * s.uij().dot(s.grad());
  const double w =
      pressure_work_term(s.p_i * s.vol_i * s.vol_i + s.p_j * s.vol_j * s.vol_j, s.fac(), s.vx());
  EXPECT_NEAR(w, expected, 1e-14 * expected);
  EXPECT_NEAR(w, 0.359159, 1e-6);
}

TEST(PairTerms, ViscousHeatingBalancesTheMonaghanForce) {
  // Force dv_i/dt = -m_j Pi grad_i W_ij (and j's with m_i, grad_j W_ji = -grad_i W_ij), heating
  // de_i/dt = viscous_heating_term(m_j, ...), de_j/dt = viscous_heating_term(m_i, ...):
  // m_i u_i.a_i + m_j u_j.a_j + m_i de_i + m_j de_j = 0, and the pair's momentum is kept.
  const Pair s;
  const double pi = monaghan_pi(s.vx(), s.r2(), s.h, 0.01 * s.h * s.h, 0.5 * (s.c_i + s.c_j),
                                0.5 * (s.rho_i + s.rho_j), 1.0, 2.0);
  ASSERT_GT(pi, 0.0);
  const Vec<3> ai = -(s.m_j() * pi * s.fac()) * s.xij();
  const Vec<3> aj = -(s.m_i() * pi * s.fac()) * (-s.xij());
  const double de_i = viscous_heating_term(s.m_j(), pi, s.fac(), s.vx());
  const double de_j = viscous_heating_term(s.m_i(), pi, s.fac(), s.vx());
  const double kinetic = s.m_i() * s.ui.dot(ai) + s.m_j() * s.uj.dot(aj);
  EXPECT_LT(kinetic, 0.0);  // the viscosity takes kinetic energy...
  EXPECT_NEAR(kinetic + s.m_i() * de_i + s.m_j() * de_j, 0.0, 1e-14 * std::abs(kinetic));
  EXPECT_LT((s.m_i() * ai + s.m_j() * aj).norm(), 1e-14 * (s.m_i() * ai).norm());
}

TEST(PairTerms, ViscousHeatingIsPositiveOrZero) {
  const Pair s;
  const double eps2h2 = 0.01 * s.h * s.h;
  const double pi = monaghan_pi(s.vx(), s.r2(), s.h, eps2h2, 1500, 1125, 1.0, 2.0);
  EXPECT_GT(viscous_heating_term(s.m_j(), pi, s.fac(), s.vx()), 0.0);  // ...and heats
  const double pi_sep = monaghan_pi(-s.vx(), s.r2(), s.h, eps2h2, 1500, 1125, 1.0, 2.0);
  EXPECT_EQ(viscous_heating_term(s.m_j(), pi_sep, s.fac(), -s.vx()), 0.0);
}

TEST(PairTerms, ViscousHeatingHandComputed) {
  // Thesis eq. 2.26 with the force -m_j Pi_ij grad_i W_ij: de_i/dt += 1/2 m_j Pi_ij u_ij .
  // grad_i W_ij = 0.5 * 1.0e-6 kg * 1.76522 m^5/(kg s^2) * 1.43664e11 /(m^3 s) = 1.26799e5 W/kg
  // (m_j = 1250 * 0.8e-9 kg).
  const Pair s;
  const double pi = monaghan_pi(s.vx(), s.r2(), s.h, 0.01 * s.h * s.h, 1500, 1125, 1.0, 2.0);
  const double expected = 0.5 * 1.0e-6 * pi * s.uij().dot(s.grad());
  const double q = viscous_heating_term(s.m_j(), pi, s.fac(), s.vx());
  EXPECT_NEAR(q, expected, 1e-14 * expected);
  EXPECT_NEAR(q, 1.26799e5, 1.0);
}

// ---- phys/interface.hpp: interface sharpness force, thesis eq. 2.33 -------------------------

TEST(PairTerms, InterfaceForceIsAntisymmetricAndRepulsive) {
  // Repulsive whatever the sign of p (|p| in place of p); zero with a zero coefficient, linear
  // in it.
  const Pair s;
  const double a = std::abs(-3.0e5) * s.vol_i * s.vol_i, b = std::abs(s.p_j) * s.vol_j * s.vol_j;
  const Vec<3> fij = interface_sharpness_force<3>(0.08, a, b, s.fac(), s.xij());
  const Vec<3> fji = interface_sharpness_force<3>(0.08, b, a, s.fac(), -s.xij());
  EXPECT_LT((fij + fji).norm(), 1e-14 * fij.norm());
  EXPECT_GT(fij.dot(s.xij()), 0.0);
  EXPECT_LT(across(fij, s.xij()), 1e-14 * fij.norm());
  EXPECT_EQ(interface_sharpness_force<3>(0.0, a, b, s.fac(), s.xij()).norm(), 0.0);
  expect_vec_near<3>(interface_sharpness_force<3>(0.16, a, b, s.fac(), s.xij()), (2.0 * fij).eval(),
                     1e-15, "twice the coefficient");
}

TEST(PairTerms, InterfaceForceHandComputed) {
  // Thesis eq. 2.33: m_i dv_i/dt += -0.08 (|p_i| V_i^2 + |p_j| V_j^2) grad_i W_ij; cavitating i
  // (p_i = -3e5 Pa): 0.08 * (3e-13 + 4.8e-12) = 4.08e-13 N m^4 times -grad_i W_ij
  // = -(6.3851, 5.5869, -5.5869)e10 /m^4: (-2.6051, -2.2795, 2.2795)e-2 N, away from j.
  const Pair s;
  const double p_i = -3.0e5;
  const Vec<3> expected = -0.08 * (3.0e-13 + 4.8e-12) * s.grad();
  const Vec<3> f =
      interface_sharpness_force<3>(0.08, std::abs(p_i) * s.vol_i * s.vol_i,
                                   std::abs(s.p_j) * s.vol_j * s.vol_j, s.fac(), s.xij());
  expect_vec_near<3>(f, expected, 1e-14, "interface force");
  EXPECT_NEAR(f[0], -2.6051e-2, 1e-6);
}

// ---- phys/surface_tension.hpp: Adami, Hu & Adams (2010) eqs. 9 and 14 ----------------------

TEST(PairTerms, ColourGradientPointsIntoTheGasFromBothSides) {
  // i liquid (C = 0, rho 1000), j gas (C = 1, rho 1.2): i's term and j's term both point from
  // the liquid into the gas, along x_j - x_i (grad C is a gradient, not a force: with
  // Ctilde_ij - C_i = rho_i (C_j - C_i)/(rho_i + rho_j), term_ij rho_j = term_ji rho_i).
  // Within one phase the difference form is exactly zero.
  const Pair s;
  const double rl = 1000.0, rg = 1.2, v2 = s.vol_i * s.vol_i + s.vol_j * s.vol_j;
  const Vec<3> into_gas = s.xj - s.xi;
  const Vec<3> tij = colour_gradient_term<3>(0.0, 1.0, rl, rg, v2, s.fac(), s.xij());
  const Vec<3> tji = colour_gradient_term<3>(1.0, 0.0, rg, rl, v2, s.fac(), (-s.xij()).eval());
  EXPECT_GT(tij.dot(into_gas), 0.0);
  EXPECT_GT(tji.dot(into_gas), 0.0);
  // tji has Ctilde = rho_j/(rho_i + rho_j) - 1 = -1.2e-3: a cancellation of 3 digits.
  expect_vec_near<3>((tij * rg).eval(), (tji * rl).eval(), 1e-12, "term_ij rho_j vs term_ji rho_i");
  for (const double c : {0.0, 1.0}) {
    const Vec<3> same = colour_gradient_term<3>(c, c, rl, 1.7 * rl, v2, s.fac(), s.xij());
    EXPECT_EQ(same.norm(), 0.0) << "C = " << c;
  }
}

TEST(PairTerms, ColourGradientHandComputed) {
  // Adami et al. 2010 eq. 9 (difference form): (V_i^2 + V_j^2) [(rho_j C_i + rho_i C_j)/(rho_i +
  // rho_j) - C_i] grad_i W_ij, liquid i (C_i = 0, rho_i = 1000), gas j (C_j = 1, rho_j = 1.2):
  // 1.64e-18 m^6 * 1000/1001.2 * grad_i W_ij = 1.63803e-18 * (6.3851, 5.5869, -5.5869)e10 /m^4
  // = (1.04589, 0.915157, -0.915157)e-7 m^2 (towards j, the gas).
  const Pair s;
  const double ci = 0.0, cj = 1.0, rho_i = 1000.0, rho_j = 1.2;
  const double ctilde = (rho_j * ci + rho_i * cj) / (rho_i + rho_j) - ci;
  const Vec<3> expected = (1.64e-18 * ctilde) * s.grad();
  const Vec<3> t = colour_gradient_term<3>(ci, cj, rho_i, rho_j, 1.64e-18, s.fac(), s.xij());
  expect_vec_near<3>(t, expected, 1e-14, "colour gradient");
  EXPECT_NEAR(t[0], 1.04589e-7, 1e-12);
}

TEST(PairTerms, CurvatureTermsArePairSymmetricAndAccumulate) {
  // (n_i - n_j).x_ij and |x_ij| |grad W| are the same seen from i and from j (the divergence of
  // n is a pair-symmetric sum); the terms add to what num and den hold.
  const Pair s;
  const Vec<3> ni = Vec<3>(0.6, 0.0, 0.8), nj = Vec<3>(0.0, 0.28, 0.96);
  double num_i = 0.0, den_i = 0.0, num_j = 0.0, den_j = 0.0;
  curvature_terms<3>(ni, nj, s.vol_j, s.fac(), s.r2(), s.xij(), num_i, den_i);
  curvature_terms<3>(nj, ni, s.vol_i, s.fac(), s.r2(), (-s.xij()).eval(), num_j, den_j);
  EXPECT_NE(num_i, 0.0);
  EXPECT_GT(den_i, 0.0);
  EXPECT_NEAR(num_i / s.vol_j, num_j / s.vol_i, 1e-14 * std::abs(num_i / s.vol_j));
  EXPECT_NEAR(den_i / s.vol_j, den_j / s.vol_i, 1e-14 * den_i / s.vol_j);
  double num = 1.5, den = 2.5;
  curvature_terms<3>(ni, nj, s.vol_j, s.fac(), s.r2(), s.xij(), num, den);
  EXPECT_NEAR(num, 1.5 + num_i, 1e-15);
  EXPECT_NEAR(den, 2.5 + den_i, 1e-15);
}

TEST(PairTerms, CurvatureTermsHandComputed) {
  // Adami et al. 2010 eq. 14: num += V_j (n_i - n_j) . grad_i W_ij, den += V_j |x_ij| |grad_i
  // W_ij|. n_i - n_j = (0.6, -0.28, -0.16), grad W = (6.3851, 5.5869, -5.5869)e10 /m^4: num =
  // 0.8e-9 m^3 * 3.16060e10 /m^4 = 25.2848 /m; den = 0.8e-9 m^3 * r |dW/dr| = 0.8e-9 * 1.29297e8
  // /m^3 = 0.103438.
  const Pair s;
  const Vec<3> ni = Vec<3>(0.6, 0.0, 0.8), nj = Vec<3>(0.0, 0.28, 0.96);
  const double num_expected = 0.8e-9 * (ni - nj).dot(s.grad());
  const double den_expected = 0.8e-9 * s.r() * s.grad().norm();
  double num = 0.0, den = 0.0;
  curvature_terms<3>(ni, nj, s.vol_j, s.fac(), s.r2(), s.xij(), num, den);
  EXPECT_NEAR(num, num_expected, 1e-14 * std::abs(num_expected));
  EXPECT_NEAR(den, den_expected, 1e-14 * den_expected);
  EXPECT_NEAR(num, 25.2848, 1e-4);
  EXPECT_NEAR(den, 0.103438, 1e-6);
}

TEST(PairTerms, CurvatureOfASphericalBubbleIsTwoOverR) {
  // Gas bubble of radius R = 5 dx (C = 1 inside): the normals point into the gas, n = -(x -
  // x_c)/|x - x_c|; kappa = 3 num/den = -div n = 2/R > 0 (and -2/R for a drop, n outward).
  const double dx = 1e-3, vol = dx * dx * dx, radius = 5.0 * dx;
  const CubicSplineKernel<3> k(1.3 * dx);
  const Vec<3> centre(-radius, 0.0, 0.0);  // particle i at the origin, on the surface
  for (const double sgn : {1.0, -1.0}) {   // bubble, drop
    const auto normal = [&](const Vec<3>& x) { return (-sgn * (x - centre).normalized()).eval(); };
    const Vec<3> ni = normal(Vec<3>::Zero());
    double num = 0.0, den = 0.0;
    for_each_lattice_neighbour(dx, [&](const Vec<3>& xij, double r2) {
      curvature_terms<3>(ni, normal(-xij), vol, k.fac_r2(r2), r2, xij, num, den);
    });
    const double kappa = 3.0 * num / den;
    EXPECT_NEAR(kappa, sgn * 2.0 / radius, 5e-3 * 2.0 / radius) << (sgn > 0 ? "bubble" : "drop");
  }
}

// ---- phys/symmetric_kernel.hpp: W(r, h_ij), fac(r, h_ij), h_ij = (h_i + h_j)/2 ---------------

template <int D>
void expect_symmetric_kernel_hand_values() {
  // W(r, h) = W1(r/h)/h^D, fac = (dW/dr)/r: against the written-out spline at h_ij, in both
  // branches; fac < 0 inside the support (grad_i W_ij points from i towards j).
  const SymmetricKernel<D, CubicSplineKernel<D>> sym;
  const double hi = 1.1e-3, hj = 1.5e-3, hij = 0.5 * (hi + hj);
  for (const double q : {0.45, 1.37}) {
    const double r = q * hij;
    EXPECT_NEAR(sym.w(r * r, hij), cubic_w(D, r, hij), 1e-14 * cubic_w(D, r, hij)) << "D " << D;
    const double fac = cubic_dwdr(D, r, hij) / r;
    EXPECT_NEAR(sym.fac(r * r, hij), fac, 1e-14 * std::abs(fac)) << "D " << D << " q " << q;
    EXPECT_LT(sym.fac(r * r, hij), 0.0);
  }
  EXPECT_EQ(sym.w(4.0 * hij * hij, hij), 0.0);
  EXPECT_EQ(sym.fac(4.0 * hij * hij, hij), 0.0);
}

TEST(PairTerms, SymmetricKernelHandComputed) {
  // 3D, q = 0.45 at h_ij = 1.3e-3 m: W = 1/(pi h^3) (1 - 1.5 * 0.2025 + 0.75 * 0.091125)
  // = 1.44884e8 * 0.764594 = 1.10777e8 /m^3.
  expect_symmetric_kernel_hand_values<1>();
  expect_symmetric_kernel_hand_values<2>();
  expect_symmetric_kernel_hand_values<3>();
  const SymmetricKernel<3, CubicSplineKernel<3>> sym;
  const double r = 0.45 * 1.3e-3;
  EXPECT_NEAR(sym.w(r * r, 1.3e-3), 1.10777e8, 1e3);
}

}  // namespace
}  // namespace uwx
