#pragma once
// A diagnostics table: one CSV file in the output folder, a row per diagnostics time
// (docs/input.md "Output files"). The run driver opens it (or, on a restart, cuts it to the
// bytes the checkpoint recorded under its file name and appends), writes its rows and records
// its length in every checkpoint; a table may also ask for a row now (the transition) or end
// the run (the transition, the rebound).
#include <mpi.h>

#include <optional>
#include <string>
#include <vector>

namespace uwx {

class Table {
 public:
  virtual ~Table() = default;
  virtual std::string file_name() const = 0;  ///< e.g. "bubble.csv"
  virtual std::vector<std::string> columns() const = 0;
  /// The row of the current state (collective).
  virtual std::vector<double> row() = 0;
  /// After a restart, with the file as the checkpoint left it (collective).
  virtual void resumed(const std::string& /*path*/, MPI_Comm /*comm*/) {}
  /// After every step (collective): true when a row is due now, off the diagnostics schedule.
  virtual bool row_due() { return false; }
  /// After every step's output and checkpoint (collective): the log line that ends the run.
  virtual std::optional<std::string> end_of_run() { return std::nullopt; }
  /// The time the run is expected to end at, when this table ends it (NaN: not known yet).
  virtual std::optional<double> expected_end() const { return std::nullopt; }
};

}  // namespace uwx
