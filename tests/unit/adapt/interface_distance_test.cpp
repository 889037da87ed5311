// The distance to the gas-liquid interface (adapt/interface_distance.hpp) and the level the
// interface asks for (adapt/refinement.hpp, `refinement.interface`).
#include "adapt/interface_distance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "adapt/refinement.hpp"

namespace uwx::adapt {
namespace {

double brute_force2(const std::vector<Vec<3>>& p, const Vec<3>& x, double cap2) {
  double best = cap2;
  for (const Vec<3>& q : p) {
    double s = 0.0;
    for (int d = 0; d < 3; ++d) s += (x[d] - q[d]) * (x[d] - q[d]);
    best = std::min(best, s);
  }
  return best;
}

TEST(NearestPoint, TheLeastDistanceBitForBitWhateverTheOrderOfThePoints) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec<3>> p(2000);
  for (Vec<3>& q : p) q = Vec<3>(u(rng), u(rng), 0.1 * u(rng));  // a flat cloud: uneven axes
  std::vector<Vec<3>> shuffled = p;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  const NearestPoint<3> a(p), b(shuffled);
  for (int k = 0; k < 500; ++k) {
    const Vec<3> x(1.5 * u(rng), 1.5 * u(rng), u(rng));
    const double exact = brute_force2(p, x, 1e300);
    EXPECT_EQ(a.distance2(x, 1e300), exact);
    EXPECT_EQ(b.distance2(x, 1e300), exact);
    EXPECT_EQ(a.distance2(x, 0.5 * exact), 0.5 * exact);  // none within the cap: the cap
  }
  EXPECT_EQ(NearestPoint<3>().distance2(Vec<3>::Zero(), 4.0), 4.0);
}

TEST(InterfaceDistance, LiquidToTheNearestGasGasToTheNearestWallLiquid) {
  // A 1D-like row along x: gas at x = 0, 0.1, ..., 0.5, liquid at 0.6, ..., 1.5 (level 0,
  // support 0.25: the wall liquid is x = 0.6 and 0.7).
  ParticleSet<2> ps;
  ps.resize(16);
  ps.n_owned = 16;
  for (std::size_t i = 0; i < 16; ++i) {
    ps.x[i] = Vec<2>(0.1 * static_cast<double>(i), 0.0);
    ps.phase[i] = static_cast<std::uint8_t>(i < 6 ? Phase::gas : Phase::water);
    ps.id[i] = i;
  }
  const InterfaceDistance<2> d(ps, 0.25, 0.65, MPI_COMM_SELF);
  EXPECT_EQ(d.gas_points(), 6u);
  EXPECT_EQ(d.wall_points(), 2u);
  EXPECT_NEAR(d(ps.x[6], ps.phase[6]), 0.1, 1e-12);  // the first liquid
  EXPECT_NEAR(d(ps.x[11], ps.phase[11]), 0.6, 1e-12);
  EXPECT_EQ(d(ps.x[12], ps.phase[12]), std::numeric_limits<double>::infinity());  // beyond cap
  EXPECT_NEAR(d(ps.x[5], ps.phase[5]), 0.1, 1e-12);                               // the last gas
  EXPECT_NEAR(d(ps.x[0], ps.phase[0]), 0.6, 1e-12);
  // A finer liquid particle reaches less far: one of level 1 (support 0.125) at 0.7 is no wall.
  ps.id[7] = child_id(7, 0);
  EXPECT_EQ(InterfaceDistance<2>(ps, 0.25, 0.65, MPI_COMM_SELF).wall_points(), 1u);
}

TEST(RefineRule, TheInterfaceIsARegionOfItsWidthWithBands) {
  RefinementConfig c;
  c.enabled = true;
  c.max_level = 3;
  c.split = 2.0;
  c.merge = 0.5;
  c.at_interface = {true, 3, 0.05};
  const RefineRule<2> rule{&c, 1e-4, 0.01, 0.08, 0.026};  // band of level l: 0.08 / 2^(l-1)
  const Vec<2> x(0.5, 0.5);
  EXPECT_EQ(rule.target_level(x, 0.0), 0);  // no interface near
  EXPECT_EQ(rule.target_level(x, 0.0, 0.0), 3);
  EXPECT_EQ(rule.target_level(x, 0.0, 0.05), 3);
  EXPECT_EQ(rule.target_level(x, 0.0, 0.05 + 0.039), 2);
  EXPECT_EQ(rule.target_level(x, 0.0, 0.05 + 0.041), 1);
  EXPECT_EQ(rule.target_level(x, 0.0, 0.05 + 0.121), 0);
  // Beyond interface_reach() InterfaceDistance reports infinity, which is right as long as the
  // level there is 0 even with the merge's half band of hysteresis.
  EXPECT_EQ(rule.target_level(x, 0.5 * rule.band(1), 0.05 + 0.12 + 0.04 - 1e-9), 1);
  EXPECT_EQ(rule.target_level(x, 0.5 * rule.band(1), rule.interface_reach()), 0);
  // Compressed far below `merge` times its level's volume, a particle in the zone stays; out of
  // it, it merges.
  const std::uint64_t l3 = child_id(child_id(child_id(5, 1), 2), 3);
  EXPECT_FALSE(rule.wants_merge(x, 1e-6, l3, 0.04));
  EXPECT_TRUE(rule.wants_merge(x, 1e-6, l3, kNoInterface));
}

}  // namespace
}  // namespace uwx::adapt
