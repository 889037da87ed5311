// exp_n gives std::exp's bits: over the pair loops' range (the Gaussian's -9 <= x <= 0), over
// the whole range of doubles, at the edges of its table path, and for every array length's tail.
#include "kernel/vector_exp.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace {

// The index of the first x whose exp_n differs from std::exp, or -1.
long first_mismatch(const std::vector<double>& x) {
  std::vector<double> y(x.size());
  uwx::exp_n(x.data(), y.data(), x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double want = std::exp(x[k]);
    if (std::bit_cast<std::uint64_t>(y[k]) != std::bit_cast<std::uint64_t>(want) &&
        !(std::isnan(want) && std::isnan(y[k])))
      return static_cast<long>(k);
  }
  return -1;
}

TEST(VectorExp, KernelRangeBitwise) {
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> u(-9.0, 0.0);
  std::vector<double> x(4'000'000);
  for (double& v : x) v = u(rng);
  const long k = first_mismatch(x);
  EXPECT_EQ(k, -1) << "path " << uwx::exp_n_path() << ": x = " << (k >= 0 ? x[k] : 0.0);
}

TEST(VectorExp, AllDoublesBitwise) {
  // Random bit patterns: every exponent, both signs, the subnormal and overflowing results,
  // infinities and NaNs.
  std::mt19937_64 rng(7);
  std::vector<double> x(2'000'000);
  for (double& v : x) v = std::bit_cast<double>(rng());
  std::uniform_real_distribution<double> u(-760.0, 720.0);
  for (std::size_t k = 0; k < x.size(); k += 2) x[k] = u(rng);
  const long k = first_mismatch(x);
  EXPECT_EQ(k, -1) << "path " << uwx::exp_n_path() << ": x = " << (k >= 0 ? x[k] : 0.0);
}

TEST(VectorExp, EdgesBitwise) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> x = {0.0,
                           -0.0,
                           0x1p-54,
                           -0x1p-54,
                           0x1.fffffffffffffp-55,
                           0x1p-60,
                           -0x1p-60,
                           511.99,
                           512.0,
                           -512.0,
                           -511.99,
                           709.78,
                           709.79,
                           -745.13,
                           -745.14,
                           -708.4,
                           -708.39,
                           1e-300,
                           -1e-300,
                           4.9e-324,
                           inf,
                           -inf,
                           std::numeric_limits<double>::quiet_NaN(),
                           -9.0,
                           -1.0};
  const long k = first_mismatch(x);
  EXPECT_EQ(k, -1) << "path " << uwx::exp_n_path() << ": x = " << (k >= 0 ? x[k] : 0.0);
}

TEST(VectorExp, EveryLengthAndInPlace) {
  for (std::size_t n = 0; n <= 19; ++n) {
    std::vector<double> x(n), y(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = -0.37 * static_cast<double>(k) - 1e-3;
    y = x;
    uwx::exp_n(y.data(), y.data(), n);
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(y[k]), std::bit_cast<std::uint64_t>(std::exp(x[k])))
          << "n " << n << " k " << k;
  }
}

}  // namespace
