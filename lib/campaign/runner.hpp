#pragma once
// Running a campaign's runs: one invocation of uwx in a run's folder (a segment of its restart
// chain: afresh, or --restart from its checkpoint), N runs at a time on this machine, and one
// Slurm array task (a segment, then `scontrol requeue` if the run stopped at the job's limit).
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "campaign/expand.hpp"
#include "campaign/run_state.hpp"

namespace uwx::campaign {

struct Segment {
  std::vector<std::string> argv;
  std::string from;  ///< "fresh", or the checkpoint's file name
};

/// The next invocation of a run in its folder (the working directory), or nullopt when it has
/// finished (or failed, unless `retry_failed`) or is running.
std::optional<Segment> next_segment(const CampaignConfig& c, Launcher launcher,
                                    const std::string& uwx, const RunState& s, bool retry_failed);

/// Start `seg` in `run_dir` as a process group of its own (a Ctrl-C at the terminal reaches the
/// runner, which asks the runs to checkpoint), output appended to run_dir/uwx.log, the attempt
/// logged. With `hold_stop_signals` SIGTERM and SIGUSR1 stay blocked across the exec (uwx
/// unblocks them once its handlers are in place, so that none is lost at its start).
pid_t start_segment(const std::filesystem::path& run_dir, const Segment& seg,
                    bool hold_stop_signals);

/// Record the end of a segment from waitpid's status; returns its exit code (128 + signal).
int end_segment(const std::filesystem::path& run_dir, int wait_status);

struct LocalOptions {
  int parallel = 1;
  std::string uwx;  ///< the uwx executable
  bool retry_failed = false;
};

/// Run every unfinished run of `runs` (all or some of the campaign's), `parallel` at a time,
/// resuming interrupted ones; SIGINT or SIGTERM asks the running ones to checkpoint and stop (then
/// returns 130). Returns 0 when every run finished, 1 if any failed.
int run_local(const std::filesystem::path& dir, const CampaignConfig& c,
              const std::vector<Run>& runs, const LocalOptions& opt, std::ostream& log);

/// One Slurm array task: a segment of run `index`; if it stopped because the job's SIGUSR1
/// came (the time limit is near) and the chain has segments left, requeue this task. Returns
/// the exit code for the job.
int run_slurm_task(const std::filesystem::path& dir, std::size_t index, const std::string& uwx,
                   std::ostream& log);

}  // namespace uwx::campaign
