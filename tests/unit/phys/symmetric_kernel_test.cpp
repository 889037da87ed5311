// The variable-h kernel of the shock stage (phys/symmetric_kernel.hpp): W(r, h_ij) and
// fac(r, h_ij) from the unit kernel agree with the kernel built at h = h_ij, and the pair
// terms of phys/energy.hpp with phys/momentum.hpp conserve kinetic + internal energy.
#include "phys/symmetric_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "kernel/cubic_spline.hpp"
#include "kernel/gaussian.hpp"
#include "kernel/wendland.hpp"
#include "phys/energy.hpp"
#include "phys/momentum.hpp"
#include "phys/viscosity.hpp"

namespace uwx {
namespace {

template <int D, class K>
void expect_scaled_kernel_matches() {
  const SymmetricKernel<D, K> sym;
  for (double h : {1e-5, 3e-3, 0.7}) {
    const K k(h);
    for (double q : {0.0, 0.3, 0.99, 1.5, 1.99, 2.5, 2.99, 3.2}) {
      const double r2 = q * q * h * h;
      EXPECT_NEAR(sym.w(r2, h), k.w_r2(r2), 1e-12 * std::abs(k.w_r2(0.0))) << K::name << " q " << q;
      EXPECT_NEAR(sym.fac(r2, h), k.fac_r2(r2), 1e-12 * std::abs(k.fac_r2(0.0)))
          << K::name << " q " << q;
    }
  }
}

TEST(SymmetricKernel, ScaledUnitKernelMatchesKernelAtH) {
  expect_scaled_kernel_matches<1, GaussianKernel<1>>();
  expect_scaled_kernel_matches<2, GaussianKernel<2>>();
  expect_scaled_kernel_matches<3, GaussianKernel<3>>();
  expect_scaled_kernel_matches<2, WendlandC2Kernel<2>>();
  expect_scaled_kernel_matches<3, CubicSplineKernel<3>>();
}

TEST(SymmetricKernel, SmoothingLengthFollowsDensity) {
  // h = kappa (m/rho)^(1/D): at rho0 with m = rho0 dx^D it is kappa dx; it scales as rho^(-1/D).
  const double dx = 2e-3, kappa = 1.2, rho0 = 1630;
  EXPECT_NEAR(smoothing_length<1>(kappa, rho0 * dx, rho0), kappa * dx, 1e-18);
  EXPECT_NEAR(smoothing_length<2>(kappa, rho0 * dx * dx, rho0 / 4), 2 * kappa * dx, 1e-15);
  EXPECT_NEAR(smoothing_length<3>(kappa, rho0 * dx * dx * dx, rho0 * 8), 0.5 * kappa * dx, 1e-15);
}

TEST(ShockPairTerms, PairConservesEnergy) {
  // Two particles with different h, masses, pressures, approaching: the rate of change of
  // kinetic + internal energy from the pair (pressure and Monaghan viscosity) is zero.
  const SymmetricKernel<2, GaussianKernel<2>> k;
  const double mi = 2.0e-3, mj = 0.7e-3, rhoi = 1900, rhoj = 1100;
  const double vi = mi / rhoi, vj = mj / rhoj, pi = 8e9, pj = 3e8, ci = 5000, cj = 1600;
  const Vec<2> xi(0.0, 0.0), xj(1.1e-3, 0.4e-3), ui(300.0, -50.0), uj(-900.0, 20.0);
  const double hij = 0.5 * (1.4e-3 + 0.9e-3);
  const Vec<2> xij = xi - xj, uij = ui - uj;
  const double r2 = xij.squaredNorm(), vx = uij.dot(xij);
  const double fac = k.fac(r2, hij);  // grad_i W_ij = fac x_ij = -grad_j W_ji
  const double pv = pi * vi * vi + pj * vj * vj;
  const double eps2h2 = 0.01 * hij * hij;
  const double pij = monaghan_pi(vx, r2, hij, eps2h2, 0.5 * (ci + cj), 0.5 * (rhoi + rhoj), 1, 10);
  ASSERT_GT(pij, 0.0);
  // i's and j's accelerations and energy rates (j sees x_ji = -x_ij, v_ji = -v_ij).
  const Vec<2> ai = hu_adams_pressure_force<2>(pi * vi * vi, pj * vj * vj, fac, xij) / mi -
                    (mj * pij * fac) * xij;
  const Vec<2> aj = hu_adams_pressure_force<2>(pj * vj * vj, pi * vi * vi, fac, -xij) / mj -
                    (mi * pij * fac) * (-xij);
  const double dei = pressure_work_term(pv, fac, vx) / mi + viscous_heating_term(mj, pij, fac, vx);
  const double dej = pressure_work_term(pv, fac, vx) / mj + viscous_heating_term(mi, pij, fac, vx);
  const double dE = mi * ui.dot(ai) + mj * uj.dot(aj) + mi * dei + mj * dej;
  const double scale = std::abs(mi * ui.dot(ai)) + std::abs(mi * dei);
  EXPECT_NEAR(dE, 0.0, 1e-12 * scale);
  EXPECT_NEAR((mi * ai + mj * aj).norm(), 0.0, 1e-12 * (mi * ai).norm());  // momentum
  EXPECT_GT(viscous_heating_term(mj, pij, fac, vx), 0.0);                  // viscosity heats
}

}  // namespace
}  // namespace uwx
