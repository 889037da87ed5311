#include "io/text_file.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace uwx {

void write_text_file(const std::filesystem::path& path, const std::string& text, MPI_Comm comm) {
  namespace fs = std::filesystem;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int ok = 1;
  if (rank == 0) {
    const fs::path tmp = path.string() + ".tmp";
    std::ofstream(tmp, std::ios::binary | std::ios::trunc) << text;
    std::error_code ec;
    fs::rename(tmp, path, ec);
    ok = !ec && fs::file_size(path, ec) == text.size();
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw std::runtime_error("cannot write '" + path.string() + "'");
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
