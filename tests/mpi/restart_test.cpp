// Checkpoint and restart continue a run bitwise: N steps equal k steps, a checkpoint file, a
// restart and N - k more steps, particle by particle (sorted by id, every field). With P ranks
// in MPI_COMM_WORLD the checkpoint is written on P - 1 ranks (1 when P = 1) and restarted on all
// P and on rank 0 alone, and written on all P and restarted on P - 1; so 2 -> 3 and 2 -> 1 are
// covered by the 3-rank run, 3 -> 4 and 4 -> 3 by the 4-rank one.
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "decomp/particle_pack.hpp"
#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "kernel/wendland.hpp"
#include "refined_case.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

namespace fs = std::filesystem;

// The quick start's dam break (continuity density, Monaghan viscosity).
const char* kCase2D = R"(case: db2
dimension: 2
domain: {lo: [0, 0], hi: [2.5, 1.5]}
particles: {spacing: 0.025, kernel: gaussian, h_over_spacing: 1.2}
materials:
  water: {density: 1000, sound_speed: 50, dynamic_viscosity: 1.0e-3}
fill:
  - {material: water, lo: [0, 0], hi: [0.5, 1.0]}
physics:
  gravity: [0, -9.81]
  viscosity: {model: monaghan, alpha: 0.02}
time: {end: 1.0}
)";

// Summation density, Hu-Adams viscosity, Wendland kernel.
const char* kCase2DSummation = R"(case: db2s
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

const char* kCase3D = R"(case: db3
dimension: 3
domain: {lo: [0, 0, 0], hi: [1.6, 1.2, 0.5]}
particles: {spacing: 0.1, kernel: gaussian, h_over_spacing: 1.2}
materials:
  water: {density: 1000, sound_speed: 40}
fill:
  - {material: water, lo: [0, 0, 0], hi: [0.5, 1.0, 0.5]}
physics:
  gravity: [0, -9.81, 0]
time: {end: 1.0}
decomposition: {rebalance_threshold: 1.02, rebalance_every: 5}
)";

int rank_of(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}

int size_of(MPI_Comm c) {
  int s = 1;
  MPI_Comm_size(c, &s);
  return s;
}

/// Every particle of `ps` over `comm`, sorted by id, on rank 0 of comm (empty elsewhere).
template <int D>
std::vector<PackedParticle<D>> gather_sorted(const ParticleSet<D>& ps, MPI_Comm comm) {
  std::vector<PackedParticle<D>> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) mine.push_back(pack(ps, i));
  const int size = size_of(comm);
  const int bytes = static_cast<int>(mine.size() * sizeof(PackedParticle<D>));
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int k = 0; k < size; ++k) {
    displs[k] = total;
    total += counts[k];
  }
  std::vector<PackedParticle<D>> all(rank_of(comm) == 0 ? total / sizeof(PackedParticle<D>) : 0);
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0,
              comm);
  const auto id = [](const PackedParticle<D>& q) { return packed_value(q, &ParticleSet<D>::id); };
  std::sort(all.begin(), all.end(), [&](const auto& a, const auto& b) { return id(a) < id(b); });
  return all;
}

/// A run's end: the particles (on rank 0 of its communicator) and the stage's scalars.
template <int D>
struct Result {
  std::vector<PackedParticle<D>> particles;
  StageState state;
};

CaseConfig read(const char* text) {
  YamlReader r = YamlReader::from_string(text, "case.yaml");
  return read_case(r);
}

/// `steps` steps from the initial state on `comm`; with k >= 0, a checkpoint after step k.
template <int D, class K>
Result<D> run_fresh(const CaseConfig& cfg, long steps, MPI_Comm comm, long k = -1,
                    const std::string& checkpoint = "") {
  BubbleStage<D, K> stage(cfg, comm);
  stage.init_particles();
  for (;;) {
    if (stage.steps() == k) {
      const StageState st = stage.save_state();
      CheckpointMeta m;
      m.t = st.t;
      m.step = st.step;
      m.first_dt = st.first_dt;
      m.next_dt = st.next_dt;
      m.config_yaml = cfg.resolved_yaml;
      write_checkpoint<D>(checkpoint, stage.particles(), m, comm);
    }
    if (stage.steps() >= steps) break;
    stage.step();
  }
  return {gather_sorted(stage.particles(), comm), stage.save_state()};
}

/// Restart `checkpoint` on `comm` and step until step `until`.
template <int D, class K>
Result<D> run_restarted(const CaseConfig& cfg, const std::string& checkpoint, long until,
                        MPI_Comm comm) {
  Checkpoint<D> ck = read_checkpoint<D>(checkpoint, comm);
  EXPECT_EQ(ck.meta.config_yaml, cfg.resolved_yaml);
  StageState st;
  st.t = ck.meta.t;
  st.step = ck.meta.step;
  st.first_dt = ck.meta.first_dt;
  st.next_dt = ck.meta.next_dt;
  BubbleStage<D, K> stage(cfg, comm);
  stage.restore_state(std::move(ck.particles), st);
  while (stage.steps() < until) stage.step();
  return {gather_sorted(stage.particles(), comm), stage.save_state()};
}

/// Number of particles of `got` that differ bitwise (any field) from `ref`; 0 expected.
template <int D>
std::size_t compare(const Result<D>& ref, const Result<D>& got, const char* what) {
  EXPECT_EQ(got.particles.size(), ref.particles.size()) << what;
  EXPECT_EQ(got.state.t, ref.state.t) << what;  // bitwise
  EXPECT_EQ(got.state.step, ref.state.step) << what;
  EXPECT_EQ(got.state.first_dt, ref.state.first_dt) << what;
  EXPECT_EQ(got.state.next_dt, ref.state.next_dt) << what;
  std::size_t differ = 0;
  for (std::size_t k = 0; k < std::min(ref.particles.size(), got.particles.size()); ++k)
    differ += std::memcmp(&ref.particles[k], &got.particles[k], sizeof(PackedParticle<D>)) != 0;
  EXPECT_EQ(differ, 0u) << what << ": bitwise identity with the uninterrupted run";
  return differ;
}

/// A folder shared by the ranks of MPI_COMM_WORLD for the test's checkpoints.
std::string shared_dir() {
  std::string name;
  if (rank_of(MPI_COMM_WORLD) == 0) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    name = (fs::temp_directory_path() /
            ("uwx_restart_" + std::to_string(getpid()) + "_" + info->name()))
               .string();
    fs::remove_all(name);
    fs::create_directories(name);
  }
  unsigned long len = name.size();
  MPI_Bcast(&len, 1, MPI_UNSIGNED_LONG, 0, MPI_COMM_WORLD);
  name.resize(len);
  MPI_Bcast(name.data(), static_cast<int>(len), MPI_CHAR, 0, MPI_COMM_WORLD);
  return name;
}

template <int D, class K>
void expect_bitwise_restart(const char* text, long n_steps, long k) {
  const CaseConfig cfg = read(text);
  const int rank = rank_of(MPI_COMM_WORLD), size = size_of(MPI_COMM_WORLD);
  const std::string dir = shared_dir();
  const std::string ck_few = checkpoint_path(dir, k), ck_all = dir + "/all.h5";
  const int few = std::max(1, size - 1);  // ranks [0, few) form the communicator `sub`
  MPI_Comm sub = MPI_COMM_NULL;
  MPI_Comm_split(MPI_COMM_WORLD, rank < few ? 0 : MPI_UNDEFINED, rank, &sub);

  // The uninterrupted run (on all ranks; any rank count gives the same bits), and checkpoints
  // after step k written on `sub` and on all ranks.
  const Result<D> ref = run_fresh<D, K>(cfg, n_steps, MPI_COMM_WORLD, k, ck_all);
  if (sub != MPI_COMM_NULL) run_fresh<D, K>(cfg, k, sub, k, ck_few);
  MPI_Barrier(MPI_COMM_WORLD);
  EXPECT_FALSE(fs::exists(ck_few + ".tmp"));

  std::size_t differ = 0;
  Result<D> got = run_restarted<D, K>(cfg, ck_few, n_steps, MPI_COMM_WORLD);
  if (rank == 0) differ += compare(ref, got, "written on few ranks, restarted on all");
  if (sub != MPI_COMM_NULL) {
    got = run_restarted<D, K>(cfg, ck_all, n_steps, sub);
    if (rank == 0) differ += compare(ref, got, "written on all ranks, restarted on few");
  }
  if (rank == 0) {
    got = run_restarted<D, K>(cfg, ck_few, n_steps, MPI_COMM_SELF);
    differ += compare(ref, got, "written on few ranks, restarted on one");
    std::printf(
        "%dD, %zu particles, %ld steps vs %ld + %ld with a checkpoint: written on %d rank(s) and "
        "restarted on %d and on 1, written on %d and restarted on %d: %zu particle(s) differ\n",
        D, ref.particles.size(), n_steps, k, n_steps - k, few, size, size, few, differ);
  }
  if (sub != MPI_COMM_NULL) MPI_Comm_free(&sub);
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) fs::remove_all(dir);
}

}  // namespace

TEST(Restart, DamBreak2DBitwise) {
  expect_bitwise_restart<2, GaussianKernel<2>>(kCase2D, 200, 100);
}

TEST(Restart, DamBreak2DSummationHuAdamsBitwise) {
  expect_bitwise_restart<2, WendlandC2Kernel<2>>(kCase2DSummation, 200, 77);
}

namespace {

/// The case with `time.scheme: position_verlet` (one evaluation per step; the next step's dt
/// travels in the checkpoint).
std::string position_verlet(const char* text) {
  std::string s = text;
  const std::string from = "time: {end: 1.0}";
  s.replace(s.find(from), from.size(), "time: {end: 1.0, scheme: position_verlet}");
  return s;
}

}  // namespace

TEST(Restart, DamBreak2DSummationPositionVerletBitwise) {
  expect_bitwise_restart<2, WendlandC2Kernel<2>>(position_verlet(kCase2DSummation).c_str(), 200,
                                                 77);
}

TEST(Restart, RefinedDamBreak2DBitwise) {
  expect_bitwise_restart<2, WendlandC2Kernel<2>>(test::kRefinedDamBreak2D, 1200, 613);
}

TEST(Restart, RefinedBubble2DBitwise) {
  expect_bitwise_restart<2, WendlandC2Kernel<2>>(test::kRefinedBubble2D.c_str(), 900, 451);
}

TEST(Restart, InterfaceRefinedBubble2DBitwise) {
  expect_bitwise_restart<2, WendlandC2Kernel<2>>(test::kInterfaceBubble2D.c_str(), 600, 301);
}

TEST(Restart, Box3DRebalancingBitwise) {
  expect_bitwise_restart<3, GaussianKernel<3>>(kCase3D, 120, 60);
}

}  // namespace uwx
