#pragma once
// Small text files of a run (config.resolved.yaml, transition.json, ...), written and read by
// rank 0.
#include <mpi.h>

#include <filesystem>
#include <string>

namespace uwx {

/// Rank 0 writes `text` to `path` (via `path.tmp` and a rename: a reader, or a run killed
/// meanwhile, finds the earlier file or the new one whole); every rank learns of a failure
/// (std::runtime_error naming the file and the cause, e.g. "No space left on device"), after
/// which the earlier file is as it was and no .tmp is left. Collective.
void write_text_file(const std::filesystem::path& path, const std::string& text, MPI_Comm comm);

/// Rank 0 reads `path`; every rank gets its bytes, or std::runtime_error naming the file.
/// Collective; for small files (under 2 GiB).
std::string read_text_file(const std::filesystem::path& path, MPI_Comm comm);

}  // namespace uwx
