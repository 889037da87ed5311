#pragma once
// Where one run of a campaign stands, read from its folder alone: uwx's provenance.txt (a block
// per invocation, with `status:` when it ended by itself), the checkpoints, and the runner's
// attempts.log (a `start` line before each invocation, an `exit` line after it), so that a run
// killed without a word (a node lost, a hard time limit) still reads as interrupted.
#include <filesystem>
#include <string>
#include <vector>

namespace uwx::campaign {

enum class RunStatus {
  pending,      ///< never started
  running,      ///< an invocation without an end whose process is alive on this host
  interrupted,  ///< stopped by a signal, or killed: continues from `checkpoint` (or afresh)
  finished,
  failed,  ///< the last invocation exited non-zero: `last_error` says why
};

const char* to_string(RunStatus s);

struct RunState {
  RunStatus status = RunStatus::pending;
  std::string checkpoint;  ///< the file to continue from; empty: start again
  std::string last_error;  ///< the last error line of uwx.log (failed)
  int exit_code = 0;       ///< of the last invocation that ended
  long invocations = 0;    ///< provenance blocks: the segments of its restart chain
  long steps = 0;
  double t = 0;             ///< simulated time reached [s] (of the last block with an end)
  double wall_seconds = 0;  ///< summed over the invocations that ended
  double particle_steps_per_second = 0;  ///< of the last that ended
  std::string version, commit;           ///< of the last invocation
  std::vector<std::string> versions;     ///< every "version commit" that wrote into the folder
};

RunState read_run_state(const std::filesystem::path& run_dir);

/// The newest complete checkpoint_*.h5 in `dir` (by modification time), or "".
std::string newest_checkpoint(const std::filesystem::path& dir);

/// attempts.log lines: "<UTC> start pid=P host=H from=FILE|fresh" and "<UTC> exit CODE".
void log_attempt_start(const std::filesystem::path& run_dir, long pid, const std::string& from);
void log_attempt_exit(const std::filesystem::path& run_dir, int code);

/// This machine's host name.
std::string host_name();

}  // namespace uwx::campaign
