// The refinement rule (adapt/refinement.hpp: the level a place asks for, split and merge by
// volume) and the neighbour search among particles of different h (nbr/level_cells.hpp).
#include "adapt/refinement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "nbr/level_cells.hpp"

namespace uwx::adapt {
namespace {

RefinementConfig band_config() {
  RefinementConfig c;
  c.enabled = true;
  c.max_level = 3;
  c.split = 2.0;  // 2D: 2^(D/2)
  c.merge = 0.5;
  c.buffer = 1.0;
  RefineRegion q;
  q.lo = {0.0, 0.4, 0};
  q.hi = {1.0, 0.6, 0};
  q.level = 3;
  c.regions.push_back(q);
  return c;
}

TEST(RefineRule, BandsOfTheCoarserLevelsAroundARegion) {
  const RefinementConfig c = band_config();
  const RefineRule<2> rule{&c, 1e-4, 0.01, 0.08};  // band of level l: 0.08 / 2^(l-1) wide
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.5), 0.0), 3);
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6), 0.0), 3);          // on the surface
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6 + 0.039), 0.0), 2);  // band of level 2: 0.04 m
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6 + 0.041), 0.0), 1);  // level 1: 0.08 m more
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6 + 0.119), 0.0), 1);
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6 + 0.121), 0.0), 0);
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.1), 0.0), 0);
  // Nearer by `closer`: the merge's hysteresis.
  EXPECT_EQ(rule.target_level(Vec<2>(0.5, 0.6 + 0.121), 0.01), 1);
}

TEST(RefineRule, SplitAndMergeByVolumeAgainstThePlacesLevel) {
  const RefinementConfig c = band_config();
  const RefineRule<2> rule{&c, 1e-4, 0.01, 0.08};
  const Vec<2> in(0.5, 0.5), out(0.5, 0.1);
  const std::uint64_t root = 77, l1 = child_id(root, 2), l3 = child_id(child_id(l1, 1), 3);
  // A lattice particle in the region splits; one of level 3 stays.
  EXPECT_TRUE(rule.wants_split(in, 1e-4, root));
  EXPECT_FALSE(rule.wants_split(in, 1e-4 / 64, l3));
  EXPECT_FALSE(rule.wants_merge(in, 1e-4 / 64, l3));
  // Outside, a level-1 particle merges, a lattice one neither splits nor merges.
  EXPECT_TRUE(rule.wants_merge(out, 1e-4 / 4, l1));
  EXPECT_FALSE(rule.wants_split(out, 1e-4, root));
  EXPECT_FALSE(rule.wants_merge(out, 1e-4, root));
  // A particle that has grown past `split` times its place's volume splits (an expanding gas),
  // and not past the deepest level.
  EXPECT_TRUE(rule.wants_split(out, 2.5e-4, root));
  EXPECT_FALSE(rule.wants_split(in, 1.0, l3));  // level 3 = max_level
  EXPECT_NEAR(rule.spacing(1e-4 / 4), 0.005, 1e-15);
}

TEST(LevelCells, FindsEveryPairWithinTheSymmetricSupportInAFixedOrder) {
  // Points of three smoothing lengths (a refined patch in a coarse lattice), brute force against
  // the grids: the same pairs, r < K (h_i + h_j)/2, and the same order whatever the storage.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 900;
  std::vector<Vec<2>> x(n);
  std::vector<double> h(n);
  std::vector<std::uint64_t> key(n);
  for (int i = 0; i < n; ++i) {
    x[i] = Vec<2>(u(rng), u(rng));
    h[i] = x[i][0] < 0.3 ? 0.04 : x[i][0] < 0.5 ? 0.02 : 0.01;
    key[i] = 32 * static_cast<std::uint64_t>(i);
  }
  const double K = 2.0;
  std::array<double, LevelCells<2>::kBands> band{};
  for (int i = 0; i < n; ++i) {
    double& b = band[LevelCells<2>::band_of(h[i], 0.04)];
    b = std::max(b, h[i]);
  }
  const Box<2> box{Vec<2>(0, 0), Vec<2>(1, 1)};
  LevelCells<2> cells;
  cells.build(x, key, h, n, box, K, band);
  EXPECT_EQ(cells.bands(), 3u);
  // The same points in reverse storage order.
  std::vector<Vec<2>> xr(x.rbegin(), x.rend());
  std::vector<double> hr(h.rbegin(), h.rend());
  std::vector<std::uint64_t> kr(key.rbegin(), key.rend());
  LevelCells<2> rev;
  rev.build(xr, kr, hr, n, box, K, band);
  std::size_t pairs = 0;
  for (int i = 0; i < n; ++i) {
    std::vector<int> found, brute, reversed;
    cells.for_each_neighbour(x[i], h[i], [&](std::uint32_t j, const Vec<2>& d, double r2) {
      found.push_back(static_cast<int>(j));
      EXPECT_EQ(r2, (x[i] - x[j]).squaredNorm());
      EXPECT_EQ(d, x[i] - x[j]);
    });
    rev.for_each_neighbour(x[i], h[i], [&](std::uint32_t j, const Vec<2>&, double) {
      reversed.push_back(n - 1 - static_cast<int>(j));
    });
    for (int j = 0; j < n; ++j) {
      const double s = 0.5 * K * (h[i] + h[j]);
      if ((x[i] - x[j]).squaredNorm() < s * s) brute.push_back(j);
    }
    EXPECT_EQ(found, reversed) << "order depends on storage, i = " << i;
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, brute) << "i = " << i;
    pairs += brute.size();
  }
  EXPECT_GT(pairs, 5u * n);  // 7 per point
}

}  // namespace
}  // namespace uwx::adapt
