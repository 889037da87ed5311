// libFuzzer target (structure-aware): the input is a recipe, not a file. It is applied to the
// contents of a real checkpoint (tests/fuzz/checkpoints/*.h5, read once into an in-memory model:
// every attribute and dataset with its type, shape, layout and bytes, whatever they are), and the
// result is written through the HDF5 API as a NEW, well-formed HDF5 file; then the file is read
// the way `uwx --restart FILE` reads it (read_checkpoint_meta, restart_difference, the XDMF
// series, read_checkpoint<D> of the file's dimension and of a wrong one), on MPI_COMM_SELF.
//
// So what is fuzzed is uwx's checkpoint reader on every combination of well-formed content a
// file could hold, not HDF5's parser of corrupt bytes (fuzz_checkpoint_bytes does that; HDF5
// 1.10.8 fails there within seconds, README.md). A bad file must end in a CheckpointError (the
// ConfigError of restart_difference, the std::invalid_argument of decode_xdmf_steps); any other
// exception, a crash, a sanitizer report, an allocation beyond the limits, a hang, a
// CheckpointError that carries a std::bad_alloc / std::length_error / std::out_of_range (the
// reader turns every std::exception into one) or a read that succeeds with particle arrays of
// the wrong size is a finding.
//
// The recipe (a FuzzedDataProvider over the input: integers from its end, bytes and strings from
// its start): the last byte picks the seed, the one before it the options
// (recompute the checksum of the mutated particle data, HDF5's latest file format, dense
// attribute storage, a read of the wrong dimension too), then up to kMaxOps operations, each an
// operation byte and its arguments (see `apply`): drop an object; set values (integer, float and
// string special values, raw bytes, copies between elements and objects); change the element type;
// change the shape; change the storage (contiguous, chunked, compact, deflate, shuffle +
// Fletcher32, big-endian, unwritten, partly written, huge declared rows); add an unknown attribute
// or dataset; swap an object's kind (a dataset made a group, an attribute made a dataset); edit a
// text.
//
// The seeds: UWX_FUZZ_CHECKPOINT_SEEDS (a folder of checkpoints) or tests/fuzz/checkpoints/.
// LLVMFuzzerInitialize checks that every seed, written back unchanged, reads back: a seed of an
// older checkpoint format stops the target (refresh them: README.md).
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cfloat>
#include <cinttypes>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/particles.hpp"
#include "fuzz_common.hpp"
#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/xdmf.hpp"

#ifndef UWX_FUZZ_CHECKPOINT_SEEDS_DIR
#define UWX_FUZZ_CHECKPOINT_SEEDS_DIR "tests/fuzz/checkpoints"
#endif

namespace {

constexpr int kMaxOps = 16;
constexpr std::size_t kMaxElements = 1 << 16;  // per object, after a shape change
constexpr hsize_t kHugeRows = hsize_t(1) << 40;

// --- the model ---------------------------------------------------------------------------------

enum class Cls : std::uint8_t { integer, floating, string, other };

struct Type {
  Cls cls = Cls::other;
  std::size_t size = 0;
  bool is_signed = false;
  hid_t other = -1;  // Cls::other: a native copy of the seed's type (never closed)
};

enum class Space : std::uint8_t { simple, scalar, null };

struct Obj {
  std::string name;   // dataset or group: its path from the root; attribute: its name
  std::string owner;  // attribute: path of the object it is on ("." the root); else ""
  bool is_attr = false;
  bool is_group = false;  // an (empty) group in place of a dataset
  Type type;
  Space space = Space::simple;
  std::vector<hsize_t> dims;
  std::vector<std::uint8_t> data;  // native bytes, count() * type.size; empty when unwritten
  // Storage (datasets).
  bool chunked = false, compact = false, deflate = false, shuffle = false, fletcher = false;
  bool big_endian = false, unwritten = false, partial = false;
  hsize_t chunk_rows = 0;

  std::uint64_t count() const {
    if (space == Space::scalar) return 1;
    if (space == Space::null) return 0;
    std::uint64_t n = 1;
    for (hsize_t d : dims)
      n = d && n > std::numeric_limits<std::uint64_t>::max() / d ? ~0ull : n * d;
    return n;
  }
  bool has_data() const { return !unwritten && !is_group && data.size() == count() * type.size; }
  std::uint64_t rows() const { return space == Space::simple && !dims.empty() ? dims[0] : 1; }
};

struct Seed {
  std::string file;
  int dimension = 0;
  std::vector<Obj> objs;
};

std::vector<Seed> g_seeds;
std::string g_checking;  // the seed LLVMFuzzerInitialize checks
std::string g_path;
YAML::Node g_case;

[[noreturn]] void die(const std::string& msg) {
  std::fprintf(stderr, "fuzz_checkpoint_content: %s\n", msg.c_str());
  std::fflush(stderr);
  std::abort();
}

// --- types and element values ------------------------------------------------------------------

hid_t native_int(std::size_t size, bool is_signed) {
  switch (size) {
    case 1:
      return is_signed ? H5T_NATIVE_INT8 : H5T_NATIVE_UINT8;
    case 2:
      return is_signed ? H5T_NATIVE_INT16 : H5T_NATIVE_UINT16;
    case 4:
      return is_signed ? H5T_NATIVE_INT32 : H5T_NATIVE_UINT32;
    default:
      return is_signed ? H5T_NATIVE_INT64 : H5T_NATIVE_UINT64;
  }
}

/// A new identifier of the memory type of `t` (the caller closes it).
hid_t mem_type(const Type& t) {
  switch (t.cls) {
    case Cls::integer:
      return H5Tcopy(native_int(t.size, t.is_signed));
    case Cls::floating:
      return H5Tcopy(t.size == 4 ? H5T_NATIVE_FLOAT : H5T_NATIVE_DOUBLE);
    case Cls::string: {
      const hid_t s = H5Tcopy(H5T_C_S1);
      H5Tset_size(s, std::max<std::size_t>(t.size, 1));
      H5Tset_strpad(s, H5T_STR_NULLPAD);
      return s;
    }
    case Cls::other:
      break;
  }
  return H5Tcopy(t.other);
}

/// Model type of an HDF5 type; `mem` gets the memory type to read it with (caller closes).
Type model_type(hid_t ftype, hid_t* mem, bool* vlen_string) {
  Type t;
  *vlen_string = false;
  switch (H5Tget_class(ftype)) {
    case H5T_INTEGER:
      t.cls = Cls::integer;
      t.size = H5Tget_size(ftype);
      t.is_signed = H5Tget_sign(ftype) == H5T_SGN_2;
      if (t.size != 1 && t.size != 2 && t.size != 4 && t.size != 8) break;
      *mem = mem_type(t);
      return t;
    case H5T_FLOAT:
      t.cls = Cls::floating;
      t.size = H5Tget_size(ftype);
      if (t.size != 4 && t.size != 8) break;
      *mem = mem_type(t);
      return t;
    case H5T_STRING:
      t.cls = Cls::string;
      if (H5Tis_variable_str(ftype) > 0) {
        *vlen_string = true;
        *mem = H5Tcopy(H5T_C_S1);
        H5Tset_size(*mem, H5T_VARIABLE);
        return t;  // size set by the reader of the values
      }
      t.size = H5Tget_size(ftype);
      *mem = mem_type(t);
      return t;
    default:
      break;
  }
  t = Type{};
  t.other = H5Tget_native_type(ftype, H5T_DIR_ASCEND);
  t.size = H5Tget_size(t.other);
  *mem = H5Tcopy(t.other);
  return t;
}

long double get_num(const Obj& o, std::size_t i) {
  const std::uint8_t* p = o.data.data() + i * o.type.size;
  switch (o.type.cls) {
    case Cls::floating:
      if (o.type.size == 4) {
        float f;
        std::memcpy(&f, p, 4);
        return f;
      } else {
        double d;
        std::memcpy(&d, p, 8);
        return d;
      }
    case Cls::integer: {
      std::uint64_t u = 0;
      std::memcpy(&u, p, o.type.size);  // little-endian host
      if (o.type.is_signed && o.type.size < 8 && (u >> (8 * o.type.size - 1)))
        u |= ~0ull << (8 * o.type.size);
      return o.type.is_signed ? static_cast<long double>(static_cast<std::int64_t>(u))
                              : static_cast<long double>(u);
    }
    case Cls::string: {
      const std::string s(reinterpret_cast<const char*>(p),
                          strnlen(reinterpret_cast<const char*>(p), o.type.size));
      return std::strtold(s.c_str(), nullptr);
    }
    case Cls::other:
      break;
  }
  return 0;
}

void put_num(Obj& o, std::size_t i, long double v) {
  std::uint8_t* p = o.data.data() + i * o.type.size;
  switch (o.type.cls) {
    case Cls::floating:
      if (o.type.size == 4) {
        const float f = static_cast<float>(
            std::isfinite(v) ? std::clamp<long double>(v, -FLT_MAX, FLT_MAX) : v);
        std::memcpy(p, &f, 4);
      } else {
        const double d = static_cast<double>(
            std::isfinite(v) ? std::clamp<long double>(v, -DBL_MAX, DBL_MAX) : v);
        std::memcpy(p, &d, 8);
      }
      return;
    case Cls::integer: {
      const int bits = 8 * static_cast<int>(o.type.size);
      long double lo = o.type.is_signed ? -std::ldexp(1.0L, bits - 1) : 0.0L;
      long double hi =
          o.type.is_signed ? std::ldexp(1.0L, bits - 1) - 1 : std::ldexp(1.0L, bits) - 1;
      if (std::isnan(v)) v = 0;
      v = std::clamp(v, lo, hi);
      std::uint64_t u = o.type.is_signed ? static_cast<std::uint64_t>(static_cast<std::int64_t>(v))
                                         : static_cast<std::uint64_t>(v);
      std::memcpy(p, &u, o.type.size);
      return;
    }
    case Cls::string: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.21Lg", v);
      std::memset(p, 0, o.type.size);
      std::memcpy(p, buf, std::min(o.type.size, std::strlen(buf)));
      return;
    }
    case Cls::other:
      return;
  }
}

// --- reading a seed into the model -------------------------------------------------------------

struct Loader {
  std::vector<Obj>* objs;
  std::string owner;
};

bool read_values(Obj& o, hid_t obj, hid_t ftype, hid_t space) {
  hid_t mem = -1;
  bool vlen = false;
  o.type = model_type(ftype, &mem, &vlen);
  const H5S_class_t sc = H5Sget_simple_extent_type(space);
  o.space = sc == H5S_SCALAR ? Space::scalar : sc == H5S_NULL ? Space::null : Space::simple;
  const int nd = H5Sget_simple_extent_ndims(space);
  o.dims.assign(std::max(nd, 0), 0);
  if (nd > 0) H5Sget_simple_extent_dims(space, o.dims.data(), nullptr);
  const std::uint64_t n = o.count();
  herr_t rc = 0;
  if (vlen) {
    std::vector<char*> ptrs(n, nullptr);
    rc = n ? (o.is_attr ? H5Aread(obj, mem, ptrs.data())
                        : H5Dread(obj, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()))
           : 0;
    std::size_t len = 1;
    for (char* s : ptrs) len = std::max(len, s ? std::strlen(s) : 0);
    o.type.size = len;
    o.data.assign(n * len, 0);
    for (std::size_t i = 0; i < n; ++i)
      if (ptrs[i]) std::memcpy(o.data.data() + i * len, ptrs[i], std::strlen(ptrs[i]));
    if (n && rc >= 0) H5Dvlen_reclaim(mem, space, H5P_DEFAULT, ptrs.data());
  } else {
    o.data.assign(n * o.type.size, 0);
    if (n)
      rc = o.is_attr ? H5Aread(obj, mem, o.data.data())
                     : H5Dread(obj, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, o.data.data());
  }
  H5Tclose(mem);
  return rc >= 0;
}

herr_t load_attr(hid_t obj, const char* name, const H5A_info_t*, void* ctx) {
  auto* l = static_cast<Loader*>(ctx);
  Obj o;
  o.name = name;
  o.owner = l->owner;
  o.is_attr = true;
  const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
  if (a < 0) return -1;
  const hid_t t = H5Aget_type(a), s = H5Aget_space(a);
  const bool ok = read_values(o, a, t, s);
  H5Sclose(s);
  H5Tclose(t);
  H5Aclose(a);
  if (!ok) return -1;
  l->objs->push_back(std::move(o));
  return 0;
}

herr_t load_link(hid_t group, const char* name, const H5L_info_t*, void* ctx);

bool load_object(hid_t parent, const std::string& path, const char* name, std::vector<Obj>& objs) {
  const hid_t id = H5Oopen(parent, name, H5P_DEFAULT);
  if (id < 0) return false;
  Loader attrs{&objs, path};
  bool ok = true;
  const H5I_type_t kind = H5Iget_type(id);
  if (kind == H5I_DATASET) {
    Obj o;
    o.name = path;
    const hid_t t = H5Dget_type(id), s = H5Dget_space(id), dcpl = H5Dget_create_plist(id);
    const H5D_layout_t layout = H5Pget_layout(dcpl);
    o.chunked = layout == H5D_CHUNKED;
    o.compact = layout == H5D_COMPACT;
    if (o.chunked) {
      hsize_t chunk[H5S_MAX_RANK] = {};
      if (H5Pget_chunk(dcpl, H5S_MAX_RANK, chunk) > 0) o.chunk_rows = chunk[0];
    }
    ok = read_values(o, id, t, s);
    H5Pclose(dcpl);
    H5Sclose(s);
    H5Tclose(t);
    objs.push_back(std::move(o));
  } else if (kind == H5I_GROUP) {
    Obj g;
    g.name = path;
    g.is_group = true;
    objs.push_back(std::move(g));
    std::string p = path;
    hsize_t idx = 0;
    ok = H5Literate(id, H5_INDEX_NAME, H5_ITER_INC, &idx, load_link, &p) >= 0;
  }
  if (ok && kind != H5I_DATATYPE) {
    hsize_t idx = 0;
    ok = H5Aiterate2(id, H5_INDEX_NAME, H5_ITER_INC, &idx, load_attr, &attrs) >= 0;
  }
  H5Oclose(id);
  return ok;
}

std::vector<Obj>* g_loading = nullptr;

herr_t load_link(hid_t group, const char* name, const H5L_info_t*, void* ctx) {
  const std::string& parent = *static_cast<std::string*>(ctx);
  const std::string path = parent.empty() ? name : parent + "/" + name;
  return load_object(group, path, name, *g_loading) ? 0 : -1;
}

Seed load_seed(const std::string& file) {
  Seed s;
  s.file = file;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) die("cannot open the seed '" + file + "'");
  g_loading = &s.objs;
  Loader root{&s.objs, "."};
  hsize_t idx = 0;
  std::string top;
  if (H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_INC, &idx, load_attr, &root) < 0 ||
      (idx = 0, H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, &idx, load_link, &top)) < 0)
    die("cannot read the seed '" + file + "'");
  g_loading = nullptr;
  H5Fclose(f);
  for (const Obj& o : s.objs)
    if (o.is_attr && o.owner == "." && o.name == "dimension" && o.has_data() && o.count() == 1)
      s.dimension = static_cast<int>(get_num(o, 0));
  if (s.dimension < 1 || s.dimension > 3) die("the seed '" + file + "' has no dimension 1-3");
  return s;
}

// --- writing the model -------------------------------------------------------------------------

struct Options {
  bool fix_checksum = false, latest = false, dense_attrs = false, wrong_dimension = false;
};

hid_t make_space(const Obj& o, bool chunked) {
  if (o.space == Space::scalar) return H5Screate(H5S_SCALAR);
  if (o.space == Space::null) return H5Screate(H5S_NULL);
  std::vector<hsize_t> max(o.dims);
  if (chunked && !max.empty()) max[0] = H5S_UNLIMITED;
  return H5Screate_simple(static_cast<int>(o.dims.size()), o.dims.data(), max.data());
}

hid_t file_type(const Obj& o) {
  const hid_t t = mem_type(o.type);
  if (o.big_endian && (o.type.cls == Cls::integer || o.type.cls == Cls::floating))
    H5Tset_order(t, H5T_ORDER_BE);
  return t;
}

void write_dataset(hid_t file, const Obj& o) {
  const bool simple = o.space == Space::simple && !o.dims.empty();
  const bool chunked = o.chunked && simple;
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  if (chunked) {
    std::vector<hsize_t> chunk(o.dims);
    chunk[0] = std::clamp<hsize_t>(o.chunk_rows ? o.chunk_rows : o.dims[0], 1, 4096);
    for (std::size_t k = 1; k < chunk.size(); ++k) chunk[k] = std::max<hsize_t>(chunk[k], 1);
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    if (o.shuffle) H5Pset_shuffle(dcpl);
    if (o.deflate && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(dcpl, 1);
    if (o.fletcher) H5Pset_fletcher32(dcpl);
  } else if (o.compact && o.data.size() < 32768) {
    H5Pset_layout(dcpl, H5D_COMPACT);
  } else if (o.unwritten) {
    H5Pset_alloc_time(dcpl, H5D_ALLOC_TIME_LATE);
  }
  const hid_t space = make_space(o, chunked), ftype = file_type(o), mtype = mem_type(o.type);
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t d = H5Dcreate2(file, o.name.c_str(), ftype, space, lcpl, dcpl, H5P_DEFAULT);
  if (d >= 0 && o.has_data() && o.count() > 0) {
    if (o.partial && simple && o.dims[0] > 1) {  // the first half of the rows only
      std::vector<hsize_t> start(o.dims.size(), 0), cnt(o.dims);
      cnt[0] = o.dims[0] / 2;
      const hid_t fs = H5Dget_space(d),
                  ms = H5Screate_simple(static_cast<int>(cnt.size()), cnt.data(), nullptr);
      H5Sselect_hyperslab(fs, H5S_SELECT_SET, start.data(), nullptr, cnt.data(), nullptr);
      H5Dwrite(d, mtype, ms, fs, H5P_DEFAULT, o.data.data());
      H5Sclose(ms);
      H5Sclose(fs);
    } else {
      H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, o.data.data());
    }
  }
  if (d >= 0) H5Dclose(d);
  H5Pclose(lcpl);
  H5Tclose(mtype);
  H5Tclose(ftype);
  H5Sclose(space);
  H5Pclose(dcpl);
}

void write_attr(hid_t file, const Obj& o) {
  const hid_t owner = H5Oopen(file, o.owner.c_str(), H5P_DEFAULT);
  if (owner < 0) return;  // its object was dropped or made something else
  const hid_t space = make_space(o, false), ftype = file_type(o), mtype = mem_type(o.type);
  const hid_t a = H5Acreate2(owner, o.name.c_str(), ftype, space, H5P_DEFAULT, H5P_DEFAULT);
  if (a >= 0) {
    if (o.has_data() && o.count() > 0) H5Awrite(a, mtype, o.data.data());
    H5Aclose(a);
  }
  H5Tclose(mtype);
  H5Tclose(ftype);
  H5Sclose(space);
  H5Oclose(owner);
}

/// Write the model to g_path; false when HDF5 cannot even make the file.
bool write_model(const std::vector<Obj>& objs, const Options& opt) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS), fcpl = H5Pcreate(H5P_FILE_CREATE);
  // Dense attribute storage (a fractal heap and a B-tree of names) needs the 1.8 format.
  if (opt.latest || opt.dense_attrs)
    H5Pset_libver_bounds(fapl, H5F_LIBVER_LATEST, H5F_LIBVER_LATEST);
  if (opt.dense_attrs) H5Pset_attr_phase_change(fcpl, 0, 0);  // the root's attributes: dense
  const hid_t file = H5Fcreate(g_path.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  H5Pclose(fcpl);
  H5Pclose(fapl);
  if (file < 0) return false;
  for (const Obj& o : objs) {
    if (o.is_attr) continue;
    if (o.is_group) {
      const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
      H5Pset_create_intermediate_group(lcpl, 1);
      const hid_t g = H5Gcreate2(file, o.name.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
      if (g >= 0) H5Gclose(g);
      H5Pclose(lcpl);
    } else {
      write_dataset(file, o);
    }
  }
  for (const Obj& o : objs)
    if (o.is_attr) write_attr(file, o);
  H5Eclear2(H5E_DEFAULT);
  return H5Fclose(file) >= 0;
}

// --- the checksum of the particle data, as read_checkpoint computes it -------------------------

const Obj* find(const std::vector<Obj>& objs, const std::string& name, bool attr) {
  for (const Obj& o : objs)
    if (o.is_attr == attr && o.name == name && (!attr || o.owner == ".")) return &o;
  return nullptr;
}

template <class T>
bool native_match(const Type& t) {
  if constexpr (std::is_floating_point_v<T>)
    return t.cls == Cls::floating && t.size == sizeof(T);
  else if constexpr (std::is_integral_v<T>)
    return t.cls == Cls::integer && t.size == sizeof(T) && t.is_signed == std::is_signed_v<T>;
  else
    return t.cls == Cls::floating && t.size == 8;  // Vec<D>: D doubles
}

/// Set the root attribute "checksum" to the checksum of the model's particle data when every
/// checkpointed field is there in its own type with global_n rows (else leave it).
template <int D>
void fix_checksum(std::vector<Obj>& objs) {
  const Obj* gn = find(objs, "global_n", true);
  Obj* sum = const_cast<Obj*>(find(objs, "checksum", true));
  if (!gn || !sum || !gn->has_data() || gn->count() != 1 || !sum->has_data() || sum->count() != 1)
    return;
  const long double n_ld = get_num(*gn, 0);
  if (!(n_ld >= 0 && n_ld <= kMaxElements)) return;
  const std::size_t n = static_cast<std::size_t>(n_ld);
  std::vector<std::pair<const std::uint8_t*, std::size_t>> cols;  // data, bytes per row
  bool ok = true;
  uwx::for_each_desc(uwx::field_group<D, uwx::FieldGroup::checkpointed>(), [&](const auto& d) {
    using T = typename std::remove_cvref_t<decltype(d)>::Value;
    const Obj* o = find(objs, d.info.name, false);
    if (!ok || !o || !o->has_data() || !native_match<T>(o->type) || o->count() < n ||
        o->data.size() < n * sizeof(T)) {
      ok = false;
      return;
    }
    cols.emplace_back(o->data.data(), sizeof(T));
  });
  if (!ok) return;
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t h = 14695981039346656037ull;
    for (const auto& [p, bytes] : cols)
      for (std::size_t k = 0; k < bytes; ++k) h = (h ^ p[i * bytes + k]) * 1099511628211ull;
    total += h;
  }
  if (sum->type.cls == Cls::integer && sum->type.size == 8)
    std::memcpy(sum->data.data(), &total, 8);
  else
    put_num(*sum, 0, static_cast<long double>(total));
}

// --- the recipe --------------------------------------------------------------------------------

long double special_int(FuzzedDataProvider& in, long double old) {
  switch (in.ConsumeIntegralInRange(0, 12)) {
    case 0:
      return 0;
    case 1:
      return -1;
    case 2:
      return 1;
    case 3:
      return 4611686018427387904.0L;  // 2^62
    case 4:
      return 9223372036854775808.0L;  // 2^63
    case 5:
      return 9223372036854775807.0L;  // INT64_MAX
    case 6:
      return 18446744073709551615.0L;  // UINT64_MAX
    case 7:
      return -9223372036854775808.0L;  // INT64_MIN
    case 8:
      return old + 1;
    case 9:
      return old - 1;
    case 10:
      return old * 2;
    case 11:
      return static_cast<long double>(in.ConsumeIntegral<std::int64_t>());
    default:
      return static_cast<long double>(in.ConsumeIntegral<std::uint64_t>());
  }
}

long double special_float(FuzzedDataProvider& in, long double old) {
  switch (in.ConsumeIntegralInRange(0, 12)) {
    case 0:
      return std::numeric_limits<double>::quiet_NaN();
    case 1:
      return std::numeric_limits<double>::infinity();
    case 2:
      return -std::numeric_limits<double>::infinity();
    case 3:
      return old == 0 ? -1.0L : -std::fabs(old);
    case 4:
      return std::numeric_limits<double>::denorm_min();
    case 5:
      return DBL_MIN / 2;
    case 6:
      return -0.0L;
    case 7:
      return 0.0L;
    case 8:
      return DBL_MAX;
    case 9:
      return 1e-300L;
    case 10:
      return old * (1 + DBL_EPSILON);
    case 11:
      return old * 1e10L;
    default:
      return in.ConsumeFloatingPoint<double>();
  }
}

std::string special_text(FuzzedDataProvider& in) {
  switch (in.ConsumeIntegralInRange(0, 5)) {
    case 0:
      return "";
    case 1:
      return std::string(70000 + in.ConsumeIntegralInRange(0, 100), 'a');
    case 2:
      return "\xff\xfe\xc3\x28 \xed\xa0\x80 \x80";  // not UTF-8
    case 3:
      return std::string("ab\0cd\n\0", 7);  // embedded NULs
    case 4:
      return std::string(in.ConsumeIntegralInRange(1, 5000), '\n');
    default:
      return in.ConsumeRandomLengthString(256);
  }
}

/// A model object's bytes as one text (uint8 / int8 1D datasets and attributes, strings: all
/// elements joined).
bool is_text(const Obj& o) {
  return o.has_data() &&
         ((o.type.cls == Cls::integer && o.type.size == 1) || o.type.cls == Cls::string);
}

void set_text(Obj& o, const std::string& text) {
  if (o.type.cls == Cls::string) {
    o.type.size = std::max<std::size_t>(text.size(), 1);
    o.space = Space::scalar;
    o.dims.clear();
    o.data.assign(o.type.size, 0);
    std::memcpy(o.data.data(), text.data(), text.size());
  } else {
    o.space = Space::simple;
    o.dims = {text.size()};
    o.data.assign(text.begin(), text.end());
  }
}

/// Resize the data to the current shape: elements repeated cyclically (zeros for none).
void reshape_data(Obj& o, std::vector<std::uint8_t> old) {
  const std::uint64_t n = o.count();
  if (n > kMaxElements) {
    o.unwritten = true;
    o.data.clear();
    return;
  }
  o.data.assign(n * o.type.size, 0);
  if (!old.empty())
    for (std::size_t k = 0; k < o.data.size(); ++k) o.data[k] = old[k % old.size()];
}

void change_type(FuzzedDataProvider& in, Obj& o) {
  if (o.is_group) return;
  Type t;
  switch (in.ConsumeIntegralInRange(0, 8)) {
    case 0:
      t = {Cls::floating, 8, true};
      break;
    case 1:
      t = {Cls::floating, 4, true};
      break;
    case 2:
      t = {Cls::integer, 4, true};
      break;
    case 3:
      t = {Cls::integer, 1, false};
      break;
    case 4:
      t = {Cls::integer, 8, false};
      break;
    case 5:
      t = {Cls::integer, 8, true};
      break;
    case 6:
      t = {Cls::integer, 1, true};
      break;
    case 7:
      t = {Cls::integer, 2, false};
      break;
    default:
      t = {Cls::string, static_cast<std::size_t>(in.ConsumeIntegralInRange(1, 40)), false};
      break;
  }
  if (o.has_data() && o.type.cls != Cls::other) {
    const std::size_t n = o.count();
    std::vector<long double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = get_num(o, i);
    o.type = t;
    o.data.assign(n * t.size, 0);
    for (std::size_t i = 0; i < n; ++i) put_num(o, i, v[i]);
  } else {
    o.type = t;
    reshape_data(o, {});
  }
}

void change_shape(FuzzedDataProvider& in, Obj& o) {
  if (o.is_group) return;
  std::vector<std::uint8_t> old = std::move(o.data);
  const bool had = !o.unwritten;
  const std::uint64_t rows = o.rows();
  const hsize_t cols = o.space == Space::simple && o.dims.size() > 1 ? o.dims[1] : 1;
  o.unwritten = false;
  switch (in.ConsumeIntegralInRange(0, 10)) {
    case 0:
      o.space = Space::scalar;
      o.dims.clear();
      break;
    case 1:
      o.space = Space::null;
      o.dims.clear();
      break;
    case 2:  // 1D of a few
      o.space = Space::simple;
      o.dims = {static_cast<hsize_t>(in.ConsumeIntegralInRange(0, 4))};
      break;
    case 3: {  // other row counts
      o.space = Space::simple;
      if (o.dims.empty()) o.dims = {1};
      const hsize_t choices[] = {0, 1, rows ? rows - 1 : 0, rows + 1, 2 * rows, rows / 2};
      o.dims[0] = in.ConsumeBool() ? choices[in.ConsumeIntegralInRange(0, 5)]
                                   : in.ConsumeIntegralInRange<hsize_t>(0, 4 * rows + 4);
      break;
    }
    case 4:  // 2D -> 1D (rows x cols values in one column)
      o.space = Space::simple;
      o.dims = {rows * cols};
      break;
    case 5:  // 1D -> 2D, rows x c
      o.space = Space::simple;
      o.dims = {rows, static_cast<hsize_t>(in.ConsumeIntegralInRange(1, 4))};
      break;
    case 6:  // an extra column
      o.space = Space::simple;
      o.dims = {rows, cols + 1};
      break;
    case 7:  // transposed
      o.space = Space::simple;
      o.dims = {cols, rows};
      break;
    case 8:  // 3D
      o.space = Space::simple;
      o.dims = {rows, cols, static_cast<hsize_t>(in.ConsumeIntegralInRange(1, 3))};
      break;
    case 9:  // a column fewer
      o.space = Space::simple;
      o.dims = {rows, cols > 1 ? cols - 1 : 0};
      break;
    default:  // huge declared rows, nothing written (a well-formed, sparse dataset)
      o.space = Space::simple;
      if (o.dims.empty()) o.dims = {1};
      o.dims[0] = in.ConsumeBool() ? kHugeRows : (hsize_t(1) << in.ConsumeIntegralInRange(20, 58));
      if (o.is_attr) o.dims[0] = 1 << 14;
      break;
  }
  reshape_data(o, had ? std::move(old) : std::vector<std::uint8_t>{});
}

void change_storage(FuzzedDataProvider& in, Obj& o) {
  if (o.is_attr || o.is_group) {
    o.big_endian = !o.big_endian;  // attributes: the byte order is all there is
    return;
  }
  switch (in.ConsumeIntegralInRange(0, 8)) {
    case 0:
      o.chunked = o.compact = false;
      break;
    case 1:
      o.chunked = true;
      o.compact = false;
      o.chunk_rows = in.ConsumeIntegralInRange<hsize_t>(1, 64);
      break;
    case 2:
      o.compact = true;
      o.chunked = false;
      break;
    case 3:
      o.chunked = o.deflate = true;
      break;
    case 4:
      o.chunked = o.shuffle = o.fletcher = true;
      break;
    case 5:
      o.big_endian = !o.big_endian;
      break;
    case 6:
      o.unwritten = true;
      o.data.clear();
      break;  // declared, never written
    case 7:
      o.partial = true;
      o.chunked = true;
      o.chunk_rows = in.ConsumeIntegralInRange<hsize_t>(1, 8);
      break;
    default:  // huge declared rows on a chunked dataset, some chunks written
      o.chunked = true;
      o.chunk_rows = 16;
      if (o.space == Space::simple && !o.dims.empty() && o.has_data()) {
        o.partial = true;
        o.dims[0] = o.dims[0] * 2 + 16;  // the first half (the data) written
        std::vector<std::uint8_t> old = std::move(o.data);
        reshape_data(o, std::move(old));
      }
      break;
  }
}

void set_values(FuzzedDataProvider& in, Obj& o, const std::vector<Obj>& objs) {
  if (!o.has_data()) return;
  if (o.type.cls == Cls::string || (is_text(o) && in.ConsumeBool())) {
    set_text(o, special_text(in));
    return;
  }
  const std::size_t n = o.count();
  if (n == 0 || o.type.cls == Cls::other) return;
  const std::size_t cols = o.space == Space::simple && o.dims.size() > 1 ? o.dims[1] : 1;
  std::size_t first = 0, step = 1, last = n;  // elements [first, last) by step
  switch (in.ConsumeIntegralInRange(0, 3)) {
    case 0:
      first = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
      last = first + 1;
      break;
    case 1:
      break;  // all
    case 2:
      first = in.ConsumeIntegralInRange<std::size_t>(0, cols - 1);
      step = cols;
      break;  // a column
    default:
      first = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
      last = std::min(n, first + in.ConsumeIntegralInRange<std::size_t>(1, 64));
      break;
  }
  const int how = in.ConsumeIntegralInRange(0, 3);
  std::vector<std::uint8_t> raw;
  if (how == 2) raw = in.ConsumeBytes<std::uint8_t>(o.type.size);
  const std::size_t src = in.ConsumeIntegralInRange<std::size_t>(0, n - 1);
  const Obj* other =
      objs.empty() ? nullptr : &objs[in.ConsumeIntegralInRange<std::size_t>(0, objs.size() - 1)];
  long double v = 0;
  if (how == 0)
    v = o.type.cls == Cls::floating ? special_float(in, get_num(o, first))
                                    : special_int(in, get_num(o, first));
  for (std::size_t i = first; i < last; i += step) {
    switch (how) {
      case 0:
        put_num(o, i, v);
        break;
      case 1:
        put_num(o, i, get_num(o, src));
        break;  // duplicates (ids)
      case 2:
        for (std::size_t k = 0; k < o.type.size; ++k)
          o.data[i * o.type.size + k] = raw.empty() ? 0xff : raw[k % raw.size()];
        break;
      default:  // a value of another object (global_n := the rows of a dataset, ...)
        if (other && other->has_data() && other->count() > 0 && other->type.cls != Cls::other)
          put_num(o, i,
                  in.ConsumeBool() ? get_num(*other, i % other->count())
                                   : static_cast<long double>(other->rows()));
        break;
    }
  }
}

void edit_text(FuzzedDataProvider& in, Obj& o) {
  if (!is_text(o)) return;
  std::string text(o.data.begin(), o.data.end());
  const std::size_t at = in.ConsumeIntegralInRange<std::size_t>(0, text.size());
  const std::size_t len =
      in.ConsumeIntegralInRange<std::size_t>(0, std::min<std::size_t>(64, text.size() - at));
  const std::string bytes = in.ConsumeRandomLengthString(64);
  switch (in.ConsumeIntegralInRange(0, 2)) {
    case 0:
      text.replace(at, len, bytes);
      break;
    case 1:
      text.insert(at, bytes);
      break;
    default:
      text.erase(at, len);
      break;
  }
  set_text(o, text);
}

std::string new_name(FuzzedDataProvider& in, const std::vector<Obj>& objs) {
  if (!objs.empty() && in.ConsumeBool()) {
    const Obj& o = objs[in.ConsumeIntegralInRange<std::size_t>(0, objs.size() - 1)];
    switch (in.ConsumeIntegralInRange(0, 3)) {
      case 0:
        return o.name + "_2";
      case 1:
        return "x" + o.name;
      case 2:
        return o.name;  // the same name (a collision: the write of the second fails)
      default:
        return "group/" + o.name;
    }
  }
  std::string s = in.ConsumeRandomLengthString(24);
  return s.empty() || s == "." ? "unknown" : s;
}

void add_object(FuzzedDataProvider& in, std::vector<Obj>& objs) {
  Obj o;
  o.name = new_name(in, objs);
  o.is_attr = in.ConsumeBool();
  if (o.is_attr) {
    o.owner = ".";
    if (in.ConsumeBool()) {  // on a dataset
      for (const Obj& d : objs)
        if (!d.is_attr && !d.is_group) {
          o.owner = d.name;
          if (in.ConsumeBool()) break;
        }
    }
  }
  o.type = {Cls::floating, 8, true};
  o.space = in.ConsumeBool() ? Space::scalar : Space::simple;
  if (o.space == Space::simple) o.dims = {in.ConsumeIntegralInRange<hsize_t>(0, 64)};
  reshape_data(o, {});
  change_type(in, o);
  for (std::size_t i = 0; i < o.count(); ++i)
    put_num(o, i, static_cast<long double>(in.ConsumeIntegral<std::int32_t>()));
  objs.push_back(std::move(o));
}

/// An attribute made a dataset of the same name (its data kept), a dataset made a group.
void swap_kind(Obj& o) {
  if (o.is_attr) {
    o.is_attr = false;
    o.name = o.owner == "." ? o.name : o.owner + "/" + o.name;
    o.owner.clear();
  } else if (!o.is_group) {
    o.is_group = true;
    o.data.clear();
  } else {
    o.is_group = false;
    o.type = {Cls::floating, 8, true};
    o.space = Space::simple;
    o.dims = {1};
    reshape_data(o, {});
  }
}

void apply(FuzzedDataProvider& in, std::vector<Obj>& objs) {
  for (int k = 0; k < kMaxOps && in.remaining_bytes() > 0; ++k) {
    const int op = in.ConsumeIntegralInRange(0, 8);
    if (op == 6) {
      add_object(in, objs);
      continue;
    }
    if (objs.empty()) return;
    const std::size_t i = in.ConsumeIntegralInRange<std::size_t>(0, objs.size() - 1);
    Obj& o = objs[i];
    switch (op) {
      case 0:
        objs.erase(objs.begin() + static_cast<std::ptrdiff_t>(i));
        break;
      case 1:
        set_values(in, o, objs);
        break;
      case 2:
        change_type(in, o);
        break;
      case 3:
        change_shape(in, o);
        break;
      case 4:
        change_storage(in, o);
        break;
      case 5:
        edit_text(in, o);
        break;
      case 7:
        swap_kind(o);
        break;
      default:
        set_values(in, o, objs);
        break;
    }
  }
}

// --- reading it back ---------------------------------------------------------------------------

/// A CheckpointError that is an exception of the C++ library in disguise (the reader turns every
/// std::exception into a CheckpointError): an allocation or a conversion went wrong in uwx.
void check_message(const std::string& what) {
  static const bool trace = std::getenv("UWX_FUZZ_TRACE") != nullptr;  // what each read ends in
  if (trace) std::fprintf(stderr, "fuzz_checkpoint_content: rejected: %s\n", what.c_str());
  static const char* const kMasked[] = {"std::bad_alloc",
                                        "bad_array_new_length",
                                        "basic_string",
                                        "vector::",
                                        "_M_",
                                        "stoul",
                                        "stol",
                                        "stoi",
                                        "stod",
                                        "map::at",
                                        "std::bad_"};
  for (const char* m : kMasked)
    if (what.find(m) != std::string::npos)
      die("a C++ library exception inside the reader: " + what);
}

/// read_checkpoint<D>; the metadata when it succeeds.
template <int D>
bool read_as(bool expect_ok, uwx::CheckpointMeta* meta) {
  try {
    const uwx::Checkpoint<D> ck = uwx::read_checkpoint<D>(g_path, MPI_COMM_SELF);
    const std::uint64_t n = ck.meta.global_n;
    bool sizes = ck.particles.n_owned == n && ck.meta.dimension == D;
    ck.particles.for_each_field(
        [&](const auto& d) { sizes = sizes && (ck.particles.*d.member).size() == n; });
    if (!sizes)
      die("read_checkpoint<" + std::to_string(D) + "> returned " +
          std::to_string(ck.particles.n_owned) + " particles for global_n " + std::to_string(n));
    if (meta) *meta = ck.meta;
    if (std::getenv("UWX_FUZZ_TRACE"))
      std::fprintf(stderr, "fuzz_checkpoint_content: read<%d>: %zu particles\n", D,
                   ck.particles.n_owned);
    return true;
  } catch (const uwx::ConfigError& e) {  // CheckpointError included
    check_message(e.what());
    if (expect_ok)
      die("the seed " + g_checking +
          ", unchanged, does not read back (refresh it: README.md): " + e.what());
  }
  return false;
}

bool read_dim(int d, bool expect_ok, uwx::CheckpointMeta* meta) {
  if (d == 1) return read_as<1>(expect_ok, meta);
  if (d == 2) return read_as<2>(expect_ok, meta);
  return read_as<3>(expect_ok, meta);
}

/// What `uwx --restart` does with the file (app/uwx.cpp, stage/simulation.cpp): the metadata
/// (read_checkpoint_meta, or read_checkpoint's own), the recorded case against a case, the XDMF
/// series, read_checkpoint<D> of the dimension the file says; with `wrong`, also of another one.
/// Each file open costs HDF5 a metadata cache (most of an execution's time), so
/// read_checkpoint_meta is called on its own only where read_checkpoint<D> fails.
void read_back(const std::vector<Obj>& objs, int seed_dimension, bool wrong, bool expect_ok) {
  int dim = seed_dimension;
  if (const Obj* o = find(objs, "dimension", true); o && o->has_data() && o->count() >= 1) {
    const long double d = get_num(*o, 0);
    if (d >= 1 && d < 4) dim = static_cast<int>(d);
  }
  uwx::CheckpointMeta meta;
  bool have_meta = read_dim(dim, expect_ok, &meta);
  if (!have_meta) {
    try {
      meta = uwx::read_checkpoint_meta(g_path, MPI_COMM_SELF);
      have_meta = true;
    } catch (const uwx::ConfigError& e) {
      check_message(e.what());
    }
  }
  if (have_meta) {
    try {
      (void)uwx::restart_difference(meta.config_yaml, g_case);
    } catch (const uwx::ConfigError& e) {
      check_message(e.what());
    }
    try {
      (void)uwx::decode_xdmf_steps(meta.xdmf_series);
    } catch (const std::invalid_argument&) {  // resume_run makes it a CheckpointError
    }
  }
  if (wrong) read_dim(dim % 3 + 1, false, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  uwx::fuzz::init_mpi(argc, argv);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // No limits on HDF5's free lists: the ~1 MB metadata cache of each file opened is then reused,
  // not a fresh mmap of ASan's each time (which was 70 % of an execution).
  H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
  g_path = uwx::fuzz::temp_dir() + "/checkpoint_000000001.h5";
  g_case = YAML::Load(uwx::fuzz::kRestartCase);
  const char* env = std::getenv("UWX_FUZZ_CHECKPOINT_SEEDS");
  const std::string dir = env && *env ? env : UWX_FUZZ_CHECKPOINT_SEEDS_DIR;
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".h5") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());  // the seed a recipe's first byte picks: stable
  if (files.empty()) die("no seed checkpoints (*.h5) in '" + dir + "'");
  for (const std::string& f : files) {
    g_checking = f;
    g_seeds.push_back(load_seed(f));
    // The seed written back unchanged must read back (else the format moved on: refresh them).
    if (!write_model(g_seeds.back().objs, Options{})) die("cannot write the model of " + f);
    read_back(g_seeds.back().objs, g_seeds.back().dimension, false, true);
  }
  std::fprintf(stderr, "fuzz_checkpoint_content: %zu seed checkpoints from %s\n", g_seeds.size(),
               dir.c_str());
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const Seed& seed = g_seeds[in.ConsumeIntegral<std::uint8_t>() % g_seeds.size()];
  const std::uint8_t flags = in.ConsumeIntegral<std::uint8_t>();
  Options opt;
  opt.fix_checksum = !(flags & 1);  // by default: so that the mutated data gets past the checksum
  opt.latest = flags & 2;
  opt.dense_attrs = flags & 4;
  opt.wrong_dimension = flags & 8;
  std::vector<Obj> objs = seed.objs;
  apply(in, objs);
  if (opt.fix_checksum) {
    if (seed.dimension == 1) fix_checksum<1>(objs);
    if (seed.dimension == 2) fix_checksum<2>(objs);
    if (seed.dimension == 3) fix_checksum<3>(objs);
  }
  if (!write_model(objs, opt)) return -1;  // not added to the corpus
  read_back(objs, seed.dimension, opt.wrong_dimension, false);
  return 0;
}
