#pragma once
// Threads inside a rank (docs/performance.md "Threads"): the pair loops share a rank's particles
// among OpenMP threads, each particle's sums computed by one thread exactly as on one, so that
// the results are bitwise those of any thread count. The count is OMP_NUM_THREADS where it is
// set, else 1: a rank per core is the default, and OpenMP's own default (a thread per core of
// the machine) would oversubscribe the cores under mpirun.
#include <omp.h>

#include <cstdlib>

namespace uwx {

namespace detail {
inline int& pair_loop_thread_count() {
  static int threads = std::getenv("OMP_NUM_THREADS") ? omp_get_max_threads() : 1;
  return threads;
}
}  // namespace detail

/// The threads a pair loop runs on: OMP_NUM_THREADS (omp_get_max_threads()) if set, else 1.
inline int pair_loop_threads() {
  return detail::pair_loop_thread_count();
}

/// Another count from now on (tests and benchmarks compare thread counts in one process).
inline void set_pair_loop_threads(int threads) {
  detail::pair_loop_thread_count() = threads < 1 ? 1 : threads;
}

/// The calling thread's index in the pair loop, 0 .. pair_loop_threads() - 1.
inline int thread_index() {
  return omp_get_thread_num();
}

}  // namespace uwx
