// The number density of a particle inside an infinite cubic lattice (kernel/lattice_sum.hpp)
// against the sums worked out with numpy over the same lattice points.
#include "kernel/lattice_sum.hpp"

#include <gtest/gtest.h>

#include "kernel/gaussian.hpp"
#include "kernel/wendland.hpp"

namespace uwx {
namespace {

TEST(LatticeSum, GaussianIsOneToTheQuadratureError) {
  const double dx = 0.1;
  const double s3 = lattice_number_density<3>(GaussianKernel<3>(1.2 * dx), dx) * dx * dx * dx;
  EXPECT_NEAR(s3 - 1.0, -1.4512e-5, 2e-9);
  const double s2 = lattice_number_density<2>(GaussianKernel<2>(1.2 * dx), dx) * dx * dx;
  EXPECT_NEAR(s2, 1.0, 1e-4);
}

TEST(LatticeSum, WendlandC2HasAPercentError) {
  const double dx = 0.12;
  const double s = lattice_number_density<3>(WendlandC2Kernel<3>(1.3 * dx), dx) * dx * dx * dx;
  EXPECT_NEAR(s - 1.0, 0.0095008, 2e-6);
}

}  // namespace
}  // namespace uwx
