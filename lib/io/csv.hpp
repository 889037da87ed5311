#pragma once
// Small CSV tables for diagnostics (energies, probes, ...): a header line of column names, then one
// line per row of numbers, written by rank 0 only and flushed after every row.
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace uwx {

/// A text field of a CSV line: as it is, or in double quotes (quotes doubled) when it holds a
/// comma, a quote or a line break (RFC 4180).
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

class CsvWriter {
 public:
  /// Collective over `comm`: rank 0 creates (truncates) `path` and writes the header line; other
  /// ranks open nothing. Column names must be non-empty, without commas, quotes or line breaks
  /// (std::invalid_argument). If rank 0 cannot open or write the file, every rank throws
  /// std::runtime_error naming it.
  CsvWriter(std::string path, std::vector<std::string> columns, MPI_Comm comm);

  /// Re-open a table to continue it after a restart (collective, like the constructor): rank 0
  /// cuts `path` to its first `keep_bytes` bytes (the bytes() a checkpoint recorded, so rows
  /// written after the checkpoint go) and appends from there; the header is checked, not
  /// rewritten. A missing file, or keep_bytes == 0, starts a new table with the header. Throws
  /// std::runtime_error on every rank, naming the file, when the file does not start with this
  /// header or is shorter than keep_bytes.
  static CsvWriter append(std::string path, std::vector<std::string> columns, MPI_Comm comm,
                          std::uint64_t keep_bytes);

  /// Append one row, one value per column, in the shortest text that reads back exactly (e.g.
  /// 0.1, 1e-300, inf, nan), then flush. Not collective: rank 0 writes, other ranks only check the
  /// size (std::invalid_argument). Throws std::runtime_error on rank 0 if writing fails (naming
  /// the file and the cause); the file is then closed, cut back to its last whole row.
  void row(const std::vector<double>& values);

  const std::string& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  /// Length of the file so far, header included (rank 0; 0 on the other ranks).
  std::uint64_t bytes() const { return bytes_; }

 private:
  struct Closer {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };

  /// append_at < 0: create; otherwise re-open and cut at append_at bytes (see append()).
  CsvWriter(std::string path, std::vector<std::string> columns, MPI_Comm comm, long long append_at);
  void open(const std::string& header, long long append_at);
  void write_line(const std::string& line);

  std::string path_;
  std::vector<std::string> columns_;
  std::unique_ptr<std::FILE, Closer> file_;  ///< open on rank 0 only
  std::uint64_t bytes_ = 0;
};

/// Columns `a` and `b` (0-based) of the rows of a table written by CsvWriter (rank 0 reads,
/// every rank gets them; collective). Throws std::runtime_error if the file cannot be read.
std::vector<std::pair<double, double>> read_csv_columns(const std::string& path, int a, int b,
                                                        MPI_Comm comm);

/// Write a whole table at once (collective, rank 0 writes): header `columns`, then `rows`.
void write_csv(const std::string& path, const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows, MPI_Comm comm);

}  // namespace uwx
