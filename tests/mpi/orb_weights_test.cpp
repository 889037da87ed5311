// The ORB weights (docs/architecture.md "Parallel decomposition"): with
// `decomposition.weights: neighbours` (the default) the ranks share the pair work, the neighbour
// count of the last force pass; with `uniform` they share the particles. Checked after every step
// of a case re-cut whenever the load is 2 % off.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

// Zero gravity, water at rest: a block of full neighbourhoods on the left (x < 0.6) and 60 blobs
// of 4 x 4 particles on the right, whose particles see at most 16 neighbours instead of ~36, so
// that sharing the particles and sharing the pair work cut the domain in different places.
std::string blobs_case(const char* weights) {
  std::string text = R"(case: blobs
dimension: 2
domain: {lo: [0, 0], hi: [2.0, 0.5]}
particles: {spacing: 0.01, kernel: gaussian, h_over_spacing: 1.2}
materials:
  water: {density: 1000, sound_speed: 40, dynamic_viscosity: 1.0e-3}
physics:
  viscosity: {model: monaghan, alpha: 0.02}
time: {end: 1.0}
fill:
  - {material: water, lo: [0, 0], hi: [0.6, 0.5]}
)";
  for (int bx = 0; bx < 12; ++bx)
    for (int by = 0; by < 5; ++by) {
      const double x0 = 0.8 + 0.1 * bx, y0 = 0.05 + 0.1 * by;
      text += "  - {material: water, lo: [" + std::to_string(x0) + ", " + std::to_string(y0) +
              "], hi: [" + std::to_string(x0 + 0.04) + ", " + std::to_string(y0 + 0.04) + "]}\n";
    }
  return text +
         "decomposition: {rebalance_every: 1, rebalance_threshold: 1.02, weights: " + weights +
         "}\n";
}

double max_over_mean(double local, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  double mx = 0, sum = 0;
  MPI_Allreduce(&local, &mx, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&local, &sum, 1, MPI_DOUBLE, MPI_SUM, comm);
  return mx / (sum / size);
}

struct Loads {
  double work = 0, particles = 0;  // worst max/mean over the steps
};

Loads run(const char* weights, long steps) {
  YamlReader r = YamlReader::from_string(blobs_case(weights), "blobs.yaml");
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  Loads worst;
  for (long s = 0; s < steps; ++s) {
    stage.step();
    const auto& ps = stage.particles();
    double work = 0;
    for (std::size_t i = 0; i < ps.n_owned; ++i) work += ps.cost[i];
    if (s < 2) continue;  // the first cut weighs particles alike: no pair counts yet
    worst.work = std::max(worst.work, max_over_mean(work, MPI_COMM_WORLD));
    worst.particles = std::max(worst.particles, max_over_mean(double(ps.n_owned), MPI_COMM_WORLD));
  }
  return worst;
}

}  // namespace

TEST(OrbWeights, NeighbourWeightsBalanceThePairWork) {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const Loads nb = run("neighbours", 12);
  const Loads un = run("uniform", 12);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf(
        "%d ranks, worst max/mean: neighbours: work %.4f particles %.4f; "
        "uniform: work %.4f particles %.4f\n",
        size, nb.work, nb.particles, un.work, un.particles);
  // Re-cut at 2 %; a cut lies between lattice columns (50 particles), which may add ~2 % more.
  EXPECT_LE(nb.work, 1.04);
  EXPECT_LE(un.particles, 1.04);
  if (size > 1) {
    EXPECT_LT(nb.work, un.work) << "the pair work is shared better by its own weight";
  }
}

}  // namespace uwx
