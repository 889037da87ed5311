#pragma once
// Rank-0 console output: progress lines, stage messages, the closing summary.
#include <fmt/core.h>
#include <mpi.h>

#include <cstdio>
#include <string>

namespace uwx {

inline void log_line(MPI_Comm comm, const std::string& line) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return;
  std::fputs(line.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

/// "1h02m03s" / "2m03s" / "3.4s".
inline std::string format_duration(double s) {
  if (!(s >= 0) || s > 1e8) return "?";
  if (s < 60) return fmt::format("{:.1f}s", s);
  const long t = static_cast<long>(s + 0.5);
  if (t < 3600) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}h{:02}m{:02}s", t / 3600, (t / 60) % 60, t % 60);
}

}  // namespace uwx
