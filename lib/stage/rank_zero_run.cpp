#include "stage/rank_zero_run.hpp"

#include <chrono>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "io/config_error.hpp"
#include "stage/stage_common.hpp"

namespace uwx {

namespace {

enum class Failure : int { none = 0, config = 1, state = 2, other = 3 };

void broadcast_string(std::string& s, MPI_Comm comm) {
  unsigned long long n = s.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, comm);
  s.resize(n);
  if (n > 0) MPI_Bcast(s.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
}

/// The fields of rank 0's summary that the run after it and the closing lines read.
void broadcast_summary(RunSummary& s, MPI_Comm comm) {
  static_assert(std::is_trivially_copyable_v<bubble::BubbleSizing>);
  struct Fixed {
    std::uint64_t particles;
    long steps;
    double t_end;
    int stopped_by_signal;
    int has_transition;
    bubble::BubbleSizing transition;
  } f{};
  f.particles = s.particles;
  f.steps = s.steps;
  f.t_end = s.t_end;
  f.stopped_by_signal = s.stopped_by_signal ? 1 : 0;
  f.has_transition = s.transition ? 1 : 0;
  if (s.transition) f.transition = *s.transition;
  MPI_Bcast(&f, static_cast<int>(sizeof f), MPI_BYTE, 0, comm);
  broadcast_string(s.xmf_path, comm);
  broadcast_string(s.checkpoint, comm);
  s.particles = f.particles;
  s.steps = f.steps;
  s.t_end = f.t_end;
  s.stopped_by_signal = f.stopped_by_signal != 0;
  if (f.has_transition)
    s.transition = f.transition;
  else
    s.transition.reset();
}

}  // namespace

void wait_for_all_ranks(MPI_Comm comm) {
  MPI_Request req;
  MPI_Ibarrier(comm, &req);
  int done = 0;
  for (auto pause = std::chrono::microseconds(50);;) {
    MPI_Test(&req, &done, MPI_STATUS_IGNORE);
    if (done) return;
    std::this_thread::sleep_for(pause);
    pause = std::min(pause * 2, std::chrono::microseconds(2000));
  }
}

RunSummary run_on_rank_zero(MPI_Comm comm, const std::function<RunSummary(MPI_Comm)>& body) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  if (size == 1) return body(comm);
  MPI_Comm solo = MPI_COMM_NULL;
  MPI_Comm_split(comm, rank == 0 ? 0 : MPI_UNDEFINED, 0, &solo);
  RunSummary s;
  Failure failure = Failure::none;
  std::string message;
  std::exception_ptr error;
  if (rank == 0) {
    try {
      s = body(solo);
    } catch (const StateError& e) {
      failure = Failure::state, message = e.what(), error = std::current_exception();
    } catch (const ConfigError& e) {
      failure = Failure::config, message = e.what(), error = std::current_exception();
    } catch (const std::exception& e) {
      failure = Failure::other, message = e.what(), error = std::current_exception();
    }
    MPI_Comm_free(&solo);
  }
  wait_for_all_ranks(comm);
  int code = static_cast<int>(failure);
  MPI_Bcast(&code, 1, MPI_INT, 0, comm);
  if (code != 0) {
    broadcast_string(message, comm);
    if (rank == 0) std::rethrow_exception(error);
    if (code == static_cast<int>(Failure::state)) throw StateError(message);
    if (code == static_cast<int>(Failure::config)) throw ConfigError(message);
    throw std::runtime_error(message);
  }
  broadcast_summary(s, comm);
  return s;
}

}  // namespace uwx
