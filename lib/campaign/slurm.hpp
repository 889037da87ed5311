#pragma once
// The Slurm back end: one job array per submission (a task per unfinished run), each task a
// segment of its run's restart chain (`uwx-campaign task`), warned by SIGUSR1 before its time
// limit and requeued until the run is finished; the queue's view of the tasks; cancelling.
//   DIR/slurm/array.sbatch    the job script
//   DIR/slurm/jobs.txt        the array job ids submitted, one a line
//   DIR/slurm/task_<N>.out    each task's output (appended across its requeues)
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "campaign/expand.hpp"

namespace uwx::campaign {

/// The job script for the runs `indices` (the array's task ids are the run indices).
std::string sbatch_script(const std::filesystem::path& dir, const CampaignConfig& c,
                          const std::vector<std::size_t>& indices, const std::string& uwx_campaign,
                          const std::string& uwx);

/// Write the script and submit it (sbatch --parsable); returns the array job id.
std::string submit(const std::filesystem::path& dir, const std::string& script);

/// The array job ids submitted for the campaign in `dir`, oldest first.
std::vector<std::string> submitted_jobs(const std::filesystem::path& dir);

/// The queue's state of each run index with a task in the queue ("PENDING", "RUNNING", ...,
/// with squeue's reason), from squeue; empty if Slurm cannot be asked (then `note` says why).
std::map<std::size_t, std::string> queue_states(const std::vector<std::string>& jobs,
                                                std::string& note);

/// scancel every job of the campaign; returns scancel's message if it failed, else "".
std::string cancel(const std::vector<std::string>& jobs);

}  // namespace uwx::campaign
