#include "io/text_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace uwx {
namespace {

/// Write `text` to `path` through `path.tmp` and a rename, so that a reader (and a run killed
/// meanwhile) sees the earlier file or the new one, never a part. On a failure (a full disk, the
/// file size limit) the .tmp is removed and the earlier file stays as it was; returns the message
/// naming the file and the cause, or "" when done.
std::string write_whole_file(const std::filesystem::path& path, const std::string& text) {
  const std::string tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot create '" + tmp + "': " + std::strerror(errno);
  int err = 0;
  for (std::size_t done = 0; done < text.size() && err == 0;) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n >= 0)
      done += static_cast<std::size_t>(n);
    else if (errno != EINTR)
      err = errno;
  }
  if (::close(fd) != 0 && err == 0) err = errno;  // some file systems report a full disk here
  if (err == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) err = errno;
  if (err == 0) return "";
  ::unlink(tmp.c_str());
  return "cannot write '" + path.string() + "': " + std::strerror(err);
}

}  // namespace

void write_text_file(const std::filesystem::path& path, const std::string& text, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err;
  if (rank == 0) err = write_whole_file(path, text);
  unsigned long long len = err.size();
  MPI_Bcast(&len, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  err.resize(static_cast<std::size_t>(len));
  if (len > 0) MPI_Bcast(err.data(), static_cast<int>(len), MPI_CHAR, 0, comm);
  if (!err.empty()) throw std::runtime_error(err);
}

std::string read_text_file(const std::filesystem::path& path, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  long long size = -1;
  if (rank == 0) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    if (in && (s << in.rdbuf())) {
      text = s.str();
      size = static_cast<long long>(text.size());
    } else if (in && in.peek() == std::ifstream::traits_type::eof()) {
      size = 0;  // an empty file
    }
  }
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, comm);
  if (size < 0) throw std::runtime_error("cannot read '" + path.string() + "'");
  text.resize(static_cast<std::size_t>(size));
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, comm);
  return text;
}

}  // namespace uwx
