#pragma once
// SIGTERM and SIGUSR1 ask a run to write a checkpoint and stop cleanly: batch systems send one
// before a wall-time limit kills the job. The handler only sets a flag; the run loop polls it
// after every step and agrees on it across the ranks.
namespace uwx {

/// Installs the handlers of SIGTERM and SIGUSR1 (and ignores SIGXFSZ, so that a write past
/// `ulimit -f` fails and is reported) for its lifetime; restores the earlier ones and
/// clears the flag when destroyed. They nest: `uwx` holds one from its start (a signal during the
/// set-up stops the run after its first step), each run loop its own; only the outermost
/// installs, restores and clears.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

/// Whether a stop was asked for (by a signal or request_stop()) since the last StopSignals ended.
bool stop_requested();

/// Ask for a stop as the signals do: the run in progress (or the next one) checkpoints and stops
/// after its current step. Async-signal-safe.
void request_stop();

}  // namespace uwx
