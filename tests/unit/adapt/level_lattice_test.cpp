// A particle's view of another level's particles as lattice sites of its own level
// (adapt/level_lattice.hpp): on a refined lattice at rest, with mirror images, every particle's
// kernel sum is its level's uniform lattice sum and the sum of its gradients vanishes.
#include "adapt/level_lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "kernel/lattice_sum.hpp"
#include "kernel/wendland.hpp"

namespace uwx::adapt {
namespace {

struct Point {
  Vec<3> x;
  std::uint64_t id, key;
};

// Lattice sites (i + 1/2) dx0 in [-6, 6]^2 x [0, 6] (dx0 = 1); those with x < 0 split into their
// 8 children, and the children with x < -1 into theirs (levels 0, 1, 2 side by side); then the
// images across the wall z = 0 (image code 9: axis 2 across its low face).
std::vector<Point> refined_lattice() {
  std::vector<Point> owned;
  std::uint64_t root = 0;
  for (int k = 0; k < 6; ++k)
    for (int j = -6; j < 6; ++j)
      for (int i = -6; i < 6; ++i, ++root) {
        const Vec<3> site(i + 0.5, j + 0.5, k + 0.5);
        if (site[0] > 0) {
          owned.push_back({site, root, root * 32});
          continue;
        }
        for (unsigned c = 0; c < 8; ++c) {
          const Vec<3> y = child_position<3>(site, 1.0, c);
          const std::uint64_t id = child_id(root, c);
          if (y[0] > -1) {
            owned.push_back({y, id, id * 32});
            continue;
          }
          for (unsigned g = 0; g < 8; ++g) {
            const std::uint64_t gid = child_id(id, g);
            owned.push_back({child_position<3>(y, 0.5, g), gid, gid * 32});
          }
        }
      }
  std::vector<Point> all = owned;
  for (const Point& p : owned)
    all.push_back({Vec<3>(p.x[0], p.x[1], -p.x[2]), p.id, p.id * 32 + 9});
  return all;
}

TEST(LevelLattice, AncestorOffsetUndoesTheChildPositions) {
  const Vec<3> root(0.3, -1.2, 2.0);
  const std::uint64_t id = child_id(child_id(17, 5), 2);
  const Vec<3> x = child_position<3>(child_position<3>(root, 0.8, 5), 0.4, 2);
  const Vec<3> o = ancestor_offset<3>(id, 2, 0.2, 0);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(x[d] - o[d], root[d], 1e-15);
  EXPECT_EQ(mirrored_axes<3>(17 * 32 + 9), 4u);      // across z
  EXPECT_EQ(mirrored_axes<3>(17 * 32 + 2 + 3), 3u);  // across x (high face) and y (low face)
}

TEST(LevelLattice, EveryParticleSeesItsLevelsUniformLattice) {
  const std::vector<Point> pts = refined_lattice();
  const double h0 = 1.3;
  const std::vector<WendlandC2Kernel<3>> kernel = {
      WendlandC2Kernel<3>(h0), WendlandC2Kernel<3>(h0 / 2), WendlandC2Kernel<3>(h0 / 4)};
  int checked[3] = {0, 0, 0};
  for (const Point& a : pts) {
    // Particles with a whole support inside the lattice, away from its outer faces.
    if (a.key % 32 != 0 || std::abs(a.x[0]) > 2 || std::abs(a.x[1]) > 2 || a.x[2] > 1.5) continue;
    const int la = level_of(a.id);
    double sigma = 0.0;
    Vec<3> grad = Vec<3>::Zero();
    for (const Point& b : pts) {
      const double dx_b = std::ldexp(1.0, -level_of(b.id));
      for_each_lattice_site<3>(la, Vec<3>(a.x - b.x), b.id, b.key, dx_b,
                               [&](double q, const Vec<3>& s) {
                                 sigma += q * kernel[la].w_r2(s.squaredNorm());
                                 grad += (q * kernel[la].fac_r2(s.squaredNorm())) * s;
                               });
    }
    const double uniform = lattice_number_density<3>(kernel[la], std::ldexp(1.0, -la));
    EXPECT_NEAR(sigma / uniform, 1.0, 1e-13) << "level " << la << " at " << a.x.transpose();
    EXPECT_LT(grad.norm() / (uniform / kernel[la].h), 1e-13);
    ++checked[la];
  }
  // Particles of every level, some of them next to another level and to the wall's images.
  EXPECT_GT(checked[0], 10);
  EXPECT_GT(checked[1], 40);
  EXPECT_GT(checked[2], 50);
}

}  // namespace
}  // namespace uwx::adapt
