// Interface height per column: the midpoint between the highest liquid particle and the lowest
// gas particle of each column; a column without one of the phases has no height and is counted.
#include "diag/interface_height.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

namespace uwx {

namespace {

template <int D>
void add(ParticleSet<D>& ps, const Vec<D>& x, Phase phase) {
  const std::size_t i = ps.size();
  ps.resize(i + 1);
  ps.x[i] = x;
  ps.phase[i] = static_cast<std::uint8_t>(phase);
  ps.n_owned = ps.size();
}

// Columns of width 0.1 on [0, 1]; in column k liquid at y <= top[k], gas at y >= bottom[k].
ParticleSet<2> columns(const double* top, const double* bottom, int n) {
  ParticleSet<2> ps;
  for (int k = 0; k < n; ++k) {
    const double x = 0.1 * k + 0.05;
    for (double y : {top[k] - 0.2, top[k] - 0.1, top[k]}) add<2>(ps, Vec<2>(x, y), Phase::water);
    for (double y : {bottom[k], bottom[k] + 0.1}) add<2>(ps, Vec<2>(x, y), Phase::gas);
  }
  return ps;
}

}  // namespace

TEST(InterfaceHeight, FlatLatticeIsFlat) {
  ParticleSet<2> ps;
  const double dx = 0.1;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      add<2>(ps, Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), j < 4 ? Phase::water : Phase::gas);
  const InterfaceProfile p =
      interface_height<2>(ps, Vec<2>(0, 0), Vec<2>(1, 1), 10, MPI_COMM_WORLD);
  ASSERT_EQ(p.height.size(), 10u);
  EXPECT_EQ(p.missing, 0);
  for (double y : p.height) EXPECT_NEAR(y, 0.4, 1e-15);
  EXPECT_NEAR(p.mean, 0.4, 1e-15);
  EXPECT_NEAR(p.spread(), 0.0, 1e-15);
  EXPECT_NEAR(p.rms, 0.0, 1e-7);
}

TEST(InterfaceHeight, MidpointPerColumnAndStatistics) {
  // Heights 0.5 +- 0.02 alternating; column 3 has a gap (top 0.40, bottom 0.60): 0.5.
  double top[10], bottom[10];
  for (int k = 0; k < 10; ++k) {
    const double h = 0.5 + (k % 2 ? 0.02 : -0.02);
    top[k] = h - 0.01;
    bottom[k] = h + 0.01;
  }
  top[3] = 0.40;
  bottom[3] = 0.64;  // h = 0.52, as the other odd columns
  ParticleSet<2> ps = columns(top, bottom, 10);
  const InterfaceProfile p =
      interface_height<2>(ps, Vec<2>(0, 0), Vec<2>(1, 1), 10, MPI_COMM_WORLD);
  EXPECT_NEAR(p.height[0], 0.48, 1e-14);
  EXPECT_NEAR(p.height[3], 0.52, 1e-14);
  EXPECT_NEAR(p.mean, 0.5, 1e-14);
  EXPECT_NEAR(p.min, 0.48, 1e-14);
  EXPECT_NEAR(p.max, 0.52, 1e-14);
  EXPECT_NEAR(p.spread(), 0.04, 1e-14);
  EXPECT_NEAR(p.rms, 0.02, 1e-9);
}

TEST(InterfaceHeight, ColumnWithoutGasHasNoHeight) {
  double top[3] = {0.5, 0.5, 0.5}, bottom[3] = {0.6, 0.6, 0.6};
  ParticleSet<2> ps = columns(top, bottom, 3);
  // Columns 0..2 of width 0.1 on [0, 0.4]: column 3 is empty, and the gas of column 1 is gone.
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.x[i][0] > 0.1 && ps.x[i][0] < 0.2 && ps.phase[i] == 1) ps.phase[i] = 0;
  const InterfaceProfile p =
      interface_height<2>(ps, Vec<2>(0, 0), Vec<2>(0.4, 1), 4, MPI_COMM_WORLD);
  EXPECT_EQ(p.missing, 2);
  EXPECT_TRUE(std::isnan(p.height[1]));
  EXPECT_TRUE(std::isnan(p.height[3]));
  EXPECT_NEAR(p.height[2], 0.55, 1e-14);
  EXPECT_NEAR(p.mean, 0.55, 1e-14);
  EXPECT_NEAR(p.spread(), 0.0, 1e-14);
}

TEST(InterfaceHeight, ThreeDimensionsUseColumnsOverTwoAxes) {
  // 2 x 2 columns on [0, 1]^2; the interface at z = 0.3 + 0.1 (i + 2 j) in column (i, j).
  ParticleSet<3> ps;
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const double h = 0.3 + 0.1 * (i + 2 * j);
      add<3>(ps, Vec<3>(0.25 + 0.5 * i, 0.25 + 0.5 * j, h - 0.05), Phase::water);
      add<3>(ps, Vec<3>(0.25 + 0.5 * i, 0.25 + 0.5 * j, h + 0.05), Phase::gas);
    }
  const InterfaceProfile p =
      interface_height<3>(ps, Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 2, MPI_COMM_WORLD);
  ASSERT_EQ(p.height.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(p.height[k], 0.3 + 0.1 * k, 1e-14);
  EXPECT_NEAR(p.spread(), 0.3, 1e-14);
}

}  // namespace uwx
