// write_fields_h5: one collective file per output time; read back serially on rank 0.
#include "io/hdf5_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "../mpi_temp_dir.hpp"

namespace uwx {
namespace {

namespace fs = std::filesystem;

using testing::comm_rank;
using testing::comm_size;
using testing::TempDir;

constexpr std::uint64_t kGlobalN = 37;

// Field values as functions of the particle id, so any file order can be checked.
double pos(std::uint64_t k, int d) {
  return 0.5 * double(k) + 0.25 * d + 0.125;
}
double vel(std::uint64_t k, int d) {
  return -1.0 * double(k) + d;
}
double pressure(std::uint64_t k) {
  return 1.0e5 + 3.0 * double(k);
}
double density(std::uint64_t k) {
  return 1000.0 + 0.01 * double(k);
}
double mass(std::uint64_t k) {
  return 0.125 + 0.5 * double(k);
}
std::uint8_t phase(std::uint64_t k) {
  return static_cast<std::uint8_t>(k % 4);
}
double energy(std::uint64_t k) {
  return 2.5 * double(k);
}

/// The particles with ids 0..kGlobalN-1 for which owner(id) is this rank, in descending id
/// order, followed by ghosts (ids >= 10000, pressure -1) that must never reach the file.
template <int D, class Owner>
ParticleSet<D> make_particles(Owner owner) {
  ParticleSet<D> ps;
  for (std::uint64_t k = kGlobalN; k-- > 0;) {
    if (owner(k) != comm_rank()) continue;
    const std::size_t i = ps.size();
    ps.resize(i + 1);
    for (int d = 0; d < D; ++d) {
      ps.x[i][d] = pos(k, d);
      ps.v[i][d] = vel(k, d);
    }
    ps.p[i] = pressure(k);
    ps.rho[i] = density(k);
    ps.m[i] = mass(k);
    ps.phase[i] = phase(k);
    ps.id[i] = k;
  }
  ps.n_owned = ps.size();
  for (int g = 0; g < 5; ++g) {
    const std::size_t i = ps.size();
    ps.resize(i + 1);
    if (ps.n_owned > 0) ps.copy(0, i);
    ps.id[i] = 10000 + g;
    ps.p[i] = -1.0;
  }
  return ps;
}

template <int D>
ExtraFields make_extra(const ParticleSet<D>& ps) {
  std::vector<double> e(ps.n_owned);
  for (std::size_t i = 0; i < ps.n_owned; ++i) e[i] = energy(ps.id[i]);
  return {{"energy", e}};
}

struct ReadBack {
  std::vector<hsize_t> dims;
  H5T_class_t cls = H5T_NO_CLASS;
  std::size_t size = 0;
  H5T_sign_t sign = H5T_SGN_ERROR;
};

/// Read dataset `name` of `file` into `out` (converted to `memtype`), recording its shape/type.
template <class T>
ReadBack read_dataset(hid_t file, const std::string& name, hid_t memtype, std::vector<T>& out) {
  ReadBack rb;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << "dataset " << name << " missing";
  if (d < 0) return rb;
  const hid_t space = H5Dget_space(d);
  const int nd = H5Sget_simple_extent_ndims(space);
  rb.dims.resize(static_cast<std::size_t>(nd));
  H5Sget_simple_extent_dims(space, rb.dims.data(), nullptr);
  const hid_t type = H5Dget_type(d);
  rb.cls = H5Tget_class(type);
  rb.size = H5Tget_size(type);
  rb.sign = H5Tget_sign(type);
  hsize_t n = 1;
  for (hsize_t x : rb.dims) n *= x;
  out.assign(n, T{});
  if (n > 0) {
    EXPECT_GE(H5Dread(d, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0);
  }
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  return rb;
}

template <class T>
T read_attribute(hid_t file, const char* name, hid_t memtype) {
  T value{};
  const hid_t a = H5Aopen(file, name, H5P_DEFAULT);
  EXPECT_GE(a, 0) << "attribute " << name << " missing";
  if (a < 0) return value;
  EXPECT_GE(H5Aread(a, memtype, &value), 0);
  H5Aclose(a);
  return value;
}

/// Write a ParticleSet<D> split over the ranks by `owner`, read it back on rank 0 and check it.
template <int D, class Owner>
void check_round_trip(Owner owner) {
  TempDir dir;
  const std::string path = (dir / "fields.h5").string();
  const ParticleSet<D> ps = make_particles<D>(owner);
  const H5Output out = write_fields_h5<D>(path, ps, 0.375, 42, MPI_COMM_WORLD, make_extra(ps));

  EXPECT_EQ(out.global_n, kGlobalN);
  std::vector<std::string> names;
  for (const auto& a : out.attributes) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"velocity", "pressure", "density", "mass", "volume",
                                             "phase", "id", "rank", "energy"}));
  EXPECT_EQ(out.attributes[0].ncomp, 3);
  EXPECT_EQ(out.attributes[5].type, ElemType::u8);
  EXPECT_EQ(out.attributes[6].type, ElemType::u64);
  if (comm_rank() != 0) return;

  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_attribute<double>(f, "time", H5T_NATIVE_DOUBLE), 0.375);
  EXPECT_EQ(read_attribute<std::int64_t>(f, "step", H5T_NATIVE_INT64), 42);
  EXPECT_EQ(read_attribute<int>(f, "dimension", H5T_NATIVE_INT), D);

  std::vector<double> x, v, p, rho, m, vol, e;
  std::vector<std::uint8_t> ph;
  std::vector<std::uint64_t> id;
  std::vector<std::int32_t> rank;
  std::vector<std::int64_t> conn;
  const std::vector<hsize_t> n3{kGlobalN, 3}, n1{kGlobalN};
  EXPECT_EQ(read_dataset(f, "position", H5T_NATIVE_DOUBLE, x).dims, n3);
  EXPECT_EQ(read_dataset(f, "velocity", H5T_NATIVE_DOUBLE, v).dims, n3);
  EXPECT_EQ(read_dataset(f, "pressure", H5T_NATIVE_DOUBLE, p).dims, n1);
  EXPECT_EQ(read_dataset(f, "density", H5T_NATIVE_DOUBLE, rho).dims, n1);
  EXPECT_EQ(read_dataset(f, "mass", H5T_NATIVE_DOUBLE, m).dims, n1);
  EXPECT_EQ(read_dataset(f, "volume", H5T_NATIVE_DOUBLE, vol).dims, n1);
  EXPECT_EQ(read_dataset(f, "energy", H5T_NATIVE_DOUBLE, e).dims, n1);
  const ReadBack rph = read_dataset(f, "phase", H5T_NATIVE_UINT8, ph);
  EXPECT_EQ(rph.dims, n1);
  EXPECT_EQ(rph.cls, H5T_INTEGER);
  EXPECT_EQ(rph.size, 1u);
  EXPECT_EQ(rph.sign, H5T_SGN_NONE);
  const ReadBack rid = read_dataset(f, "id", H5T_NATIVE_UINT64, id);
  EXPECT_EQ(rid.dims, n1);
  EXPECT_EQ(rid.size, 8u);
  EXPECT_EQ(rid.sign, H5T_SGN_NONE);
  const ReadBack rrank = read_dataset(f, "rank", H5T_NATIVE_INT32, rank);
  EXPECT_EQ(rrank.size, 4u);
  EXPECT_EQ(rrank.sign, H5T_SGN_2);
  const ReadBack rconn = read_dataset(f, "connectivity", H5T_NATIVE_INT64, conn);
  EXPECT_EQ(rconn.dims, n1);
  EXPECT_EQ(rconn.size, 8u);
  H5Fclose(f);
  ASSERT_EQ(id.size(), kGlobalN);

  std::vector<std::uint64_t> sorted = id;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint64_t k = 0; k < kGlobalN; ++k) ASSERT_EQ(sorted[k], k) << "ids not 0..N-1";

  for (std::size_t i = 0; i < kGlobalN; ++i) {
    const std::uint64_t k = id[i];
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(x[3 * i + d], d < D ? pos(k, d) : 0.0) << "row " << i << " comp " << d;
      EXPECT_EQ(v[3 * i + d], d < D ? vel(k, d) : 0.0) << "row " << i << " comp " << d;
    }
    EXPECT_EQ(p[i], pressure(k));
    EXPECT_EQ(rho[i], density(k));
    EXPECT_EQ(m[i], mass(k));
    EXPECT_EQ(vol[i], mass(k) / density(k));
    EXPECT_EQ(ph[i], phase(k));
    EXPECT_EQ(e[i], energy(k));
    EXPECT_EQ(rank[i], owner(k));
    EXPECT_EQ(conn[i], static_cast<std::int64_t>(i));
    if (i > 0) {
      EXPECT_LE(rank[i - 1], rank[i]) << "slabs not in rank order";
    }
  }
}

int round_robin(std::uint64_t k) {
  return static_cast<int>(k % std::uint64_t(comm_size()));
}

TEST(Hdf5Writer, RoundTrip2D) {
  check_round_trip<2>(round_robin);
}

TEST(Hdf5Writer, RoundTrip3D) {
  check_round_trip<3>(round_robin);
}

TEST(Hdf5Writer, RoundTrip1D) {
  check_round_trip<1>(round_robin);
}

TEST(Hdf5Writer, RankWithoutParticles) {
  // Everything on the last rank: rank 0 (and any middle rank) owns only ghosts.
  check_round_trip<2>([](std::uint64_t) { return comm_size() - 1; });
}

TEST(Hdf5Writer, EmptySetWritesEmptyDatasets) {
  TempDir dir;
  const std::string path = (dir / "empty.h5").string();
  ParticleSet<3> ps;
  ps.resize(2);  // ghosts only
  const H5Output out = write_fields_h5<3>(path, ps, 0.0, 0, MPI_COMM_WORLD);
  EXPECT_EQ(out.global_n, 0u);
  if (comm_rank() != 0) return;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  std::vector<double> x;
  EXPECT_EQ(read_dataset(f, "position", H5T_NATIVE_DOUBLE, x).dims, (std::vector<hsize_t>{0, 3}));
  H5Fclose(f);
}

TEST(Hdf5Writer, OverwritesAnExistingFile) {
  TempDir dir;
  const std::string path = (dir / "again.h5").string();
  const ParticleSet<2> ps = make_particles<2>(round_robin);
  write_fields_h5<2>(path, ps, 1.0, 1, MPI_COMM_WORLD);
  write_fields_h5<2>(path, ps, 2.0, 2, MPI_COMM_WORLD);
  if (comm_rank() != 0) return;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_attribute<std::int64_t>(f, "step", H5T_NATIVE_INT64), 2);
  H5Fclose(f);
}

TEST(Hdf5Writer, MissingFolderThrowsNamingTheFile) {
  TempDir dir;
  const std::string path = (dir / "no_such_folder" / "f.h5").string();
  const ParticleSet<2> ps = make_particles<2>(round_robin);
  try {
    write_fields_h5<2>(path, ps, 0.0, 0, MPI_COMM_WORLD);
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ".tmp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("H5Fcreate"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(Hdf5Writer, BadExtraFieldThrowsOnEveryRank) {
  TempDir dir;
  const std::string path = (dir / "bad.h5").string();
  const ParticleSet<2> ps = make_particles<2>(round_robin);
  // Only rank 0's field has the wrong length; every rank must still throw (no hang).
  ExtraFields extra = make_extra(ps);
  if (comm_rank() == 0) extra[0].second.push_back(1.0);
  EXPECT_THROW(write_fields_h5<2>(path, ps, 0.0, 0, MPI_COMM_WORLD, extra), std::invalid_argument);
  EXPECT_THROW(write_fields_h5<2>(path, ps, 0.0, 0, MPI_COMM_WORLD, {{"pressure", {}}}),
               std::invalid_argument);
  if (comm_rank() == 0) {
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  }
}

}  // namespace
}  // namespace uwx
