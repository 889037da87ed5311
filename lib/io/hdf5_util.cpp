#include "io/hdf5_util.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace uwx::hdf5 {
namespace {

herr_t collect_error(unsigned /*n*/, const H5E_error2_t* err, void* client) {
  auto* out = static_cast<std::vector<std::string>*>(client);
  std::string msg = err->func_name ? err->func_name : "?";
  if (err->desc && *err->desc) msg += ": " + std::string(err->desc);
  out->push_back(msg);
  return 0;
}

/// Why writing `file` failed, as far as its file system tells: "" when it does not explain it.
std::string write_failure_cause(const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(file).has_parent_path() ? fs::path(file).parent_path() : ".";
  struct statvfs fsys {};
  // A write that finds no space takes what fits first, so the disk it failed on is full to the
  // last blocks (under a MiB).
  if (::statvfs(dir.c_str(), &fsys) == 0) {
    const unsigned long long avail = static_cast<unsigned long long>(fsys.f_bavail) *
                                     static_cast<unsigned long long>(fsys.f_frsize);
    if (avail < (1ull << 20))
      return std::string(std::strerror(ENOSPC)) + " (" + std::to_string(avail) +
             " bytes free on the file system of '" + dir.string() + "')";
  }
  struct rlimit limit {};
  struct stat st {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      ::stat(file.c_str(), &st) == 0 &&
      static_cast<unsigned long long>(st.st_size) + (1ull << 16) >= limit.rlim_cur)
    return std::string(std::strerror(EFBIG)) + " (the file size limit, ulimit -f, is " +
           std::to_string(static_cast<unsigned long long>(limit.rlim_cur)) + " bytes)";
  return "";
}

}  // namespace

std::string error_text() {
  std::vector<std::string> msgs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &msgs);
  H5Eclear2(H5E_DEFAULT);
  if (msgs.empty()) return "no HDF5 error detail";
  if (msgs.size() == 1) return msgs.front();
  return msgs.front() + " ... " + msgs.back();
}

std::string failure(const Where& where, const char* call) {
  std::string msg =
      std::string(where.context) + ": " + call + " failed for file '" + where.file + "'";
  if (!where.dataset.empty()) msg += ", dataset '" + where.dataset + "'";
  if (std::strcmp(where.context, kInput) != 0)
    if (const std::string cause = write_failure_cause(where.file); !cause.empty())
      msg += ": " + cause;
  return msg + " (" + error_text() + ")";
}

void fail(const Where& where, const char* call) {
  throw std::runtime_error(failure(where, call));
}

std::string file_name(hid_t file) {
  const ssize_t len = H5Fget_name(file, nullptr, 0);
  if (len <= 0) return "<unknown file>";
  std::string name(static_cast<std::size_t>(len) + 1, '\0');
  H5Fget_name(file, name.data(), name.size());
  name.resize(static_cast<std::size_t>(len));
  return name;
}

void write_attribute(hid_t obj, const Where& file_where, const char* name, hid_t type,
                     const void* value) {
  const Where where{file_where.file, std::string("attribute ") + name, file_where.context};
  Id space(check_id(H5Screate(H5S_SCALAR), where, "H5Screate"), H5Sclose);
  Id attr(check_id(H5Acreate2(obj, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), where,
                   "H5Acreate2"),
          H5Aclose);
  check(H5Awrite(attr.get(), type, value), where, "H5Awrite");
}

hid_t create_parallel_file(const std::string& path, MPI_Comm comm, const Where& where) {
  Id fapl(check_id(H5Pcreate(H5P_FILE_ACCESS), where, "H5Pcreate"), H5Pclose);
  check(H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL), where, "H5Pset_fapl_mpio");
  check(H5Pset_all_coll_metadata_ops(fapl.get(), true), where, "H5Pset_all_coll_metadata_ops");
  check(H5Pset_coll_metadata_write(fapl.get(), true), where, "H5Pset_coll_metadata_write");
  return check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), where,
                  "H5Fcreate");
}

std::string bcast_string(std::string s, MPI_Comm comm, int root) {
  unsigned long long len = s.size();
  MPI_Bcast(&len, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  s.resize(static_cast<std::size_t>(len));
  if (len > 0) MPI_Bcast(s.data(), static_cast<int>(len), MPI_CHAR, root, comm);
  return s;
}

void commit_file(const std::string& tmp, const std::string& path, MPI_Comm comm,
                 const char* context) {
  MPI_Barrier(comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err;
  if (rank == 0) {
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) err = "cannot rename '" + tmp + "' to '" + path + "': " + ec.message();
  }
  err = bcast_string(err, comm);
  if (!err.empty()) throw std::runtime_error(std::string(context) + ": " + err);
}

std::string first_error(const std::string& err, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int mine = err.empty() ? size : rank, first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  return first == size ? std::string() : bcast_string(err, comm, first);
}

std::string reserve_space(const std::string& tmp, const std::string& path, std::uint64_t bytes,
                          const char* context, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err;
  if (rank == 0) {
    // A file that cannot be created (a missing folder) is H5Fcreate's to report, as before.
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    int e = 0;
    if (fd >= 0) {
      if (::fallocate(fd, 0, 0, static_cast<off_t>(bytes)) != 0 && errno != EOPNOTSUPP &&
          errno != ENOSYS)
        e = errno;
      else if (::ftruncate(fd, 0) != 0)  // the blocks go back; HDF5 writes the file from empty
        e = errno;
      ::close(fd);
    }
    if (e != 0) {
      err = std::string(context) + ": cannot write '" + path + "': " + std::strerror(e) +
            " (it needs about " + std::to_string(bytes) + " bytes";
      struct statvfs fsys {};
      struct rlimit limit {};
      const std::string dir = std::filesystem::path(tmp).has_parent_path()
                                  ? std::filesystem::path(tmp).parent_path().string()
                                  : ".";
      if (e == ENOSPC && ::statvfs(dir.c_str(), &fsys) == 0)
        err += "; its file system has " +
               std::to_string(static_cast<unsigned long long>(fsys.f_bavail) * fsys.f_frsize) +
               " free";
      if (e == EFBIG && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        err += "; the file size limit, ulimit -f, is " +
               std::to_string(static_cast<unsigned long long>(limit.rlim_cur)) + " bytes";
      err += ")";
      ::unlink(tmp.c_str());
    }
  }
  return bcast_string(err, comm);
}

void discard_file(const std::string& path, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) std::remove(path.c_str());
  MPI_Barrier(comm);
}

}  // namespace uwx::hdf5
