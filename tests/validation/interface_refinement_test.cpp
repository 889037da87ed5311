// Refinement that follows the gas-liquid interface (`refinement.interface`, docs/theory.md
// "Adaptive resolution"), and the bubble stage's energy budget (bubble_energy.csv), on a 2D
// bubble in a corner whose collapse moves its wall in (the case of the rank-count and restart
// tests, tests/mpi/refined_case.hpp). Checked through the run:
// - every particle with a particle of the other phase within a coarser particle's support is at
//   the interface's level: the wall never lies across a level interface (where it did, in a
//   fixed region that the wall crossed, the fine gas entered the coarse water);
// - the run needs at most a fifth of the particles of the uniform lattice at the fine spacing;
// - the total energy (kinetic, gas internal, liquid compression) changes only by the scheme's
//   losses: it does not rise (with the zone half a coarse support wide it rose by 6 % of the
//   gas's energy, which is why `width` must be at least that support).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "../mpi/refined_case.hpp"
#include "adapt/particle_id.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/wendland.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

/// Particles with a particle of the other phase within `reach`, and how many of them are not
/// at `level`.
struct WallCount {
  std::size_t at_wall = 0, off_level = 0;
};

template <class Stage>
WallCount wall_levels(const Stage& s, double reach, int level) {
  const auto& ps = s.particles();
  WallCount c;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    bool wall = false;
    for (std::size_t j = 0; j < ps.n_owned && !wall; ++j)
      wall = ps.phase[j] != ps.phase[i] && (ps.x[j] - ps.x[i]).squaredNorm() < reach * reach;
    if (!wall) continue;
    ++c.at_wall;
    c.off_level += adapt::level_of(ps.id[i]) != level;
  }
  return c;
}

}  // namespace

TEST(InterfaceRefinement, TheWallStaysOnTheFineLevelAndTheEnergyIsKept) {
  YamlReader r = YamlReader::from_string(test::kInterfaceBubble2D, "interface_bubble.yaml");
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, WendlandC2Kernel<2>> stage(cfg, MPI_COMM_SELF);
  stage.init_particles();
  stage.evaluate();
  // The zone is 0.06 m wide; the kernel of a level-1 particle reaches 0.052 m: within it of
  // the other phase every particle must be at level 2 (a particle that entered the zone in the
  // last step splits at the start of the next, 0.008 m of margin).
  const double reach1 = 0.5 * WendlandC2Kernel<2>::support * cfg.h();
  const BubbleEnergy e0 = stage.energy();
  std::size_t n_max = 0, off_level = 0, walls = 0;
  double least = e0.total(), gain_max = 0.0;
  for (int k = 1; k <= 10; ++k) {
    while (stage.time() < 0.01 * k) stage.step();
    const WallCount w = wall_levels(stage, reach1, 2);
    const BubbleEnergy e = stage.energy();
    // A scheme whose only losses are dissipative does not gain energy: the rise above the
    // least total so far.
    gain_max = std::max(gain_max, (e.total() - least) / e0.gas_internal);
    least = std::min(least, e.total());
    std::printf(
        "t = %.3f s: %zu particles, %zu at the wall (%zu not at level 2); energy: liquid kinetic "
        "%.2f, gas internal %.2f, liquid compression %.2f J/m, total %+.3f %% of the gas's "
        "start\n",
        stage.time(), stage.particles().n_owned, w.at_wall, w.off_level, e.liquid_kinetic,
        e.gas_internal, e.liquid_compression, 100 * (e.total() - e0.total()) / e0.gas_internal);
    n_max = std::max(n_max, stage.particles().n_owned);
    off_level += w.off_level;
    walls += w.at_wall;
    EXPECT_GT(w.at_wall, 100u);
  }
  const double loss = (e0.total() - stage.energy().total()) / e0.gas_internal;
  const auto& c = stage.refinement_counts();
  std::printf(
      "%llu splits, %llu merges; at most %zu particles (uniform at 0.01 m: 6400); energy lost "
      "%.3f %% of the gas's, the largest rise %.3f %%\n",
      static_cast<unsigned long long>(c.splits), static_cast<unsigned long long>(c.merges), n_max,
      100 * loss, 100 * gain_max);
  // The zone has moved with the wall: particles split into it.
  EXPECT_GT(c.splits, 0u);
  EXPECT_EQ(off_level, 0u) << "of " << walls << " particles at the wall";
  EXPECT_LE(n_max, 6400u / 5);
  // Energy. Physics: no rise beyond 0.5 % of the gas's energy (the time integration's error),
  // losses below 10 %. Regression: the loss within a factor 2 of the measured 3.06 %.
  EXPECT_LT(gain_max, 0.005);
  EXPECT_LT(loss, 0.10);
  EXPECT_GT(loss, 0.0153);
  EXPECT_LT(loss, 0.0612);
}

}  // namespace uwx
