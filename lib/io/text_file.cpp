#include "io/text_file.hpp"

#include <fstream>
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

}  // namespace uwx
