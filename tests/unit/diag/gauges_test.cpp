// Gauges: the Shepard interpolation reproduces a constant field exactly and a linear field at an
// interior point of a lattice to round-off (the lattice is symmetric about it), reads NaN in a
// void, and read_gauges returns the owner's value on every rank.
#include "diag/gauges.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "kernel/gaussian.hpp"

namespace uwx {

namespace {

struct Lattice2D {
  std::vector<Vec<2>> x;
  std::vector<std::uint64_t> key;
  std::vector<double> vol, constant, linear;
  CellList<2> cells;
  GaussianKernel<2> kernel{0.012};
};

// 50 x 50 particles of spacing 0.01 on [0, 0.5]^2, h = 1.2 dx.
Lattice2D lattice() {
  Lattice2D l;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) {
      Vec<2> p;
      p << 0.005 + 0.01 * i, 0.005 + 0.01 * j;
      l.x.push_back(p);
      l.key.push_back(l.key.size());
      l.vol.push_back(1e-4);
      l.constant.push_back(101325.0);
      l.linear.push_back(3.0 + 200.0 * p[0] - 50.0 * p[1]);
    }
  Box<2> box;
  box.hi << 0.5, 0.5;
  l.cells.build(l.x, l.key, l.x.size(), box, l.kernel.radius);
  return l;
}

}  // namespace

TEST(Gauges, ShepardReproducesConstantAndLinearFields) {
  const Lattice2D l = lattice();
  const auto w = [&](std::uint32_t, double r2) { return l.kernel.w_r2(r2); };
  Vec<2> x;
  x << 0.2137, 0.3071;  // off the lattice
  EXPECT_NEAR(interpolate_at<2>(l.cells, x, l.kernel.radius2, l.vol, l.constant, w), 101325.0,
              1e-9);
  Vec<2> c;
  c << 0.25, 0.25;  // a lattice-cell centre: the neighbours are symmetric about it
  EXPECT_NEAR(interpolate_at<2>(l.cells, c, l.kernel.radius2, l.vol, l.linear, w),
              3.0 + 200.0 * 0.25 - 50.0 * 0.25, 1e-10);
  // Off-centre the linear field is read to within a small fraction of its change over h.
  EXPECT_NEAR(interpolate_at<2>(l.cells, x, l.kernel.radius2, l.vol, l.linear, w),
              3.0 + 200.0 * x[0] - 50.0 * x[1], 0.01 * 200.0 * l.kernel.h);
}

TEST(Gauges, VoidReadsNaN) {
  const Lattice2D l = lattice();
  Vec<2> far;
  far << 2.0, 2.0;
  EXPECT_TRUE(
      std::isnan(interpolate_at<2>(l.cells, far, l.kernel.radius2, l.vol, l.constant,
                                   [&](std::uint32_t, double r2) { return l.kernel.w_r2(r2); })));
}

TEST(Gauges, OwnerReadsForEveryRank) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Lattice2D l = lattice();
  const std::vector<GaugePoint> gauges = {{"a", {0.1, 0.1, 0}}, {"b", {0.4, 0.25, 0}}};
  // Rank r "owns" x < 0.5 (r + 1) / size: each gauge has one owner.
  const auto owner = [&](const Vec<2>& x) { return std::min(size - 1, int(x[0] * 2 * size)); };
  const auto v = read_gauges<2>(
      gauges, l.cells, l.kernel.radius2, l.vol, l.linear, owner,
      [&](std::uint32_t, double r2) { return l.kernel.w_r2(r2); }, MPI_COMM_WORLD);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_NEAR(v[0], 3.0 + 20.0 - 5.0, 0.05);
  EXPECT_NEAR(v[1], 3.0 + 80.0 - 12.5, 0.05);
}

}  // namespace uwx
