// The pair loops' block evaluations give the bits of the pair-by-pair functions they replace:
// kernel_w_r2_n / kernel_fac_r2_n for each kernel, SymmetricKernel's w_n / fac_n (variable h),
// monaghan_pi_n, and dot<D> against Eigen's dot().
#include "kernel/kernel_batch.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>
#include <vector>

#include "core/vec.hpp"
#include "kernel/kernel.hpp"
#include "phys/symmetric_kernel.hpp"
#include "phys/viscosity.hpp"

namespace {

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

// Squared distances over and past the support (the pair loops hand in both), zero included.
std::vector<double> squared_distances(double radius2, std::size_t n) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.2 * radius2);
  std::vector<double> r2(n);
  for (double& v : r2) v = u(rng);
  r2[0] = 0.0;
  r2[1] = radius2;
  return r2;
}

template <class Kernel>
void expect_batch_matches(const Kernel& k) {
  const std::size_t n = 4099;  // every tail length of the vector lanes
  const std::vector<double> r2 = squared_distances(k.radius2, n);
  std::vector<double> w(n), fac(n);
  uwx::kernel_w_r2_n(k, r2.data(), w.data(), n);
  uwx::kernel_fac_r2_n(k, r2.data(), fac.data(), n);
  for (std::size_t t = 0; t < n; ++t) {
    ASSERT_EQ(bits(w[t]), bits(k.w_r2(r2[t]))) << Kernel::name << " r2 " << r2[t];
    ASSERT_EQ(bits(fac[t]), bits(k.fac_r2(r2[t]))) << Kernel::name << " r2 " << r2[t];
  }
}

TEST(KernelBatch, EachKernelMatchesItsPairFunctions) {
  expect_batch_matches(uwx::GaussianKernel<3>(0.013));
  expect_batch_matches(uwx::GaussianKernel<1>(0.2));
  expect_batch_matches(uwx::WendlandC2Kernel<3>(0.065));
  expect_batch_matches(uwx::WendlandC2Kernel<2>(0.01));
  expect_batch_matches(uwx::CubicSplineKernel<3>(0.05));
}

TEST(KernelBatch, SymmetricKernelMatchesPairFunctions) {
  const uwx::SymmetricKernel<3, uwx::GaussianKernel<3>> k;
  const std::size_t n = 1001;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> h(0.02, 0.06), u(0.0, 1.0);
  std::vector<double> r2(n), hij(n), q2(n), w(n), fac(n);
  for (std::size_t t = 0; t < n; ++t) {
    hij[t] = h(rng);
    r2[t] = u(rng) * 10.0 * hij[t] * hij[t];  // past 3 h_ij too
  }
  k.w_n(r2.data(), hij.data(), q2.data(), w.data(), n);
  k.fac_n(r2.data(), hij.data(), q2.data(), fac.data(), n);
  for (std::size_t t = 0; t < n; ++t) {
    ASSERT_EQ(bits(w[t]), bits(k.w(r2[t], hij[t]))) << t;
    ASSERT_EQ(bits(fac[t]), bits(k.fac(r2[t], hij[t]))) << t;
  }
}

TEST(KernelBatch, MonaghanPiAndDotMatch) {
  const std::size_t n = 1003;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> vx(n), r2(n), cbar(n), rhobar(n), pi(n);
  for (std::size_t t = 0; t < n; ++t) {
    const uwx::Vec<3> a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    vx[t] = uwx::dot<3>(a[0], a[1], a[2], b[0], b[1], b[2]);
    ASSERT_EQ(bits(vx[t]), bits(a.dot(b)));
    const uwx::Vec<2> a2(a[0], a[1]), b2(b[0], b[1]);
    ASSERT_EQ(bits(uwx::dot<2>(a[0], a[1], 0.0, b[0], b[1], 0.0)), bits(a2.dot(b2)));
    r2[t] = 1e-4 * (1.0 + u(rng));
    cbar[t] = 1500.0 + 100.0 * u(rng);
    rhobar[t] = 1000.0 + 10.0 * u(rng);
  }
  vx[0] = 0.0;
  uwx::monaghan_pi_n(vx.data(), r2.data(), 0.013, 1.7e-6, cbar.data(), rhobar.data(), 0.02, 0.0,
                     pi.data(), n);
  for (std::size_t t = 0; t < n; ++t)
    ASSERT_EQ(bits(pi[t]),
              bits(uwx::monaghan_pi(vx[t], r2[t], 0.013, 1.7e-6, cbar[t], rhobar[t], 0.02, 0.0)))
        << t;
}

}  // namespace
