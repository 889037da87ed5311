#include "io/csv.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

#include "io/format_double.hpp"

namespace uwx {
namespace {

std::string bcast_string(std::string s, MPI_Comm comm) {
  unsigned long long len = s.size();
  MPI_Bcast(&len, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  s.resize(static_cast<std::size_t>(len));
  if (len > 0) MPI_Bcast(s.data(), static_cast<int>(len), MPI_CHAR, 0, comm);
  return s;
}

}  // namespace

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns, MPI_Comm comm)
    : CsvWriter(std::move(path), std::move(columns), comm, -1) {}

CsvWriter CsvWriter::append(std::string path, std::vector<std::string> columns, MPI_Comm comm,
                            std::uint64_t keep_bytes) {
  return CsvWriter(std::move(path), std::move(columns), comm, static_cast<long long>(keep_bytes));
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns, MPI_Comm comm,
                     long long append_at)
    : path_(std::move(path)), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter('" + path_ + "'): no columns");
  std::string header;
  for (const std::string& c : columns_) {
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("CsvWriter('" + path_ + "'): bad column name '" + c +
                                  "' (empty, or has a comma, quote or line break)");
    header += (header.empty() ? "" : ",") + c;
  }

  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string err;
  if (rank == 0) {
    try {
      open(header, append_at);
    } catch (const std::runtime_error& e) {
      err = e.what();
    }
  }
  err = bcast_string(err, comm);
  if (!err.empty()) throw std::runtime_error(err);
}

void CsvWriter::open(const std::string& header, long long append_at) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (append_at > 0 && fs::exists(path_, ec)) {
    std::ifstream in(path_, std::ios::binary);
    std::string first;
    std::getline(in, first);
    if (first != header)
      throw std::runtime_error("CsvWriter: cannot continue '" + path_ + "': its header is '" +
                               first + "', not '" + header + "'");
    const std::uintmax_t size = fs::file_size(path_, ec);
    if (ec || size < static_cast<std::uintmax_t>(append_at))
      throw std::runtime_error("CsvWriter: cannot continue '" + path_ + "': it holds " +
                               std::to_string(ec ? 0 : size) + " bytes, fewer than the " +
                               std::to_string(append_at) + " recorded");
    fs::resize_file(path_, static_cast<std::uintmax_t>(append_at), ec);
    if (ec)
      throw std::runtime_error("CsvWriter: cannot cut '" + path_ + "' to " +
                               std::to_string(append_at) + " bytes: " + ec.message());
    file_.reset(std::fopen(path_.c_str(), "a"));
    if (!file_)
      throw std::runtime_error("CsvWriter: cannot open '" + path_ +
                               "' for appending: " + std::strerror(errno));
    bytes_ = static_cast<std::uint64_t>(append_at);
    return;
  }
  file_.reset(std::fopen(path_.c_str(), "w"));
  if (!file_)
    throw std::runtime_error("CsvWriter: cannot open '" + path_ +
                             "' for writing: " + std::strerror(errno));
  write_line(header);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("CsvWriter('" + path_ + "'): row has " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(columns_.size()) + " columns");
  if (!file_) return;
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) line += ',';
    line += format_double(values[k]);
  }
  write_line(line);
}

void CsvWriter::write_line(const std::string& line) {
  if (std::fputs(line.c_str(), file_.get()) < 0 || std::fputc('\n', file_.get()) == EOF ||
      std::fflush(file_.get()) != 0) {
    const int err = errno;
    // Part of the row may have reached the file (a full disk takes what fits): close it and cut
    // it back to its last whole row, so that the table the failed run leaves reads as it did.
    file_.reset();
    std::error_code ec;
    std::filesystem::resize_file(path_, bytes_, ec);
    throw std::runtime_error("CsvWriter: cannot write to '" + path_ + "': " + std::strerror(err));
  }
  bytes_ += line.size() + 1;
}

std::vector<std::pair<double, double>> read_csv_columns(const std::string& path, int a, int b,
                                                        MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<double> flat;
  int ok = 1;
  if (rank == 0) {
    std::ifstream in(path);
    std::string line;
    ok = in && std::getline(in, line) ? 1 : 0;  // the header
    while (ok && std::getline(in, line)) {
      std::vector<double> cells;
      std::size_t from = 0;
      while (from <= line.size()) {
        const std::size_t to = std::min(line.find(',', from), line.size());
        double x = 0.0;
        const auto r = std::from_chars(line.data() + from, line.data() + to, x);
        // NaN cells are written as "nan", which from_chars reads too.
        cells.push_back(r.ec == std::errc() ? x : std::nan(""));
        from = to + 1;
      }
      if (static_cast<int>(cells.size()) <= std::max(a, b)) {
        ok = 0;
        break;
      }
      flat.push_back(cells[a]);
      flat.push_back(cells[b]);
    }
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw std::runtime_error("cannot read the table '" + path + "'");
  unsigned long n = flat.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG, 0, comm);
  flat.resize(n);
  MPI_Bcast(flat.data(), static_cast<int>(n), MPI_DOUBLE, 0, comm);
  std::vector<std::pair<double, double>> rows;
  for (std::size_t k = 0; k + 1 < flat.size(); k += 2) rows.emplace_back(flat[k], flat[k + 1]);
  return rows;
}

void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows, MPI_Comm comm) {
  CsvWriter w(path, columns, comm);
  for (const auto& r : rows) w.row(r);
}

}  // namespace uwx
