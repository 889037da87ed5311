// The same case on any number of ranks gives bitwise the same particles: a small 3D and 2D dam
// break run for 200 steps, a refined 2D dam break (split, merge, variable h) for 1500, and a 1D
// TNT-water shock tube (shock stage: variable h, burn) for 1200, and a 3D spherical charge in water
// (shock stage, octant with mirror symmetry planes, a sphere fill) for 60, on MPI_COMM_WORLD are
// compared, particle by particle (sorted by id), with the same run on rank 0 alone; and some of
// them with two threads in each rank (OpenMP, core/threads.hpp) against one thread on one rank.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/threads.hpp"
#include "decomp/particle_pack.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "refined_case.hpp"
#include "stage/bubble_stage.hpp"
#include "stage/shock_stage.hpp"

namespace uwx {

namespace {

const char* kCase3D = R"(case: db3
dimension: 3
domain: {lo: [0, 0, 0], hi: [1.6, 1.2, 0.5]}
particles: {spacing: 0.05, kernel: gaussian, h_over_spacing: 1.2}
materials:
  water: {density: 1000, sound_speed: 40, dynamic_viscosity: 1.0e-3}
fill:
  - {material: water, lo: [0, 0, 0], hi: [0.5, 1.0, 0.5]}
physics:
  gravity: [0, -9.81, 0]
  viscosity: {model: monaghan, alpha: 0.02}
time: {end: 1.0}
)";

const char* kCase2D = R"(case: db2
dimension: 2
domain: {lo: [0, 0], hi: [2.0, 1.2]}
particles: {spacing: 0.025, kernel: wendland_c2, h_over_spacing: 1.3}
materials:
  water: {density: 1000, sound_speed: 40, dynamic_viscosity: 1.0e-3}
fill:
  - {material: water, lo: [0, 0], hi: [0.5, 1.0]}
physics:
  gravity: [0, -9.81]
  density: summation
  viscosity: {model: hu_adams}
time: {end: 1.0}
)";

const char* kShock1D = R"(case: tw1
dimension: 1
stage: shock
domain: {lo: [0], hi: [0.2]}
particles: {spacing: 5.0e-4}
materials:
  tnt: {eos: jwl, density: 1630}
  water: {eos: mie_gruneisen, density: 1000}
fill:
  - {material: tnt, lo: [0], hi: [0.1]}
  - {material: water, lo: [0.1], hi: [0.2]}
detonation: {point: [0.0]}
time: {end: 1.0e-4}
decomposition: {rebalance_every: 5}
)";

// Two phases: a gas bubble with surface tension rising in a liquid (Hu-Adams, interface force,
// no-slip floor and ceiling): the colour-normal halo and mirror refresh are in the loop.
const char* kCaseBubble = R"(case: bubble2
dimension: 2
domain: {lo: [0, 0], hi: [0.5, 0.6], walls: {y_lo: no_slip, y_hi: no_slip}}
particles: {spacing: 0.02, kernel: gaussian, h_over_spacing: 1.2}
materials:
  liquid: {phase: liquid, density: 1000, sound_speed: 10, background_pressure: 1000,
           dynamic_viscosity: 10}
  bubble: {phase: gas, density: 100, reference_pressure: 14285.714285714286,
           background_pressure: 1000, dynamic_viscosity: 1}
fill:
  - {material: liquid, lo: [0, 0], hi: [0.5, 0.6]}
  - {material: bubble, shape: circle, centre: [0.25, 0.2], radius: 0.1}
physics:
  gravity: [0, -0.98]
  density: summation
  viscosity: {model: hu_adams}
  surface_tension: 24.5
time: {end: 1.0}
)";

const char* kShockSphere3D = R"(case: sph3
dimension: 3
stage: shock
domain:
  lo: [0, 0, 0]
  hi: [0.1, 0.1, 0.1]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles: {spacing: 0.0125}
materials:
  tnt: {eos: jwl, density: 1630}
  water: {eos: mie_gruneisen, density: 1000}
fill:
  - {material: water, lo: [0, 0, 0], hi: [0.1, 0.1, 0.1]}
  - {material: tnt, shape: sphere, centre: [0, 0, 0], radius: 0.022}
physics: {viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}}
detonation: {point: [0, 0, 0]}
time: {end: 1.0e-4}
decomposition: {rebalance_every: 5}
)";

/// Run `steps` steps on `comm`; rank 0 of comm returns every particle, sorted by id.
template <int D, class Stage>
std::vector<PackedParticle<D>> run(const char* text, long steps, MPI_Comm comm, double* t_out,
                                   StageCounters* counters) {
  YamlReader r = YamlReader::from_string(text, "case.yaml");
  const CaseConfig cfg = read_case(r);
  Stage stage(cfg, comm);
  stage.init_particles();
  for (long s = 0; s < steps; ++s) stage.step();
  *t_out = stage.time();
  *counters = stage.counters();
  const auto& ps = stage.particles();
  std::vector<PackedParticle<D>> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) mine.push_back(pack(ps, i));
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int bytes = static_cast<int>(mine.size() * sizeof(PackedParticle<D>));
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int k = 0; k < size; ++k) {
    displs[k] = total;
    total += counts[k];
  }
  std::vector<PackedParticle<D>> all(rank == 0 ? total / sizeof(PackedParticle<D>) : 0);
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0,
              comm);
  const auto id = [](const PackedParticle<D>& q) { return packed_value(q, &ParticleSet<D>::id); };
  std::sort(all.begin(), all.end(), [&](const auto& a, const auto& b) { return id(a) < id(b); });
  return all;
}

/// The run on every rank (with `threads` threads in each) against the run on rank 0 alone with
/// one thread.
template <int D, class Stage>
void expect_rank_independent(const char* text, long steps, int threads = 1) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  double t_par = 0, t_ser = 0;
  StageCounters c_par, c_ser;
  set_pair_loop_threads(threads);
  const auto par = run<D, Stage>(text, steps, MPI_COMM_WORLD, &t_par, &c_par);
  set_pair_loop_threads(1);
  unsigned long long migrated = c_par.migrated, migrated_all = 0;
  MPI_Reduce(&migrated, &migrated_all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank == 0) {
    const auto ser = run<D, Stage>(text, steps, MPI_COMM_SELF, &t_ser, &c_ser);
    ASSERT_EQ(par.size(), ser.size());
    EXPECT_EQ(t_par, t_ser);
    std::size_t differ = 0;
    double dx_max = 0;
    for (std::size_t k = 0; k < ser.size(); ++k) {
      ASSERT_EQ(packed_value(par[k], &ParticleSet<D>::id),
                packed_value(ser[k], &ParticleSet<D>::id));
      const bool same = std::memcmp(&par[k], &ser[k], sizeof(PackedParticle<D>)) == 0;
      differ += !same;
      const Vec<D> xp = packed_value(par[k], &ParticleSet<D>::x);
      const Vec<D> xs = packed_value(ser[k], &ParticleSet<D>::x);
      for (int d = 0; d < D; ++d) dx_max = std::max(dx_max, std::abs(xp[d] - xs[d]));
    }
    std::printf(
        "%dD, %d ranks x %d threads vs 1 x 1, %ld steps, %zu particles (%llu migrations, %llu "
        "rebalances on rank 0): %zu differ (max |dx| %.3g m)\n",
        D, size, threads, steps, ser.size(), migrated_all,
        static_cast<unsigned long long>(c_par.rebalances), differ, dx_max);
    EXPECT_EQ(differ, 0u) << "bitwise identity with the 1-rank run";
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace

TEST(RankIndependence, DamBreak3DBitwise) {
  expect_rank_independent<3, BubbleStage<3, GaussianKernel<3>>>(kCase3D, 200);
}

TEST(RankIndependence, DamBreak2DSummationHuAdamsBitwise) {
  expect_rank_independent<2, BubbleStage<2, WendlandC2Kernel<2>>>(kCase2D, 200);
}

TEST(RankIndependence, ShockTube1DBitwise) {
  // 1200 steps (t = 19 us): the wave has crossed the TNT and the interface, particles have
  // migrated across the cuts.
  expect_rank_independent<1, ShockStage<1, GaussianKernel<1>>>(kShock1D, 1200);
}

TEST(RankIndependence, TwoPhaseBubbleBitwise) {
  expect_rank_independent<2, BubbleStage<2, GaussianKernel<2>>>(kCaseBubble, 200);
}

TEST(RankIndependence, TwoPhaseBubblePositionVerletBitwise) {
  std::string text = kCaseBubble;
  const std::string from = "time: {end: 1.0}";
  text.replace(text.find(from), from.size(), "time: {end: 1.0, scheme: position_verlet}");
  expect_rank_independent<2, BubbleStage<2, GaussianKernel<2>>>(text.c_str(), 200);
}

TEST(RankIndependence, RefinedDamBreak2DBitwise) {
  // 1500 steps (t = 0.2 s): the front has run through the refined box; splits and merges.
  expect_rank_independent<2, BubbleStage<2, WendlandC2Kernel<2>>>(test::kRefinedDamBreak2D, 1500);
}

TEST(RankIndependence, RefinedBubble2DBitwise) {
  // 1000 steps (t = 0.1 s): the water has flowed into the refined circle (43 splits, 1 merge).
  expect_rank_independent<2, BubbleStage<2, WendlandC2Kernel<2>>>(test::kRefinedBubble2D.c_str(),
                                                                  1000);
}

TEST(RankIndependence, InterfaceRefinedBubble2DBitwise) {
  // 600 steps (t = 0.039 s): the zone has followed the wall in (splits), from the interface
  // points of every rank.
  expect_rank_independent<2, BubbleStage<2, WendlandC2Kernel<2>>>(test::kInterfaceBubble2D.c_str(),
                                                                  600);
}

TEST(RankIndependence, ShockSphere3DBitwise) {
  // 60 steps (t = 25 us): the charge has burnt and the shock has crossed the rank cuts.
  expect_rank_independent<3, ShockStage<3, GaussianKernel<3>>>(kShockSphere3D, 60);
}

// Threads inside each rank (core/threads.hpp): two a rank against one thread on one rank. The
// cases cover the continuity density's cell-list walk, the summation density's recorded
// neighbours (one buffer a thread), the colour-gradient pass and the shock stage's variable h.
TEST(ThreadIndependence, DamBreak3DTwoThreadsBitwise) {
  expect_rank_independent<3, BubbleStage<3, GaussianKernel<3>>>(kCase3D, 60, 2);
}

TEST(ThreadIndependence, TwoPhaseBubbleTwoThreadsBitwise) {
  expect_rank_independent<2, BubbleStage<2, GaussianKernel<2>>>(kCaseBubble, 100, 2);
}

TEST(ThreadIndependence, RefinedBubble2DTwoThreadsBitwise) {
  expect_rank_independent<2, BubbleStage<2, WendlandC2Kernel<2>>>(test::kRefinedBubble2D.c_str(),
                                                                  300, 2);
}

TEST(ThreadIndependence, ShockSphere3DTwoThreadsBitwise) {
  expect_rank_independent<3, ShockStage<3, GaussianKernel<3>>>(kShockSphere3D, 40, 2);
}

}  // namespace uwx
