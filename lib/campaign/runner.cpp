#include "campaign/runner.hpp"

#include <fcntl.h>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <map>
#include <thread>

#include "campaign/process.hpp"

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

// What the runner's handlers saw: the stop asked for (SIGINT/SIGTERM locally; SIGUSR1 or
// SIGTERM in a Slurm task) and the process group to pass it on to.
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_usr1 = 0;
volatile pid_t g_child = 0;

void on_local_stop(int sig) {
  g_signal = sig;
}

/// In a Slurm task: pass the batch system's signal on to the run at once.
void on_task_signal(int sig) {
  g_signal = sig;
  if (sig == SIGUSR1) g_usr1 = 1;
  if (g_child > 0) ::kill(-g_child, sig);
}

void install(void (*handler)(int), std::initializer_list<int> signals) {
  struct sigaction sa {};
  sa.sa_handler = handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (const int s : signals) sigaction(s, &sa, nullptr);
}

std::string clock_now() {
  return fmt::format(
      "{:%H:%M:%S}",
      fmt::localtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

std::string ended_as(const RunState& s) {
  switch (s.status) {
    case RunStatus::finished:
      return fmt::format("finished: {} steps to t = {:.6g} s, {:.1f} s of wall time", s.steps, s.t,
                         s.wall_seconds);
    case RunStatus::failed:
      return "failed: " + s.last_error;
    case RunStatus::interrupted:
      return s.checkpoint.empty() ? std::string("stopped, no checkpoint yet")
                                  : "stopped at " + fs::path(s.checkpoint).filename().string();
    default:
      return to_string(s.status);
  }
}

}  // namespace

std::optional<Segment> next_segment(const CampaignConfig& c, Launcher launcher,
                                    const std::string& uwx, const RunState& s, bool retry_failed) {
  if (s.status == RunStatus::finished || s.status == RunStatus::running) return std::nullopt;
  if (s.status == RunStatus::failed && !retry_failed) return std::nullopt;
  Segment seg;
  const std::string ranks = std::to_string(c.ranks);
  if (launcher == Launcher::mpirun) {
    seg.argv = {"mpirun", "-np", ranks};
    seg.argv.insert(seg.argv.end(), c.local.mpirun_args.begin(), c.local.mpirun_args.end());
  } else if (launcher == Launcher::srun) {
    seg.argv = {"srun", "-n", ranks, "--kill-on-bad-exit=1"};
  }
  seg.argv.insert(seg.argv.end(), {uwx, "case.yaml", "-o", "."});
  if (s.status == RunStatus::interrupted && !s.checkpoint.empty()) {
    seg.from = fs::path(s.checkpoint).filename().string();
    seg.argv.insert(seg.argv.end(), {"--restart", seg.from});
  } else {
    seg.from = "fresh";  // replaces what an earlier attempt left
    seg.argv.push_back("--overwrite");
  }
  return seg;
}

pid_t start_segment(const fs::path& run_dir, const Segment& seg, bool hold_stop_signals) {
  const fs::path log = run_dir / "uwx.log";
  sigset_t stop, old;
  sigemptyset(&stop);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGUSR1);
  // Held from before the fork: a signal to the new group waits for uwx's handlers.
  if (hold_stop_signals) sigprocmask(SIG_BLOCK, &stop, &old);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    if (::chdir(run_dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open("uwx.log", O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::close(fd);
    std::vector<char*> args;
    for (const auto& a : seg.argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  if (hold_stop_signals) sigprocmask(SIG_SETMASK, &old, nullptr);
  if (pid < 0)
    throw std::runtime_error("cannot start " + seg.argv.front() + " for " + run_dir.string());
  ::setpgid(pid, pid);  // also from here: the group exists before any signal is passed on
  log_attempt_start(run_dir, pid, seg.from);
  std::string command;
  for (const auto& a : seg.argv) command += (command.empty() ? "" : " ") + a;
  std::ofstream(log, std::ios::app) << "uwx-campaign: " << clock_now() << " " << command << "\n";
  return pid;
}

int end_segment(const fs::path& run_dir, int wait_status) {
  const int code = exit_code_of(wait_status);
  log_attempt_exit(run_dir, code);
  return code;
}

int run_local(const fs::path& dir, const CampaignConfig& c, const std::vector<Run>& runs,
              const LocalOptions& opt, std::ostream& log) {
  g_signal = 0;
  install(on_local_stop, {SIGINT, SIGTERM});
  std::deque<std::size_t> queue;
  std::size_t finished = 0, failed = 0;
  for (std::size_t k = 0; k < runs.size(); ++k) {  // positions in `runs`
    const Run& r = runs[k];
    const RunState s = read_run_state(dir / r.id);
    if (s.status == RunStatus::finished) {
      ++finished;
    } else if (s.status == RunStatus::running) {
      log << fmt::format("{} is running already (another runner): left to it\n", r.id);
    } else if (s.status == RunStatus::failed && !opt.retry_failed) {
      ++failed;
      log << fmt::format("{} failed before ({}): left; --retry-failed runs it again\n", r.id,
                         s.last_error);
    } else {
      queue.push_back(k);
    }
  }
  log << fmt::format(
      "uwx-campaign: {} runs: {} finished, {} to run, {} at a time ({} rank{} each)\n", runs.size(),
      finished, queue.size(), opt.parallel, c.ranks, c.ranks > 1 ? "s" : "");
  std::map<pid_t, std::size_t> running;
  std::map<std::size_t, std::chrono::steady_clock::time_point> started;
  bool stopping = false;
  while (!running.empty() || (!queue.empty() && !stopping)) {
    while (!stopping && !queue.empty() && static_cast<int>(running.size()) < opt.parallel) {
      const std::size_t k = queue.front();
      const Run& r = runs[k];
      queue.pop_front();
      const RunState s = read_run_state(dir / r.id);
      const auto seg = next_segment(c, c.local.launcher, opt.uwx, s, opt.retry_failed);
      if (!seg) continue;
      const pid_t pid = start_segment(dir / r.id, *seg, c.local.launcher == Launcher::direct);
      running[pid] = k;
      started[k] = std::chrono::steady_clock::now();
      log << fmt::format("[{}] {} started ({}) {}: {} running, {} waiting\n", clock_now(), r.id,
                         seg->from == "fresh" ? "afresh" : "from " + seg->from, r.label(),
                         running.size(), queue.size());
      log.flush();
    }
    if (g_signal && !stopping) {
      stopping = true;
      log << fmt::format("[{}] signal {}: asking {} running run{} to checkpoint and stop\n",
                         clock_now(), static_cast<int>(g_signal), running.size(),
                         running.size() == 1 ? "" : "s");
      for (const auto& [pid, index] : running) ::kill(-pid, SIGUSR1);
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t k = it->second;
    const Run& r = runs[k];
    running.erase(it);
    end_segment(dir / r.id, status);
    const RunState s = read_run_state(dir / r.id);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started[k]).count();
    log << fmt::format("[{}] {} {} ({:.0f} s)\n", clock_now(), r.id, ended_as(s), secs);
    log.flush();
    if (s.status == RunStatus::finished) ++finished;
    if (s.status == RunStatus::failed) ++failed;
  }
  install(SIG_DFL, {SIGINT, SIGTERM});
  if (stopping) {
    log << "uwx-campaign: stopped; the same command continues the unfinished runs from their "
           "checkpoints\n";
    return 130;
  }
  log << fmt::format("uwx-campaign: {} of {} runs finished, {} failed\n", finished, runs.size(),
                     failed);
  return failed ? 1 : 0;
}

int run_slurm_task(const fs::path& dir, std::size_t index, const std::string& uwx,
                   std::ostream& log) {
  g_signal = 0;
  g_usr1 = 0;
  g_child = 0;
  install(on_task_signal, {SIGUSR1, SIGTERM});
  const CampaignConfig c = read_campaign_folder(dir);
  const std::vector<Run> runs = expand_runs(c);
  if (index >= runs.size())
    throw std::runtime_error(fmt::format("task {}: the campaign has {} runs", index, runs.size()));
  const Run& r = runs[index];
  const fs::path run_dir = dir / r.id;
  const RunState before = read_run_state(run_dir);
  const auto seg = next_segment(c, c.slurm.launcher, uwx, before, true);
  if (!seg) {
    log << fmt::format("{}: {}: nothing to do\n", r.id, to_string(before.status));
    return 0;
  }
  const char* restarts_env = std::getenv("SLURM_RESTART_COUNT");
  const long restarts = restarts_env ? std::atol(restarts_env) : 0;
  log << fmt::format("[{}] {} segment {} ({}) {}\n", clock_now(), r.id, restarts + 1,
                     seg->from == "fresh" ? "afresh" : "from " + seg->from, r.label());
  log.flush();
  const pid_t pid = start_segment(run_dir, *seg, c.slurm.launcher == Launcher::direct);
  g_child = pid;
  if (g_signal) ::kill(-pid, g_signal);  // came while it started
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  g_child = 0;
  const int code = end_segment(run_dir, status);
  const RunState s = read_run_state(run_dir);
  log << fmt::format("[{}] {} {} (exit {})\n", clock_now(), r.id, ended_as(s), code);
  if (s.status == RunStatus::interrupted && g_usr1) {
    if (restarts >= c.slurm.max_restarts) {
      log << fmt::format(
          "{}: {} segments, slurm.max_restarts: not requeued; submit again to go on\n", r.id,
          restarts + 1);
      return 1;
    }
    const char* array = std::getenv("SLURM_ARRAY_JOB_ID");
    const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* job = std::getenv("SLURM_JOB_ID");
    const std::string id = array && task ? std::string(array) + "_" + task : job ? job : "";
    if (id.empty()) {
      log << "not in a Slurm job (no SLURM_JOB_ID): not requeued\n";
      return 1;
    }
    log << fmt::format("[{}] {}: scontrol requeue {}\n", clock_now(), r.id, id);
    log.flush();
    const CommandResult q = run_command({"scontrol", "requeue", id});
    // The requeue stops every process of the job, scontrol among them: ended by that stop's
    // signal, it had been heard (the controller stops a job only once it took the request).
    if (q.code == 128 + SIGTERM || q.code == 128 + SIGKILL) {
      log << "scontrol was stopped by the requeue it asked for\n";
      return 0;
    }
    if (q.code != 0) {
      log << "scontrol requeue " << id << " failed: " << q.output << "\n";
      return 1;
    }
    return 0;
  }
  return s.status == RunStatus::finished ? 0 : (code ? code : 1);
}

}  // namespace uwx::campaign
