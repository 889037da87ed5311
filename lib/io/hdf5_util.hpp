#pragma once
// Small HDF5 helpers shared by the field writer (hdf5_writer.cpp) and the checkpoints
// (checkpoint.cpp): HDF5 errors turned into exceptions that name the file, the dataset and (for a
// full disk or the file size limit) the cause, an owning identifier, scalar attributes, and the
// "write to .tmp, rename when complete" commit.
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace uwx::hdf5 {

/// Turns HDF5's automatic error printing off for its lifetime; errors become exceptions instead.
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

/// The context of the messages of failed reads (a read failure is not put down to the disk).
inline constexpr const char* kInput = "HDF5 input";

/// Where an HDF5 call happened, for error messages.
struct Where {
  std::string file;
  std::string dataset;                  ///< empty: the file itself
  const char* context = "HDF5 output";  ///< first words of the message (kInput: a read)
};

/// The outermost and innermost entries of the current HDF5 error stack, which is then cleared.
std::string error_text();

/// "<context>: <call> failed for file '...', dataset '...'[: cause] (detail)". The HDF5 error
/// stack of a failed write says "file write failed" and nothing of errno (the MPI-IO driver keeps
/// it), so for output the cause is read from the file system: a full one ("No space left on
/// device", with the bytes free) or a file at the size limit (`ulimit -f`: "File too large").
std::string failure(const Where& where, const char* call);

/// Throws std::runtime_error(failure(where, call)).
[[noreturn]] void fail(const Where& where, const char* call);

inline hid_t check_id(hid_t id, const Where& where, const char* call) {
  if (id < 0) fail(where, call);
  return id;
}

inline void check(herr_t rc, const Where& where, const char* call) {
  if (rc < 0) fail(where, call);
}

/// Owns an HDF5 identifier and closes it with the matching H5?close.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Id() {
    if (id_ >= 0) closer_(id_);
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;

  hid_t get() const { return id_; }

  /// Close now and report a failure (closing a file flushes it, so this one matters).
  void close(const Where& where, const char* call) {
    const hid_t id = id_;
    id_ = -1;
    check(closer_(id), where, call);
  }

 private:
  hid_t id_;
  Closer closer_;
};

/// The name `file` was opened under.
std::string file_name(hid_t file);

/// Create the scalar attribute `name` of type `type` on `obj` (a file or group) and write it.
void write_attribute(hid_t obj, const Where& where, const char* name, hid_t type,
                     const void* value);

/// Create (truncate) `path` for a collective write over `comm` with the MPI-IO driver and
/// collective metadata; collective.
hid_t create_parallel_file(const std::string& path, MPI_Comm comm, const Where& where);

/// Broadcast a string from rank `root` of `comm`.
std::string bcast_string(std::string s, MPI_Comm comm, int root = 0);

/// Rank 0 removes `path` if it exists (collective).
void discard_file(const std::string& path, MPI_Comm comm);

/// Rank 0 renames tmp to path after every rank has closed the file; all ranks learn the outcome
/// (std::runtime_error "<context>: cannot rename ...").
void commit_file(const std::string& tmp, const std::string& path, MPI_Comm comm,
                 const char* context = "HDF5 output");

/// The message of the lowest rank of `comm` whose `err` is not empty, on every rank; "" when no
/// rank failed. Collective.
std::string first_error(const std::string& err, MPI_Comm comm);

/// Rank 0 makes sure the file system holds `bytes` for `tmp` before HDF5 begins it: it reserves
/// them (fallocate, no data written) and lets them go, the file left empty. Returns "" or the
/// message naming `path` and the cause (a full disk, the file size limit). A file system that
/// cannot reserve (EOPNOTSUPP), or a .tmp that cannot be created (left to H5Fcreate), passes.
/// Collective.
std::string reserve_space(const std::string& tmp, const std::string& path, std::uint64_t bytes,
                          const char* context, MPI_Comm comm);

/// Write the file `path` whole or not at all (collective): `body(tmp)` creates `path + ".tmp"`,
/// fills and closes it, then commit_file renames it to `path`. `raw_bytes` (the datasets' data)
/// and `datasets` size the room it needs, which is reserved first: HDF5 1.10 cannot close a file
/// whose writes failed (the close writes too): on one rank it then crashes in MPI_Finalize, on
/// several its collective close may wait for ever (docs/reliability.md "A full disk"), so a disk
/// without room, or a file beyond `ulimit -f`, is found before the file is begun. When `body`
/// throws std::runtime_error on any rank (the disk filled by another writer meanwhile), every rank
/// throws the first failing rank's message. Either way rank 0 removes the .tmp: a partial file
/// neither holds on to the space of a full disk nor passes for output, and a file of that name
/// written before (by the run a restart continues) stays as it was. A rank whose write fails must
/// still come here (write_dataset agrees on its transfer), so that no rank waits in a collective
/// call the others have left.
template <class Body>
void write_whole_file(const std::string& path, MPI_Comm comm, const char* context,
                      std::uint64_t raw_bytes, int datasets, Body&& body) {
  const std::string tmp = path + ".tmp";
  // HDF5's own part: the superblock, the object headers, the attributes (~0.6 KB a dataset
  // measured in the field files), with room to spare.
  const std::uint64_t bytes = raw_bytes + 8192 + 2048 * static_cast<std::uint64_t>(datasets);
  std::string err = reserve_space(tmp, path, bytes, context, comm);
  if (err.empty()) {
    try {
      body(tmp);
    } catch (const std::runtime_error& e) {
      err = e.what();
    }
    err = first_error(err, comm);
  }
  if (!err.empty()) {
    discard_file(tmp, comm);
    throw std::runtime_error(err);
  }
  commit_file(tmp, path, comm, context);
}

}  // namespace uwx::hdf5
