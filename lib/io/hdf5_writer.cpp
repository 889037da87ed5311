#include "io/hdf5_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "io/hdf5_util.hpp"

namespace uwx {
namespace {

using hdf5::bcast_string;
using hdf5::check;
using hdf5::check_id;
using hdf5::Where;
using hdf5::write_attribute;
using H5Id = hdf5::Id;
using QuietHdf5Errors = hdf5::QuietErrors;

hid_t native_type(ElemType t) {
  switch (t) {
    case ElemType::f64:
      return H5T_NATIVE_DOUBLE;
    case ElemType::i32:
      return H5T_NATIVE_INT32;
    case ElemType::i64:
      return H5T_NATIVE_INT64;
    case ElemType::u8:
      return H5T_NATIVE_UINT8;
    case ElemType::u64:
      return H5T_NATIVE_UINT64;
  }
  throw std::logic_error("native_type: unknown ElemType");
}

/// The element type of a field of type T in the field files.
template <class T>
constexpr ElemType elem_type() {
  if constexpr (std::is_same_v<T, std::uint8_t>)
    return ElemType::u8;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return ElemType::u64;
  else
    return ElemType::f64;
}

template <int D>
bool is_builtin_name(const std::string& name) {
  bool builtin = name == "rank" || name == "connectivity";
  ParticleSet<D>::for_each_field([&](const auto& d) {
    builtin = builtin || (d.info.output != FieldOutput::never && name == d.info.name);
  });
  return builtin;
}

/// First problem with this rank's input, or "" when it is fine.
template <int D>
std::string local_input_error(const ParticleSet<D>& ps, double time, const ExtraFields& extra) {
  const std::size_t n = ps.n_owned;
  if (!std::isfinite(time)) return "time is not finite";
  bool short_array = false;
  ParticleSet<D>::for_each_field([&](const auto& d) {
    short_array = short_array || (d.info.output != FieldOutput::never && (ps.*d.member).size() < n);
  });
  if (short_array)
    return "n_owned = " + std::to_string(n) + " exceeds the size of a particle array";
  for (std::size_t k = 0; k < extra.size(); ++k) {
    const auto& [name, values] = extra[k];
    if (name.empty() || name.find_first_of("/\n\"<>&") != std::string::npos)
      return "extra field name '" + name + "' is empty or contains one of / \" < > & newline";
    if (is_builtin_name<D>(name))
      return "extra field '" + name + "' clashes with a built-in dataset";
    for (std::size_t j = 0; j < k; ++j)
      if (extra[j].first == name) return "extra field '" + name + "' is given twice";
    if (values.size() != n)
      return "extra field '" + name + "' has " + std::to_string(values.size()) + " values for " +
             std::to_string(n) + " owned particles";
  }
  return "";
}

/// Check the input on every rank, and that all ranks agree on time, step and extra field names;
/// throws std::invalid_argument on every rank when any rank found a problem.
template <int D>
void validate_input(const std::string& path, const ParticleSet<D>& ps, double time, long step,
                    const ExtraFields& extra, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err = local_input_error(ps, time, extra);

  std::string names;
  for (const auto& f : extra) names += f.first + "\n";
  if (bcast_string(names, comm) != names && err.empty())
    err = "extra field names differ from rank 0's";

  double t_range[2] = {time, -time};
  long s_range[2] = {step, -step};
  MPI_Allreduce(MPI_IN_PLACE, t_range, 2, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(MPI_IN_PLACE, s_range, 2, MPI_LONG, MPI_MAX, comm);
  if (err.empty() && std::isfinite(time) &&
      (t_range[0] != -t_range[1] || s_range[0] != -s_range[1]))
    err = "time or step differs between ranks";

  int bad = err.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm);
  if (bad == 0) return;
  if (err.empty()) err = "invalid input on another rank";
  throw std::invalid_argument("write_fields_h5('" + path + "'), rank " + std::to_string(rank) +
                              ": " + err);
}

/// Positions or velocities of the owned particles as N x 3, zero-padded for D < 3.
template <int D>
std::vector<double> pad_to_3(const std::vector<Vec<D>>& a, std::size_t n) {
  std::vector<double> out(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) out[3 * i + d] = a[i][d];
  return out;
}

}  // namespace

void write_dataset(hid_t file, const std::string& name, std::uint64_t global_n,
                   std::uint64_t offset, std::uint64_t local_n, int ncomp, hid_t type,
                   const void* data, MPI_Comm comm) {
  QuietHdf5Errors quiet;
  const Where where{hdf5::file_name(file), name};
  if (ncomp < 1 || offset + local_n > global_n || (local_n > 0 && data == nullptr))
    throw std::invalid_argument("write_dataset: bad slab for file '" + where.file + "', dataset '" +
                                name + "' (offset " + std::to_string(offset) + ", " +
                                std::to_string(local_n) + " rows of " + std::to_string(global_n) +
                                ", ncomp " + std::to_string(ncomp) + (data ? "" : ", no data") +
                                ")");
  const int ndims = ncomp == 1 ? 1 : 2;
  const hsize_t global_dims[2] = {global_n, static_cast<hsize_t>(ncomp)};
  const hsize_t local_dims[2] = {local_n, static_cast<hsize_t>(ncomp)};

  H5Id file_space(
      check_id(H5Screate_simple(ndims, global_dims, nullptr), where, "H5Screate_simple"), H5Sclose);
  H5Id dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), where, "H5Pcreate"), H5Pclose);
  check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), where, "H5Pset_fill_time");
  H5Id dset(check_id(H5Dcreate2(file, name.c_str(), type, file_space.get(), H5P_DEFAULT, dcpl.get(),
                                H5P_DEFAULT),
                     where, "H5Dcreate2"),
            H5Dclose);

  H5Id mem_space(check_id(H5Screate_simple(ndims, local_dims, nullptr), where, "H5Screate_simple"),
                 H5Sclose);
  if (local_n == 0) {
    check(H5Sselect_none(file_space.get()), where, "H5Sselect_none");
    check(H5Sselect_none(mem_space.get()), where, "H5Sselect_none");
  } else {
    const hsize_t start[2] = {offset, 0};
    check(
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, local_dims, nullptr),
        where, "H5Sselect_hyperslab");
  }

  // An empty dataset has no storage; writing to it fails in MPI-IO (global_n is the same on
  // every rank, so all ranks skip together).
  if (global_n == 0) {
    dset.close(where, "H5Dclose");
    return;
  }
  H5Id dxpl(check_id(H5Pcreate(H5P_DATASET_XFER), where, "H5Pcreate"), H5Pclose);
  check(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), where, "H5Pset_dxpl_mpio");
  static const std::uint64_t kNoData = 0;  // HDF5 rejects a null buffer even for no elements
  std::string err;
  if (H5Dwrite(dset.get(), type, mem_space.get(), file_space.get(), dxpl.get(),
               data ? data : &kNoData) < 0)
    err = hdf5::failure(where, "H5Dwrite");
  // The raw data is where a full disk shows, and on some ranks only (those whose slab did not
  // fit): a rank that threw alone would close the file, a collective call, while the others
  // create the next dataset, and both would wait for ever.
  err = hdf5::first_error(err, comm);
  if (!err.empty()) throw std::runtime_error(err);
  dset.close(where, "H5Dclose");
}

template <int D>
H5Output write_fields_h5(const std::string& path, const ParticleSet<D>& ps, double time, long step,
                         MPI_Comm comm, const ExtraFields& extra,
                         const std::vector<std::string>& requested) {
  validate_input(path, ps, time, step, extra, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);

  const std::uint64_t local_n = ps.n_owned;
  std::uint64_t offset = 0;
  std::uint64_t global_n = 0;
  MPI_Exscan(&local_n, &offset, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  MPI_Allreduce(&local_n, &global_n, 1, MPI_UINT64_T, MPI_SUM, comm);

  // The datasets of the file in its order: put(name, ncomp, type, values) for each, values() making
  // (or returning) this rank's rows when the file is written. The registry's `always` fields in
  // their own type, then the rank and the connectivity, then the requested ones as float64.
  H5Output out;
  out.global_n = global_n;
  const std::size_t n = ps.n_owned;
  auto datasets = [&](auto&& put) {
    ParticleSet<D>::for_each_field([&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      if (d.info.output != FieldOutput::always) return;
      const auto& a = ps.*d.member;
      if constexpr (std::is_same_v<T, Vec<D>>) {
        put(d.member == &ParticleSet<D>::x ? out.geometry : d.info.name, 3, ElemType::f64,
            [&] { return pad_to_3<D>(a, n); });
      } else if (same_member(d.member, &ParticleSet<D>::vol)) {
        // V = m/rho of the written state (the volume of the last density pass lags a step's
        // continuity update): what ParaView's SPH filters (SPH Volume Interpolator, SPH Plane
        // Interpolator) weigh the particles by.
        put(d.info.name, 1, ElemType::f64, [&] {
          std::vector<double> volume(n);
          for (std::size_t i = 0; i < n; ++i) volume[i] = ps.m[i] / ps.rho[i];
          return volume;
        });
      } else {
        put(
            d.info.name, 1, elem_type<T>(), [&]() -> const auto& { return a; });
      }
    });
    put("rank", 1, ElemType::i32, [&] { return std::vector<std::int32_t>(n, rank); });
    put(out.topology, 1, ElemType::i64, [&] {
      std::vector<std::int64_t> connectivity(n);
      std::iota(connectivity.begin(), connectivity.end(), static_cast<std::int64_t>(offset));
      return connectivity;
    });
    ParticleSet<D>::for_each_field([&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      if constexpr (!std::is_same_v<T, Vec<D>>) {
        if (d.info.output != FieldOutput::on_request) return;
        if (std::find(requested.begin(), requested.end(), d.info.name) == requested.end()) return;
        put(d.info.name, 1, ElemType::f64, [&] {
          const auto& a = ps.*d.member;
          std::vector<double> values(n);
          for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<double>(a[i]);
          return values;
        });
      }
    });
    for (const auto& e : extra)  // not a structured binding: clang 14 cannot capture one
      put(
          e.first, 1, ElemType::f64, [&]() -> const auto& { return e.second; });
  };

  std::uint64_t row_bytes = 0;
  int count = 0;
  datasets([&](const std::string&, int ncomp, ElemType t, const auto&) {
    row_bytes += static_cast<std::uint64_t>(ncomp) * H5Tget_size(native_type(t));
    ++count;
  });
  hdf5::write_whole_file(
      path, comm, "HDF5 output", global_n * row_bytes, count, [&](const std::string& tmp) {
        const Where where{tmp, ""};
        QuietHdf5Errors quiet;
        H5Id file(hdf5::create_parallel_file(tmp, comm, where), H5Fclose);

        const std::int64_t step64 = step;
        const int dimension = D;
        write_attribute(file.get(), where, "time", H5T_NATIVE_DOUBLE, &time);
        write_attribute(file.get(), where, "step", H5T_NATIVE_INT64, &step64);
        write_attribute(file.get(), where, "dimension", H5T_NATIVE_INT, &dimension);
        datasets([&](const std::string& name, int ncomp, ElemType t, const auto& values) {
          const auto& rows = values();
          write_dataset(file.get(), name, global_n, offset, local_n, ncomp, native_type(t),
                        rows.data(), comm);
          if (name != out.geometry && name != out.topology)
            out.attributes.push_back({name, ncomp, t});
        });
        file.close(where, "H5Fclose");
      });
  return out;
}

template H5Output write_fields_h5<1>(const std::string&, const ParticleSet<1>&, double, long,
                                     MPI_Comm, const ExtraFields&, const std::vector<std::string>&);
template H5Output write_fields_h5<2>(const std::string&, const ParticleSet<2>&, double, long,
                                     MPI_Comm, const ExtraFields&, const std::vector<std::string>&);
template H5Output write_fields_h5<3>(const std::string&, const ParticleSet<3>&, double, long,
                                     MPI_Comm, const ExtraFields&, const std::vector<std::string>&);

}  // namespace uwx
