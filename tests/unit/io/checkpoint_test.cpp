// Checkpoint files: write/read round trip (every field bit-exact, ids, attributes, the texts, no
// .tmp left), slices on any rank count, and the errors for missing, foreign, corrupt and
// wrong-dimension files; checkpoint names and pruning.
#include "io/checkpoint.hpp"

#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>

#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "../mpi_temp_dir.hpp"
#include "io/hdf5_writer.hpp"

namespace uwx {
namespace {

namespace fs = std::filesystem;

using testing::comm_rank;
using testing::comm_size;
using testing::TempDir;

/// The value of field `f` of particle `id`: a finite double with random bits (any exponent, so
/// subnormals and values that need all 17 digits too), now and then -0. No arithmetic, so the
/// writer's and the checker's copies are the same bits whatever the compiler contracts.
double value(std::uint64_t id, int f) {
  if ((id + f) % 7 == 0) return -0.0;
  std::uint64_t z = id * 16 + static_cast<std::uint64_t>(f) + 0x9e3779b97f4a7c15ull;  // splitmix64
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  if (((z >> 52) & 0x7ff) == 0x7ff) z ^= 1ull << 62;  // not inf or NaN
  return std::bit_cast<double>(z);
}

/// `n` particles dealt round robin over `size` ranks, rank `rank`'s share (k = rank, rank + size,
/// ..., id n - 1 - k), plus one ghost that is never written.
template <int D>
ParticleSet<D> make_particles(std::uint64_t n, int rank = comm_rank(), int size = comm_size()) {
  ParticleSet<D> ps;
  for (std::uint64_t k = rank; k < n; k += size) {
    const std::uint64_t id = n - 1 - k;
    const std::size_t i = ps.size();
    ps.resize(i + 1);
    for (int d = 0; d < D; ++d) {
      ps.x[i][d] = value(id, d);
      ps.v[i][d] = -value(id, 3 + d);
    }
    ps.m[i] = value(id, 6);
    ps.rho[i] = value(id, 7);
    ps.vol[i] = value(id, 8);
    ps.p[i] = value(id, 9);
    ps.e[i] = value(id, 10);
    ps.h[i] = value(id, 11);
    ps.c[i] = value(id, 12);
    ps.phase[i] = static_cast<std::uint8_t>(id % 4);
    ps.mat[i] = static_cast<std::uint8_t>(255 - id % 7);
    ps.id[i] = id;
    ps.key[i] = id * 32 + 1;
  }
  ps.n_owned = ps.size();
  if (ps.n_owned > 0) {
    ps.push_copy(0);
    ps.id.back() = 1u << 30;
  }
  return ps;
}

/// The first field in which particle i of a and particle j of b differ bitwise, or "".
template <int D>
std::string differing_field(const ParticleSet<D>& a, std::size_t i, const ParticleSet<D>& b,
                            std::size_t j) {
  auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  for (int d = 0; d < D; ++d) {
    if (!eq(a.x[i][d], b.x[j][d])) return "x";
    if (!eq(a.v[i][d], b.v[j][d])) return "v";
  }
  const std::pair<const char*, const std::vector<double> ParticleSet<D>::*> reals[] = {
      {"m", &ParticleSet<D>::m}, {"rho", &ParticleSet<D>::rho}, {"vol", &ParticleSet<D>::vol},
      {"p", &ParticleSet<D>::p}, {"e", &ParticleSet<D>::e},     {"h", &ParticleSet<D>::h},
      {"c", &ParticleSet<D>::c}};
  for (const auto& [name, f] : reals)
    if (!eq((a.*f)[i], (b.*f)[j])) return name;
  if (a.phase[i] != b.phase[j]) return "phase";
  if (a.mat[i] != b.mat[j]) return "mat";
  if (a.id[i] != b.id[j]) return "id";
  if (a.key[i] != b.key[j]) return "key";
  return "";
}

CheckpointMeta sample_meta() {
  CheckpointMeta m;
  m.t = 0.1 + 0.2;
  m.step = 123456789012L;
  m.first_dt = 1.0 / 7.0 * 1e-5;
  m.evaluations = 4;
  m.neighbour_visits = 1ull << 40;
  m.wall_putbacks = 5;
  m.migrated = 6;
  m.rebalances = 7;
  m.refine_splits = 8;
  m.refine_merges = 9;
  m.refine_merge_dke = -1.0 / 3.0;
  m.next_out = 0.35;
  m.next_diag = 0.305;
  m.output_interval = 0.05;
  m.diagnostics_interval = 0.005;
  m.last_out_t = 0.30000000000000004;
  m.out_index = 7;
  m.table_bytes = {{"front.csv", 987}, {"gauges.csv", 654}};
  m.config_yaml = "case: test\ntime:\n  end: 1\n";
  m.xdmf_series = std::string("a\tb\nc\0d", 7);
  return m;
}

template <int D>
void round_trip(std::uint64_t n) {
  TempDir dir;
  const std::string path = (dir.path() / "checkpoint_000000007.h5").string();
  const ParticleSet<D> ps = make_particles<D>(n);
  const CheckpointMeta meta = sample_meta();
  write_checkpoint<D>(path, ps, meta, MPI_COMM_WORLD);
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));

  const Checkpoint<D> ck = read_checkpoint<D>(path, MPI_COMM_WORLD);
  const CheckpointMeta& m = ck.meta;
  EXPECT_EQ(m.format, kCheckpointFormat);
  EXPECT_EQ(m.dimension, D);
  EXPECT_EQ(m.global_n, n);
  EXPECT_EQ(m.t, meta.t);
  EXPECT_EQ(m.step, meta.step);
  EXPECT_EQ(m.first_dt, meta.first_dt);
  EXPECT_EQ(m.evaluations, meta.evaluations);
  EXPECT_EQ(m.neighbour_visits, meta.neighbour_visits);
  EXPECT_EQ(m.wall_putbacks, meta.wall_putbacks);
  EXPECT_EQ(m.migrated, meta.migrated);
  EXPECT_EQ(m.rebalances, meta.rebalances);
  EXPECT_EQ(m.refine_splits, meta.refine_splits);
  EXPECT_EQ(m.refine_merges, meta.refine_merges);
  EXPECT_EQ(m.refine_merge_dke, meta.refine_merge_dke);
  EXPECT_EQ(m.next_out, meta.next_out);
  EXPECT_EQ(m.next_diag, meta.next_diag);
  EXPECT_EQ(m.output_interval, meta.output_interval);
  EXPECT_EQ(m.diagnostics_interval, meta.diagnostics_interval);
  EXPECT_EQ(m.last_out_t, meta.last_out_t);
  EXPECT_EQ(m.out_index, meta.out_index);
  EXPECT_EQ(m.table_bytes, meta.table_bytes);
  EXPECT_EQ(m.config_yaml, meta.config_yaml);
  EXPECT_EQ(m.xdmf_series, meta.xdmf_series);
  const CheckpointMeta only_meta = read_checkpoint_meta(path, MPI_COMM_WORLD);
  EXPECT_EQ(only_meta.step, meta.step);
  EXPECT_EQ(only_meta.config_yaml, meta.config_yaml);

  // Rank r of P holds a contiguous slice; every particle comes back bit-exact, exactly once.
  const ParticleSet<D>& got = ck.particles;
  const std::uint64_t lo = n * comm_rank() / comm_size(), hi = n * (comm_rank() + 1) / comm_size();
  EXPECT_EQ(got.n_owned, got.size());
  EXPECT_EQ(got.n_owned, hi - lo);
  unsigned long long count = got.n_owned, total = 0;
  MPI_Allreduce(&count, &total, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, n);
  const ParticleSet<D> all = make_particles<D>(n, 0, 1);  // entry k has id n - 1 - k
  std::size_t bad = 0;
  for (std::size_t i = 0; i < got.n_owned; ++i) {
    ASSERT_LT(got.id[i], n);
    const std::string f = differing_field(got, i, all, n - 1 - got.id[i]);
    if (!f.empty() && bad++ == 0) ADD_FAILURE() << "particle id " << got.id[i] << ": " << f;
  }
  EXPECT_EQ(bad, 0u);
}

TEST(Checkpoint, RoundTrip1D) {
  round_trip<1>(37);
}
TEST(Checkpoint, RoundTrip2D) {
  round_trip<2>(1001);
}
TEST(Checkpoint, RoundTrip3D) {
  round_trip<3>(64);
}
TEST(Checkpoint, RoundTripFewerParticlesThanRanks) {
  round_trip<2>(1);
}

/// The CheckpointError of read_checkpoint<D>(path) on every rank (empty if none was thrown).
template <int D>
std::string read_error(const std::string& path) {
  try {
    read_checkpoint<D>(path, MPI_COMM_WORLD);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(Checkpoint, MissingFile) {
  TempDir dir;
  const std::string path = (dir.path() / "checkpoint_000000001.h5").string();
  const std::string err = read_error<2>(path);
  EXPECT_NE(err.find(path), std::string::npos) << err;
  EXPECT_NE(err.find("no such file"), std::string::npos) << err;
  EXPECT_THROW(read_checkpoint_meta(path, MPI_COMM_WORLD), CheckpointError);
}

TEST(Checkpoint, NotACheckpoint) {
  TempDir dir;
  const std::string fields = (dir.path() / "fields.h5").string();
  write_fields_h5<2>(fields, make_particles<2>(10), 0.5, 3, MPI_COMM_WORLD);
  std::string err = read_error<2>(fields);
  EXPECT_NE(err.find(fields), std::string::npos) << err;
  EXPECT_NE(err.find("not a uwx checkpoint"), std::string::npos) << err;

  const std::string text = (dir.path() / "text.h5").string();
  if (comm_rank() == 0) std::ofstream(text) << "not HDF5\n";
  MPI_Barrier(MPI_COMM_WORLD);
  err = read_error<2>(text);
  EXPECT_NE(err.find(text), std::string::npos) << err;
}

TEST(Checkpoint, WrongDimension) {
  TempDir dir;
  const std::string path = (dir.path() / "c.h5").string();
  write_checkpoint<2>(path, make_particles<2>(10), sample_meta(), MPI_COMM_WORLD);
  const std::string err = read_error<3>(path);
  EXPECT_NE(err.find("2D state, not 3D"), std::string::npos) << err;
}

TEST(Checkpoint, CorruptDataFailsTheChecksum) {
  TempDir dir;
  const std::string path = (dir.path() / "c.h5").string();
  ParticleSet<2> ps = make_particles<2>(50);
  const double marker = 12345.678901234567;
  if (comm_rank() == 0) ps.m[0] = marker;
  write_checkpoint<2>(path, ps, sample_meta(), MPI_COMM_WORLD);
  if (comm_rank() == 0) {  // flip the lowest bit of the marker's mass in the file
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::string pattern(reinterpret_cast<const char*>(&marker), sizeof marker);
    const std::size_t at = bytes.find(pattern);
    ASSERT_NE(at, std::string::npos);
    bytes[at] ^= 1;
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string err = read_error<2>(path);
  EXPECT_NE(err.find("checksum"), std::string::npos) << err;
  EXPECT_NE(err.find(path), std::string::npos) << err;
}

TEST(Checkpoint, TruncatedFile) {
  TempDir dir;
  const std::string path = (dir.path() / "c.h5").string();
  write_checkpoint<2>(path, make_particles<2>(2000), sample_meta(), MPI_COMM_WORLD);
  if (comm_rank() == 0) fs::resize_file(path, fs::file_size(path) / 2);
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string err = read_error<2>(path);
  EXPECT_NE(err.find(path), std::string::npos) << err;
}

TEST(Checkpoint, NamesAndPruning) {
  EXPECT_EQ(checkpoint_path("out/run", 42), "out/run/checkpoint_000000042.h5");
  TempDir dir;
  const std::string d = dir.path().string();
  if (comm_rank() == 0)
    for (long s : {1L, 2L, 3L, 40L, 50L, 900L}) std::ofstream(checkpoint_path(d, s)) << "x";
  if (comm_rank() == 0) std::ofstream(dir.path() / "checkpoint_notes.h5") << "x";
  MPI_Barrier(MPI_COMM_WORLD);
  // Step 50 just written, keep 2: 40 and 50 stay; 900 (a later step of an earlier run) and files
  // not named like checkpoints are not touched.
  EXPECT_EQ(prune_checkpoints(d, 50, 2, MPI_COMM_WORLD), 3u);
  if (comm_rank() == 0) {
    for (long s : {1L, 2L, 3L}) EXPECT_FALSE(fs::exists(checkpoint_path(d, s))) << s;
    for (long s : {40L, 50L, 900L}) EXPECT_TRUE(fs::exists(checkpoint_path(d, s))) << s;
    EXPECT_TRUE(fs::exists(dir.path() / "checkpoint_notes.h5"));
  }
}

}  // namespace
}  // namespace uwx
