#include "io/checkpoint.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "io/hdf5_util.hpp"
#include "io/hdf5_writer.hpp"

namespace uwx {
namespace {

using hdf5::check;
using hdf5::check_id;
using hdf5::Id;
using hdf5::Where;

constexpr const char* kFormatAttr = "uwx_checkpoint_format";
constexpr const char* kReadContext = hdf5::kInput;

/// A root attribute of the file: one 8-byte scalar of CheckpointMeta.
struct Scalar {
  const char* name;
  hid_t type;
  void* value;
};

std::vector<Scalar> scalars(CheckpointMeta& m) {
  const hid_t f = H5T_NATIVE_DOUBLE, i = H5T_NATIVE_INT64, u = H5T_NATIVE_UINT64;
  return {{kFormatAttr, i, &m.format},
          {"dimension", i, &m.dimension},
          {"global_n", u, &m.global_n},
          {"time", f, &m.t},
          {"step", i, &m.step},
          {"first_dt", f, &m.first_dt},
          {"next_dt", f, &m.next_dt},
          {"evaluations", u, &m.evaluations},
          {"neighbour_visits", u, &m.neighbour_visits},
          {"wall_putbacks", u, &m.wall_putbacks},
          {"migrated", u, &m.migrated},
          {"rebalances", u, &m.rebalances},
          {"refine_splits", u, &m.refine_splits},
          {"refine_merges", u, &m.refine_merges},
          {"refine_merge_dke", f, &m.refine_merge_dke},
          {"next_out", f, &m.next_out},
          {"next_diag", f, &m.next_diag},
          {"output_interval", f, &m.output_interval},
          {"diagnostics_interval", f, &m.diagnostics_interval},
          {"last_out_t", f, &m.last_out_t},
          {"out_index", i, &m.out_index}};
}

/// The HDF5 type of one component of a field of type T.
template <class T>
hid_t component_type() {
  if constexpr (std::is_same_v<T, std::uint8_t>)
    return H5T_NATIVE_UINT8;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return H5T_NATIVE_UINT32;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return H5T_NATIVE_UINT64;
  else
    return H5T_NATIVE_DOUBLE;  // double, and the components of Vec<D>
}

/// The registry rows a checkpoint holds (FieldInfo::checkpointed).
template <int D>
constexpr auto checkpoint_fields() {
  return field_group<D, FieldGroup::checkpointed>();
}

/// FNV-1a (64 bit) of `n` bytes, continuing from `h`.
std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  return h;
}

/// Sum over this rank's particles of a hash of each particle's fields: independent of the order
/// and of how the particles are shared among the ranks.
template <int D>
std::uint64_t local_checksum(const ParticleSet<D>& ps, std::size_t n) {
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t h = 14695981039346656037ull;
    for_each_desc(checkpoint_fields<D>(), [&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      h = fnv1a(h, FieldValue<T>::data((ps.*d.member)[i]), sizeof(T));
    });
    sum += h;
  }
  return sum;
}

template <int D>
std::uint64_t global_checksum(const ParticleSet<D>& ps, std::size_t n, MPI_Comm comm) {
  std::uint64_t local = local_checksum(ps, n), global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_UINT64_T, MPI_SUM, comm);
  return global;
}

/// Positions or velocities of particles [0, n) as n x D doubles.
template <int D>
std::vector<double> flatten(const std::vector<Vec<D>>& a, std::size_t n) {
  std::vector<double> out(D * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) out[D * i + d] = a[i][d];
  return out;
}

template <int D>
void unflatten(const std::vector<double>& flat, std::vector<Vec<D>>& a) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int d = 0; d < D; ++d) a[i][d] = flat[D * i + d];
}

/// Every rank learns whether any rank failed; all then throw the message of the lowest such rank.
void agree_or_throw(const std::string& path, const std::string& err, MPI_Comm comm) {
  const std::string first = hdf5::first_error(err, comm);
  if (!first.empty()) throw CheckpointError("checkpoint '" + path + "': " + first);
}

void read_attribute(hid_t file, const Where& w, const char* name, hid_t type, void* value) {
  const Where where{w.file, std::string("attribute ") + name, kReadContext};
  if (H5Aexists(file, name) <= 0)
    throw std::runtime_error(std::string("attribute '") + name + "' is missing");
  Id attr(check_id(H5Aopen(file, name, H5P_DEFAULT), where, "H5Aopen"), H5Aclose);
  Id space(check_id(H5Aget_space(attr.get()), where, "H5Aget_space"), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw std::runtime_error(std::string("attribute '") + name + "' is not a scalar");
  check(H5Aread(attr.get(), type, value), where, "H5Aread");
}

/// Check that the open dataset `dset` (`name`) has `global_n` rows of `ncomp` values of the class
/// and size of `type`, and that the file holds them: a corrupt file may declare more rows than it
/// has bytes for (up to 2^64), so nothing is allocated for them before this check.
void check_rows(hid_t dset, const Where& where, const std::string& name, std::uint64_t global_n,
                int ncomp, hid_t type) {
  Id ftype(check_id(H5Dget_type(dset), where, "H5Dget_type"), H5Tclose);
  Id space(check_id(H5Dget_space(dset), where, "H5Dget_space"), H5Sclose);
  const int ndims = ncomp == 1 ? 1 : 2;
  hsize_t dims[2] = {0, 0};
  const bool shape_ok = H5Sget_simple_extent_ndims(space.get()) == ndims &&
                        H5Sget_simple_extent_dims(space.get(), dims, nullptr) == ndims &&
                        dims[0] == global_n && (ndims == 1 || dims[1] == hsize_t(ncomp));
  if (!shape_ok || H5Tget_class(ftype.get()) != H5Tget_class(type) ||
      H5Tget_size(ftype.get()) != H5Tget_size(type))
    throw std::runtime_error("dataset '" + name + "' does not have " + std::to_string(global_n) +
                             " rows of " + std::to_string(ncomp) + " values of the expected type");
  const hsize_t stored = H5Dget_storage_size(dset);
  if (stored / (hsize_t(ncomp) * H5Tget_size(type)) < global_n)
    throw std::runtime_error("dataset '" + name + "' has " + std::to_string(global_n) +
                             " rows, but the file holds " + std::to_string(stored) +
                             " bytes of them (truncated or corrupt)");
}

/// check_rows on dataset `name` of `file`.
void check_dataset(hid_t file, const Where& w, const std::string& name, std::uint64_t global_n,
                   int ncomp, hid_t type) {
  const Where where{w.file, name, kReadContext};
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error("dataset '" + name + "' is missing");
  Id dset(check_id(H5Dopen2(file, name.c_str(), H5P_DEFAULT), where, "H5Dopen2"), H5Dclose);
  check_rows(dset.get(), where, name, global_n, ncomp, type);
}

/// Read rows [offset, offset + count) of dataset `name`, which must pass check_rows.
void read_rows(hid_t file, const Where& w, const std::string& name, std::uint64_t global_n,
               int ncomp, std::uint64_t offset, std::uint64_t count, hid_t type, void* buf) {
  const Where where{w.file, name, kReadContext};
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error("dataset '" + name + "' is missing");
  Id dset(check_id(H5Dopen2(file, name.c_str(), H5P_DEFAULT), where, "H5Dopen2"), H5Dclose);
  check_rows(dset.get(), where, name, global_n, ncomp, type);
  if (count == 0) return;
  const int ndims = ncomp == 1 ? 1 : 2;
  Id space(check_id(H5Dget_space(dset.get()), where, "H5Dget_space"), H5Sclose);
  const hsize_t start[2] = {offset, 0}, local[2] = {count, hsize_t(ncomp)};
  check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, local, nullptr), where,
        "H5Sselect_hyperslab");
  Id mem(check_id(H5Screate_simple(ndims, local, nullptr), where, "H5Screate_simple"), H5Sclose);
  check(H5Dread(dset.get(), type, mem.get(), space.get(), H5P_DEFAULT, buf), where, "H5Dread");
}

std::string read_text(hid_t file, const Where& w, const std::string& name) {
  const Where where{w.file, name, kReadContext};
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error("dataset '" + name + "' is missing");
  hsize_t n = 0;
  {
    Id dset(check_id(H5Dopen2(file, name.c_str(), H5P_DEFAULT), where, "H5Dopen2"), H5Dclose);
    Id space(check_id(H5Dget_space(dset.get()), where, "H5Dget_space"), H5Sclose);
    if (H5Sget_simple_extent_ndims(space.get()) != 1)
      throw std::runtime_error("dataset '" + name + "' is not a text (1D) dataset");
    H5Sget_simple_extent_dims(space.get(), &n, nullptr);
    check_rows(dset.get(), where, name, n, 1, H5T_NATIVE_UINT8);  // before allocating n bytes
  }
  std::string text(static_cast<std::size_t>(n), '\0');
  read_rows(file, w, name, n, 1, 0, n, H5T_NATIVE_UINT8, text.data());
  return text;
}

/// The tables' lengths as text: a line "<file name> <bytes>" per table.
std::string encode_table_bytes(const std::map<std::string, std::uint64_t>& bytes) {
  std::string text;
  for (const auto& [name, n] : bytes) text += name + " " + std::to_string(n) + "\n";
  return text;
}

std::map<std::string, std::uint64_t> decode_table_bytes(const std::string& text) {
  std::map<std::string, std::uint64_t> bytes;
  std::istringstream in(text);
  std::string name;
  std::uint64_t n = 0;
  while (in >> name >> n) bytes[name] = n;
  if (!in.eof()) throw std::runtime_error("dataset 'tables' is not a list of <name> <bytes> lines");
  return bytes;
}

CheckpointMeta read_meta(hid_t file, const Where& w) {
  CheckpointMeta m;
  if (H5Aexists(file, kFormatAttr) <= 0)
    throw std::runtime_error(std::string("not a uwx checkpoint (no '") + kFormatAttr +
                             "' attribute)");
  read_attribute(file, w, kFormatAttr, H5T_NATIVE_INT64, &m.format);
  if (m.format != kCheckpointFormat)
    throw std::runtime_error(
        "checkpoint format " + std::to_string(m.format) + "; this uwx reads format " +
        std::to_string(kCheckpointFormat) +
        (m.format < kCheckpointFormat ? " (continue the run with the uwx that wrote it)" : ""));
  for (const Scalar& s : scalars(m)) read_attribute(file, w, s.name, s.type, s.value);
  m.config_yaml = read_text(file, w, "config_yaml");
  m.xdmf_series = read_text(file, w, "xdmf_series");
  m.table_bytes = decode_table_bytes(read_text(file, w, "tables"));
  return m;
}

/// Open `path` read-only on every rank of `comm` (MPI-IO, independent reads), run body(file,
/// where) and close it; any failure on any rank becomes a CheckpointError on every rank.
template <class Body>
void with_checkpoint_file(const std::string& path, MPI_Comm comm, Body&& body) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int exists = 0;
  if (rank == 0) {
    std::error_code ec;
    exists = std::filesystem::is_regular_file(path, ec) ? 1 : 0;
  }
  MPI_Bcast(&exists, 1, MPI_INT, 0, comm);
  if (!exists) throw CheckpointError("checkpoint '" + path + "': no such file");
  std::string err;
  try {
    hdf5::QuietErrors quiet;
    const Where w{path, "", kReadContext};
    Id fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), w, "H5Pcreate"), H5Pclose);
    check(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), w, "H5Pset_fapl_mpio");
    Id file(check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), w, "H5Fopen"), H5Fclose);
    try {
      body(file.get(), w);
    } catch (const std::exception& e) {
      err = e.what();
    }
    file.close(w, "H5Fclose");
  } catch (const std::exception& e) {
    if (err.empty()) err = e.what();
  }
  agree_or_throw(path, err, comm);
}

}  // namespace

template <int D>
void write_checkpoint(const std::string& path, const ParticleSet<D>& ps, const CheckpointMeta& meta,
                      MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const std::size_t n = ps.n_owned;
  int bad = 0;
  for_each_desc(checkpoint_fields<D>(), [&](const auto& d) { bad |= (ps.*d.member).size() < n; });
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm);
  if (bad)
    throw std::invalid_argument("write_checkpoint('" + path +
                                "'): n_owned exceeds the size of a particle array on some rank");

  CheckpointMeta m = meta;  // rank 0's values go into the file
  for (const Scalar& s : scalars(m)) MPI_Bcast(s.value, 8, MPI_BYTE, 0, comm);
  m.config_yaml = hdf5::bcast_string(m.config_yaml, comm);
  m.xdmf_series = hdf5::bcast_string(m.xdmf_series, comm);
  const std::string tables = hdf5::bcast_string(encode_table_bytes(m.table_bytes), comm);
  m.format = kCheckpointFormat;
  m.dimension = D;
  const std::uint64_t local_n = n;
  std::uint64_t offset = 0;
  MPI_Exscan(&local_n, &offset, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&local_n, &m.global_n, 1, MPI_UINT64_T, MPI_SUM, comm);
  const std::uint64_t checksum = global_checksum(ps, n, comm);

  std::uint64_t row_bytes = 0;
  int datasets = 3;  // the texts below
  for_each_desc(checkpoint_fields<D>(), [&](const auto& d) {
    row_bytes += sizeof((ps.*d.member)[0]);  // a Vec<D> is D doubles
    ++datasets;
  });
  const std::uint64_t text_bytes = m.config_yaml.size() + m.xdmf_series.size() + tables.size();
  hdf5::write_whole_file(
      path, comm, "checkpoint", m.global_n * row_bytes + text_bytes, datasets,
      [&](const std::string& tmp) {
        const Where where{tmp, ""};
        hdf5::QuietErrors quiet;
        Id file(hdf5::create_parallel_file(tmp, comm, where), H5Fclose);
        for (const Scalar& s : scalars(m))
          hdf5::write_attribute(file.get(), where, s.name, s.type, s.value);
        hdf5::write_attribute(file.get(), where, "checksum", H5T_NATIVE_UINT64, &checksum);
        for_each_desc(checkpoint_fields<D>(), [&](const auto& d) {
          using T = typename std::remove_cvref_t<decltype(d)>::Value;
          const auto& a = ps.*d.member;
          if constexpr (std::is_same_v<T, Vec<D>>)
            write_dataset(file.get(), d.info.name, m.global_n, offset, n, D, component_type<T>(),
                          flatten<D>(a, n).data(), comm);
          else
            write_dataset(file.get(), d.info.name, m.global_n, offset, n, 1, component_type<T>(),
                          a.data(), comm);
        });
        auto put_text = [&](const char* name, const std::string& text) {  // rank 0's copy
          write_dataset(file.get(), name, text.size(), 0, rank == 0 ? text.size() : 0, 1,
                        H5T_NATIVE_UINT8, rank == 0 ? text.data() : nullptr, comm);
        };
        put_text("config_yaml", m.config_yaml);
        put_text("xdmf_series", m.xdmf_series);
        put_text("tables", tables);
        file.close(where, "H5Fclose");
      });
}

CheckpointMeta read_checkpoint_meta(const std::string& path, MPI_Comm comm) {
  CheckpointMeta m;
  with_checkpoint_file(path, comm, [&](hid_t file, const Where& w) { m = read_meta(file, w); });
  return m;
}

template <int D>
Checkpoint<D> read_checkpoint(const std::string& path, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  Checkpoint<D> ck;
  std::uint64_t checksum = 0;
  with_checkpoint_file(path, comm, [&](hid_t file, const Where& w) {
    ck.meta = read_meta(file, w);
    read_attribute(file, w, "checksum", H5T_NATIVE_UINT64, &checksum);
    if (ck.meta.dimension != D)
      throw std::runtime_error("it holds a " + std::to_string(ck.meta.dimension) + "D state, not " +
                               std::to_string(D) + "D");
    const std::uint64_t n = ck.meta.global_n;
    // Every dataset holds global_n rows before any is allocated (global_n is read from the file).
    for_each_desc(checkpoint_fields<D>(), [&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      check_dataset(file, w, d.info.name, n, std::is_same_v<T, Vec<D>> ? D : 1,
                    component_type<T>());
    });
    const std::uint64_t lo = n * rank / size, count = n * (rank + 1) / size - lo;
    ParticleSet<D>& ps = ck.particles;
    ps.resize(count);
    ps.n_owned = count;
    for_each_desc(checkpoint_fields<D>(), [&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      auto& a = ps.*d.member;
      if constexpr (std::is_same_v<T, Vec<D>>) {
        std::vector<double> flat(D * count);
        read_rows(file, w, d.info.name, n, D, lo, count, component_type<T>(), flat.data());
        unflatten<D>(flat, a);
      } else {
        read_rows(file, w, d.info.name, n, 1, lo, count, component_type<T>(), a.data());
      }
    });
  });
  if (global_checksum(ck.particles, ck.particles.n_owned, comm) != checksum)
    throw CheckpointError("checkpoint '" + path +
                          "': the particle data does not match its checksum (corrupt file)");
  return ck;
}

std::string checkpoint_path(const std::string& dir, long step) {
  char name[48];
  std::snprintf(name, sizeof name, "checkpoint_%09ld.h5", step);
  return (std::filesystem::path(dir) / name).string();
}

std::size_t prune_checkpoints(const std::string& dir, long step, long keep, MPI_Comm comm) {
  namespace fs = std::filesystem;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  unsigned long long removed = 0;
  if (rank == 0) {
    std::vector<std::pair<long, fs::path>> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const std::string prefix = "checkpoint_", suffix = ".h5";
      if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      const std::string digits =
          name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 18)
        continue;
      const long s = std::stol(digits);
      if (s <= step) found.emplace_back(s, e.path());
    }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a > b; });
    for (std::size_t k = static_cast<std::size_t>(std::max(keep, 0L)); k < found.size(); ++k)
      if (fs::remove(found[k].second, ec)) ++removed;
  }
  MPI_Bcast(&removed, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  return static_cast<std::size_t>(removed);
}

template void write_checkpoint<1>(const std::string&, const ParticleSet<1>&, const CheckpointMeta&,
                                  MPI_Comm);
template void write_checkpoint<2>(const std::string&, const ParticleSet<2>&, const CheckpointMeta&,
                                  MPI_Comm);
template void write_checkpoint<3>(const std::string&, const ParticleSet<3>&, const CheckpointMeta&,
                                  MPI_Comm);
template Checkpoint<1> read_checkpoint<1>(const std::string&, MPI_Comm);
template Checkpoint<2> read_checkpoint<2>(const std::string&, MPI_Comm);
template Checkpoint<3> read_checkpoint<3>(const std::string&, MPI_Comm);

}  // namespace uwx
