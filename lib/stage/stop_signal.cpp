#include "stage/stop_signal.hpp"

#include <signal.h>

#include <csignal>

namespace uwx {
namespace {

volatile std::sig_atomic_t g_stop = 0;
int g_depth = 0;  // StopSignals alive (one thread sets them up)
struct sigaction g_old_term, g_old_usr1, g_old_xfsz;

void on_stop_signal(int /*sig*/) {
  g_stop = 1;
}

}  // namespace

StopSignals::StopSignals() {
  if (g_depth++ > 0) return;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGTERM, &sa, &g_old_term);
  sigaction(SIGUSR1, &sa, &g_old_usr1);
  // A write past the file size limit (`ulimit -f`) raises SIGXFSZ, which would end the process
  // without a word (and, on several ranks, leave the others waiting); ignored, the write fails
  // with EFBIG and the writer names the file and the cause (docs/reliability.md "A full disk").
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGXFSZ, &ignore, &g_old_xfsz);
  // A launcher may hold them blocked across the exec so that none is lost before this point
  // (uwx-campaign does): a pending one is delivered now, to the handler.
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGUSR1);
  pthread_sigmask(SIG_UNBLOCK, &stop, nullptr);
}

StopSignals::~StopSignals() {
  if (--g_depth > 0) return;
  sigaction(SIGTERM, &g_old_term, nullptr);
  sigaction(SIGUSR1, &g_old_usr1, nullptr);
  sigaction(SIGXFSZ, &g_old_xfsz, nullptr);
  g_stop = 0;
}

bool stop_requested() {
  return g_stop != 0;
}

void request_stop() {
  g_stop = 1;
}

}  // namespace uwx
