#include "campaign/slurm.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "campaign/process.hpp"

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

/// "0-3,5,7-8" from sorted indices.
std::string array_spec(const std::vector<std::size_t>& idx) {
  std::string out;
  for (std::size_t k = 0; k < idx.size();) {
    std::size_t j = k;
    while (j + 1 < idx.size() && idx[j + 1] == idx[j] + 1) ++j;
    if (!out.empty()) out.push_back(',');
    out.append(j > k ? fmt::format("{}-{}", idx[k], idx[j]) : std::to_string(idx[k]));
    k = j + 1;
  }
  return out;
}

}  // namespace

std::string sbatch_script(const fs::path& dir, const CampaignConfig& c,
                          const std::vector<std::size_t>& indices, const std::string& uwx_campaign,
                          const std::string& uwx) {
  const SlurmSettings& s = c.slurm;
  std::string array = array_spec(indices);
  if (s.max_parallel > 0) array.append(fmt::format("%{}", s.max_parallel));
  std::string opts = fmt::format(
      "#SBATCH --job-name=uwx-{}\n#SBATCH --array={}\n#SBATCH --ntasks={}\n#SBATCH --time={}\n"
      "#SBATCH --signal=B:USR1@{}\n#SBATCH --requeue\n#SBATCH --open-mode=append\n"
      "#SBATCH --output={}\n",
      c.name, array, c.ranks, s.time, s.signal_seconds, (dir / "slurm" / "task_%a.out").string());
  if (!s.partition.empty()) opts += "#SBATCH --partition=" + s.partition + "\n";
  if (!s.account.empty()) opts += "#SBATCH --account=" + s.account + "\n";
  for (const std::string& line : s.sbatch_lines) opts += "#SBATCH " + line + "\n";
  return fmt::format(
      "#!/bin/bash\n"
      "# The campaign {name}: one array task per unfinished run (the task id is the run's index,\n"
      "# {dir}/run_<index>). Written by uwx-campaign; submitted with sbatch.\n"
      "{opts}"
      "# SIGUSR1 comes to this shell {sig} s before the time limit: pass it on to the task, which\n"
      "# asks uwx to checkpoint and stop and then requeues this task to go on from the "
      "checkpoint.\n"
      "trap 'kill -USR1 \"$task\" 2>/dev/null' USR1\n"
      "trap 'kill -TERM \"$task\" 2>/dev/null' TERM\n"
      "{uwxc} task {qdir} \"$SLURM_ARRAY_TASK_ID\" --uwx {quwx} &\n"
      "task=$!\n"
      "while :; do\n"
      "  wait \"$task\"\n"
      "  rc=$?\n"
      "  kill -0 \"$task\" 2>/dev/null || break  # else wait was cut short by a trapped signal\n"
      "done\n"
      "exit $rc\n",
      fmt::arg("name", c.name), fmt::arg("dir", dir.string()), fmt::arg("opts", opts),
      fmt::arg("sig", s.signal_seconds), fmt::arg("uwxc", quoted(uwx_campaign)),
      fmt::arg("qdir", quoted(dir.string())), fmt::arg("quwx", quoted(uwx)));
}

std::string submit(const fs::path& dir, const std::string& script) {
  fs::create_directories(dir / "slurm");
  const fs::path file = dir / "slurm" / "array.sbatch";
  {
    std::ofstream out(file, std::ios::trunc);
    out << script;
    if (!out.flush()) throw std::runtime_error(file.string() + ": cannot write");
  }
  if (!on_path("sbatch"))
    throw std::runtime_error(
        "sbatch is not on PATH (is this a Slurm login node? `module load "
        "slurm` on some clusters); the job script is " +
        file.string());
  const CommandResult r = run_command({"sbatch", "--parsable", file.string()});
  std::string id = r.output;
  while (!id.empty() && (id.back() == '\n' || id.back() == '\r')) id.pop_back();
  id = id.substr(0, id.find(';'));  // "123;cluster"
  if (r.code != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch " + file.string() + " failed (exit " + std::to_string(r.code) +
                             "): " + r.output);
  std::ofstream(dir / "slurm" / "jobs.txt", std::ios::app) << id << "\n";
  return id;
}

std::vector<std::string> submitted_jobs(const fs::path& dir) {
  std::vector<std::string> jobs;
  std::ifstream in(dir / "slurm" / "jobs.txt");
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) jobs.push_back(line);
  return jobs;
}

std::map<std::size_t, std::string> queue_states(const std::vector<std::string>& jobs,
                                                std::string& note) {
  std::map<std::size_t, std::string> states;
  if (jobs.empty()) return states;
  if (!on_path("squeue")) {
    note = "squeue is not on PATH: the queue was not asked";
    return states;
  }
  std::string list;
  for (const auto& j : jobs) list += (list.empty() ? "" : ",") + j;
  const CommandResult r = run_command({"squeue", "-h", "-r", "-j", list, "-o", "%i|%T|%r"});
  if (r.code != 0) {
    // Jobs that left the queue long ago are unknown to it: not an error.
    if (r.output.find("Invalid job id") == std::string::npos)
      note = "squeue failed (exit " + std::to_string(r.code) + "): " + r.output;
    return states;
  }
  std::istringstream in(r.output);
  for (std::string line; std::getline(in, line);) {
    const auto bar1 = line.find('|'), bar2 = line.rfind('|');
    const auto us = line.find('_');
    if (bar1 == std::string::npos || us == std::string::npos || us > bar1) continue;
    const std::string task = line.substr(us + 1, bar1 - us - 1);
    if (task.empty() || task.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string state = line.substr(bar1 + 1, bar2 - bar1 - 1);
    const std::string reason = line.substr(bar2 + 1);
    if (state == "PENDING" && !reason.empty() && reason != "None") state += " (" + reason + ")";
    states[std::stoul(task)] = state;
  }
  return states;
}

std::string cancel(const std::vector<std::string>& jobs) {
  if (jobs.empty()) return "";
  std::vector<std::string> argv{"scancel"};
  argv.insert(argv.end(), jobs.begin(), jobs.end());
  const CommandResult r = run_command(argv);
  return r.code == 0 ? "" : "scancel failed (exit " + std::to_string(r.code) + "): " + r.output;
}

}  // namespace uwx::campaign
