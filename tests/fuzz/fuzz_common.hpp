#pragma once
// What the libFuzzer targets of tests/fuzz share: MPI started once for the whole process (the
// readers take a communicator; the targets use MPI_COMM_SELF) and a private temporary folder.
#include <mpi.h>
#include <sanitizer/lsan_interface.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace uwx::fuzz {

/// A small resolved case that a checkpoint's case is compared with (restart_difference finds the
/// differences key by key, so any case does).
constexpr const char* kRestartCase = R"(case: fuzz
dimension: 2
domain: {lo: [0, 0], hi: [1, 1]}
particles: {spacing: 0.05}
time: {end: 0.01}
)";

/// MPI_Init_thread once, its allocations hidden from LeakSanitizer (Open MPI keeps some of them
/// without a pointer to them until exit: a report of those would stop every fuzzing run). No
/// MPI_Finalize: libFuzzer ends the process with exit(), and MPI_Finalize would orphan more.
inline void init_mpi(int* argc, char*** argv) {
  int started = 0;
  MPI_Initialized(&started);
  if (started) return;
  int provided = 0;
  __lsan_disable();
  MPI_Init_thread(argc, argv, MPI_THREAD_SINGLE, &provided);
  __lsan_enable();
}

/// A folder of this process's own under $TMPDIR (or /tmp), removed at exit.
inline const std::string& temp_dir() {
  // Never destroyed: the exit handler that removes the folder runs after the static destructors.
  static const std::string* dir = [] {
    const char* base = std::getenv("TMPDIR");
    auto* d = new std::string(std::string(base && *base ? base : "/tmp") + "/uwx_fuzz_XXXXXX");
    if (!mkdtemp(d->data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(temp_dir(), ec);
    });
    return d;
  }();
  return *dir;
}

}  // namespace uwx::fuzz
