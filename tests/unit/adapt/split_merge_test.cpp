// Refinement operators (adapt/particle_id.hpp, adapt/split_merge.hpp): ids that a child derives
// from its parent and a merge gives back; a split that conserves mass and momentum exactly and
// puts the children on the next level's lattice; a merge that conserves mass and momentum,
// reports the kinetic-energy change and does not depend on the memory order.
#include "adapt/split_merge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

namespace uwx::adapt {
namespace {

TEST(ParticleId, ChildrenAndParentsRoundTripOnEveryLevel) {
  std::set<std::uint64_t> seen;
  for (const std::uint64_t root : {std::uint64_t{0}, std::uint64_t{12345}, kMaxRoot - 1}) {
    std::uint64_t id = root;
    EXPECT_EQ(level_of(id), 0);
    for (int level = 1; level <= kMaxLevel; ++level) {
      for (unsigned k = 0; k < 8; ++k) {
        const std::uint64_t c = child_id(id, k);
        EXPECT_EQ(level_of(c), level);
        EXPECT_EQ(parent_id(c), id);
        EXPECT_EQ(child_index(c), k);
        EXPECT_TRUE(seen.insert(c).second) << "duplicate id " << c;
        EXPECT_LT(c, std::uint64_t{1} << 59);  // the key id * 32 + 31 fits 64 bits
      }
      id = child_id(id, static_cast<unsigned>(level) % 8);
    }
  }
  // A child never collides with a lattice id.
  EXPECT_GE(child_id(0, 0), kMaxRoot);
}

template <int D>
ParticleSet<D> one_particle(const Vec<D>& x, const Vec<D>& v) {
  ParticleSet<D> ps;
  ps.resize(1);
  ps.n_owned = 1;
  ps.x[0] = x;
  ps.v[0] = v;
  ps.m[0] = 0.3;
  ps.vol[0] = 3e-4;
  ps.rho[0] = 1000.0;
  ps.p[0] = 2.5e4;
  ps.e[0] = 7.0;
  ps.h[0] = 0.012;
  ps.c[0] = 40.0;
  ps.phase[0] = 1;
  ps.mat[0] = 2;
  ps.id[0] = 4242;
  ps.key[0] = 4242 * 32;
  return ps;
}

template <int D>
std::array<std::size_t, kChildren<D>> children_in_order(const ParticleSet<D>& ps) {
  std::array<std::size_t, kChildren<D>> g{};
  for (std::size_t i = 0; i < ps.n_owned; ++i) g[child_index(ps.id[i])] = i;
  return g;
}

TEST(SplitMerge, SplitConservesMassAndMomentumOnTheFineLattice) {
  const double dx = 0.01;
  Vec<3> x(0.105, 0.215, 0.325), v(1.5, -0.25, 3.0);
  ParticleSet<3> ps = one_particle<3>(x, v);
  split(ps, 0, dx);
  ASSERT_EQ(ps.n_owned, 8u);
  ASSERT_EQ(ps.size(), 8u);
  double m = 0;
  Vec<3> mom = Vec<3>::Zero(), mx = Vec<3>::Zero();
  for (std::size_t i = 0; i < 8; ++i) {
    m += ps.m[i];
    mom += ps.m[i] * ps.v[i];
    mx += ps.m[i] * ps.x[i];
    EXPECT_EQ(ps.m[i], 0.3 / 8);
    EXPECT_EQ(ps.vol[i], 3e-4 / 8);
    EXPECT_EQ(ps.rho[i], 1000.0);
    EXPECT_EQ(ps.h[i], 0.006);
    EXPECT_EQ(ps.phase[i], 1);
    EXPECT_EQ(ps.mat[i], 2);
    EXPECT_EQ(parent_id(ps.id[i]), 4242u);
    EXPECT_EQ(ps.key[i], ps.id[i] * 32);
    // The fine lattice: |x_child - x| = dx/4 along every axis.
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(std::abs(ps.x[i][d] - x[d]), dx / 4, 1e-15);
  }
  EXPECT_DOUBLE_EQ(m, 0.3);
  for (int d = 0; d < 3; ++d) {
    EXPECT_DOUBLE_EQ(mom[d], 0.3 * v[d]);
    EXPECT_NEAR(mx[d] / m, x[d], 1e-15);
  }
  // Eight distinct children, one at each corner.
  std::set<std::array<double, 3>> corners;
  for (std::size_t i = 0; i < 8; ++i) corners.insert({ps.x[i][0], ps.x[i][1], ps.x[i][2]});
  EXPECT_EQ(corners.size(), 8u);
}

TEST(SplitMerge, MergeOfTheChildrenGivesTheParentBack) {
  const Vec<2> x(0.5, 0.25), v(-2.0, 0.75);
  ParticleSet<2> ps = one_particle<2>(x, v);
  split(ps, 0, 0.02);
  ASSERT_EQ(ps.n_owned, 4u);
  const auto group = children_in_order(ps);
  ASSERT_TRUE(can_merge(ps, group));
  const double dke = merge(ps, group);
  const std::size_t p = group[0];
  EXPECT_EQ(ps.id[p], 4242u);
  EXPECT_EQ(ps.key[p], 4242u * 32);
  EXPECT_EQ(ps.m[p], 0.3);
  EXPECT_EQ(ps.vol[p], 3e-4);
  EXPECT_EQ(ps.h[p], 0.012);
  EXPECT_EQ(ps.v[p], v);
  EXPECT_NEAR(ps.x[p][0], x[0], 1e-15);
  EXPECT_NEAR(ps.x[p][1], x[1], 1e-15);
  EXPECT_NEAR(ps.rho[p], 1000.0, 1e-9);
  EXPECT_DOUBLE_EQ(ps.e[p], 7.0);
  EXPECT_EQ(dke, 0.0);  // equal velocities: no kinetic energy lost
  std::vector<bool> drop(ps.n_owned, true);
  drop[p] = false;
  remove_owned(ps, drop);
  EXPECT_EQ(ps.n_owned, 1u);
  EXPECT_EQ(ps.size(), 1u);
  EXPECT_EQ(ps.id[0], 4242u);
}

TEST(SplitMerge, MergeConservesMomentumAndReportsTheKineticEnergyLost) {
  ParticleSet<2> ps = one_particle<2>(Vec<2>(0.5, 0.5), Vec<2>::Zero());
  split(ps, 0, 0.02);
  const double speeds[4] = {1.0, -0.5, 2.0, 0.25};
  Vec<2> mom = Vec<2>::Zero();
  double ke = 0, m = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    ps.v[i] = Vec<2>(speeds[child_index(ps.id[i])], 0.5 * speeds[i]);
    ps.m[i] *= 1.0 + 0.1 * static_cast<double>(i);  // unequal masses
    mom += ps.m[i] * ps.v[i];
    ke += 0.5 * ps.m[i] * ps.v[i].squaredNorm();
    m += ps.m[i];
  }
  const auto group = children_in_order(ps);
  const double dke = merge(ps, group);
  const std::size_t p = group[0];
  EXPECT_NEAR(ps.m[p], m, 1e-16);
  EXPECT_NEAR((ps.m[p] * ps.v[p] - mom).norm(), 0.0, 1e-15);
  EXPECT_LT(dke, 0.0);
  EXPECT_NEAR(dke, 0.5 * ps.m[p] * ps.v[p].squaredNorm() - ke, 1e-15);
}

TEST(SplitMerge, MergeDoesNotDependOnTheMemoryOrder) {
  ParticleSet<3> a = one_particle<3>(Vec<3>(0.1, 0.2, 0.3), Vec<3>(1, 2, 3));
  split(a, 0, 0.01);
  for (std::size_t i = 0; i < 8; ++i) {
    a.v[i] += Vec<3>(0.1 * static_cast<double>(i), -0.05 * static_cast<double>(i), 0.0);
    a.e[i] += static_cast<double>(i);
  }
  ParticleSet<3> b = a;
  std::vector<std::size_t> perm(8);
  for (std::size_t k = 0; k < 8; ++k) perm[k] = (5 * k + 3) % 8;
  b.permute_owned(perm);
  const auto ga = children_in_order(a), gb = children_in_order(b);
  const double da = merge(a, ga), db = merge(b, gb);
  EXPECT_EQ(da, db);
  EXPECT_EQ(a.x[ga[0]], b.x[gb[0]]);
  EXPECT_EQ(a.v[ga[0]], b.v[gb[0]]);
  EXPECT_EQ(a.e[ga[0]], b.e[gb[0]]);
  EXPECT_EQ(a.m[ga[0]], b.m[gb[0]]);
}

TEST(SplitMerge, OnlyTheChildrenOfOneParentInOneMaterialMerge) {
  ParticleSet<2> ps = one_particle<2>(Vec<2>(0.5, 0.5), Vec<2>::Zero());
  split(ps, 0, 0.02);
  auto group = children_in_order(ps);
  std::swap(group[1], group[2]);  // not in child order
  EXPECT_FALSE(can_merge(ps, group));
  group = children_in_order(ps);
  ps.mat[group[3]] = 0;  // another material
  EXPECT_FALSE(can_merge(ps, group));
  ParticleSet<2> lattice = one_particle<2>(Vec<2>(0.5, 0.5), Vec<2>::Zero());
  EXPECT_FALSE(can_merge(lattice, {0, 0, 0, 0}));  // level 0 has no parent
}

}  // namespace
}  // namespace uwx::adapt
