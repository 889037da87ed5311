// Bubble diagnostics: the circularity of a lattice disc is 1, of a lattice ellipse the ratio of
// the perimeters (Ramanujan's formula for the ellipse); the area and centroid are the lattice's.
// The colour field is smoothed at h = 2 dx, as uwx does for bubble.csv. output.bubble_material
// picks one gas of two.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numbers>

#include "diag/bubble.hpp"
#include "kernel/gaussian.hpp"

namespace uwx {

namespace {

BubbleMetrics lattice_ellipse(double a, double b, double dx) {
  std::vector<Vec<2>> x, v;
  std::vector<double> vol;
  const Vec<2> c(0.5, 0.7);
  for (int j = -200; j <= 200; ++j)
    for (int i = -200; i <= 200; ++i) {
      const Vec<2> p = c + Vec<2>((i + 0.5) * dx, (j + 0.5) * dx);
      const double u = (p[0] - c[0]) / a, w = (p[1] - c[1]) / b;
      if (u * u + w * w >= 1.0) continue;
      x.push_back(p);
      v.push_back(Vec<2>(0.0, 0.1));
      vol.push_back(dx * dx);
    }
  return bubble_metrics<2>(x, v, vol, GaussianKernel<2>(2.0 * dx), 0.5 * dx);
}

}  // namespace

TEST(BubbleMetrics, ContourOfASquareField) {
  // f = 1 on the nodes of a 3 x 3 block inside a 7 x 7 grid, level 0.5: the contour passes half
  // way between nodes, a square of side 3 (dx = 1) -- but cut at the corners (marching squares
  // chamfers them): length 4 * 2 + 4 * sqrt(0.5), area 9 - 4 * 0.125.
  std::vector<double> f(49, 0.0);
  for (int j = 2; j <= 4; ++j)
    for (int i = 2; i <= 4; ++i) f[i + 7 * j] = 1.0;
  double len = 0, area = 0;
  contour_length_area(f, 7, 7, 0.0, 0.0, 1.0, 0.5, &len, &area);
  EXPECT_NEAR(len, 8.0 + 4.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(area, 9.0 - 0.5, 1e-12);
}

TEST(BubbleMetrics, CircleHasCircularityOne) {
  const double r = 0.25, dx = 0.01;
  const BubbleMetrics m = lattice_ellipse(r, r, dx);
  EXPECT_NEAR(m.circularity, 1.0, 0.003);
  EXPECT_NEAR(m.radius_equiv, r, 0.5 * dx);
  EXPECT_NEAR(m.centroid[0], 0.5, 1e-9);
  EXPECT_NEAR(m.centroid[1], 0.7, 1e-9);
  EXPECT_NEAR(m.rise_velocity, 0.1, 1e-12);
  EXPECT_NEAR(m.top, 0.7 + r, dx);
  EXPECT_NEAR(m.bottom, 0.7 - r, dx);
}

TEST(BubbleMetrics, EllipseCircularity) {
  const double a = 0.4, b = 0.2, dx = 0.01;
  // Ramanujan: P = pi (3 (a + b) - sqrt((3a + b)(a + 3b))); circle of the same area: 2 pi sqrt(ab).
  const double p = std::numbers::pi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b)));
  const double expected = 2 * std::numbers::pi * std::sqrt(a * b) / p;  // 0.9172
  const BubbleMetrics m = lattice_ellipse(a, b, dx);
  EXPECT_NEAR(m.circularity, expected, 0.005);
  std::printf("ellipse 2:1: circularity %.5f (exact %.5f)\n", m.circularity, expected);
}

TEST(BubbleMetrics, MirrorImagesGiveTheWholeBubble) {
  // The left half of a lattice disc (x < 0.5) and its image across x = 0.5: the whole disc's
  // area, centroid, circularity; and a quarter (also y < 0.7) across both planes.
  const double r = 0.25, dx = 0.01;
  const BubbleMetrics whole = lattice_ellipse(r, r, dx);
  for (const bool quarter : {false, true}) {
    std::vector<Vec<2>> x, v;
    std::vector<double> vol;
    for (int j = -200; j <= 200; ++j)
      for (int i = -200; i <= 200; ++i) {
        const Vec<2> p(0.5 + (i + 0.5) * dx, 0.7 + (j + 0.5) * dx);
        const double u = (p[0] - 0.5) / r, w = (p[1] - 0.7) / r;
        if (u * u + w * w >= 1.0 || p[0] > 0.5 || (quarter && p[1] > 0.7)) continue;
        x.push_back(p);
        v.push_back(Vec<2>(0.3, 0.1));
        vol.push_back(dx * dx);
      }
    std::vector<MirrorPlane> planes{{0, 0.5}};
    if (quarter) planes.push_back({1, 0.7});
    add_mirror_images<2>(x, v, vol, planes);
    const BubbleMetrics m = bubble_metrics<2>(x, v, vol, GaussianKernel<2>(2.0 * dx), 0.5 * dx);
    EXPECT_NEAR(m.volume, whole.volume, 1e-12) << quarter;
    EXPECT_NEAR(m.radius_equiv, whole.radius_equiv, 1e-12);
    EXPECT_NEAR(m.centroid[0], 0.5, 1e-12);
    EXPECT_NEAR(m.centroid[1], 0.7, 1e-12);
    EXPECT_NEAR(m.circularity, whole.circularity, 1e-9);
    EXPECT_NEAR(m.top, whole.top, 1e-12);
    EXPECT_NEAR(m.bottom, whole.bottom, 1e-12);
    // Mirrored across y too, the rise velocities cancel; across x only, they add.
    EXPECT_NEAR(m.rise_velocity, quarter ? 0.0 : 0.1, 1e-12);
  }
}

TEST(BubbleMetrics, OneGasMaterialOfTwo) {
  // A bubble of material 1 below a layer of material 2 (both phase gas: the air above a free
  // surface): output.bubble_material picks the bubble alone.
  ParticleSet<2> ps;
  const auto add = [&](double x, double y, int mat) {
    ps.x.push_back(Vec<2>(x, y));
    ps.v.push_back(Vec<2>(0.0, mat == 1 ? 1.0 : 0.0));
    ps.vol.push_back(0.01);
    ps.phase.push_back(static_cast<std::uint8_t>(Phase::gas));
    ps.mat.push_back(static_cast<std::uint8_t>(mat));
    ps.id.push_back(ps.id.size());
  };
  add(0.0, 0.0, 1);
  add(0.1, 0.0, 1);
  for (int k = 0; k < 4; ++k) add(0.1 * k, 1.0, 2);
  ps.n_owned = ps.x.size();
  const GaussianKernel<2> kernel(0.1);
  const BubbleMetrics all = measure_bubble(ps, kernel, 0.0, MPI_COMM_WORLD);
  const BubbleMetrics one = measure_bubble(ps, kernel, 0.0, MPI_COMM_WORLD, {}, BubbleGas{1});
  EXPECT_NEAR(all.volume, 0.06, 1e-12);
  EXPECT_NEAR(one.volume, 0.02, 1e-12);
  EXPECT_NEAR(one.centroid[0], 0.05, 1e-12);
  EXPECT_NEAR(one.centroid[1], 0.0, 1e-12);
  EXPECT_NEAR(one.rise_velocity, 1.0, 1e-12);
  EXPECT_TRUE(std::isnan(one.circularity));  // grid_dx 0: no contour
  EXPECT_FALSE(BubbleGas{1}(static_cast<std::uint8_t>(Phase::water), 1));
  EXPECT_TRUE(BubbleGas{}(static_cast<std::uint8_t>(Phase::gas), 2));
}

}  // namespace uwx
