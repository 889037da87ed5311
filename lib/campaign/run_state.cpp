#include "campaign/run_state.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace uwx::campaign {

namespace {

/// provenance.txt's blocks (separated by blank lines), each as key → value.
std::vector<std::map<std::string, std::string>> provenance_blocks(const fs::path& file) {
  std::vector<std::map<std::string, std::string>> blocks;
  std::ifstream in(file);
  std::map<std::string, std::string> cur;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (!cur.empty()) blocks.push_back(std::move(cur));
      cur.clear();
      continue;
    }
    const auto colon = line.find(": ");
    if (colon != std::string::npos) cur[line.substr(0, colon)] = line.substr(colon + 2);
  }
  if (!cur.empty()) blocks.push_back(std::move(cur));
  return blocks;
}

double number(const std::map<std::string, std::string>& b, const std::string& key) {
  const auto it = b.find(key);
  if (it == b.end()) return 0;
  try {
    return std::stod(it->second);
  } catch (...) {
    return 0;
  }
}

/// Whether the invocation `pid` started on `host` still runs: alive here and working in the run's
/// folder (a process that merely reuses the number, after a reboot, is not it).
bool alive_here(long pid, const std::string& host, const fs::path& run_dir) {
  if (pid <= 0 || host != host_name() || ::kill(static_cast<pid_t>(pid), 0) != 0) return false;
  std::error_code ec;
  const fs::path cwd = fs::read_symlink("/proc/" + std::to_string(pid) + "/cwd", ec);
  return !ec && fs::equivalent(cwd, run_dir, ec);
}

std::string utc_now() {
  return fmt::format(
      "{:%Y-%m-%dT%H:%M:%SZ}",
      fmt::gmtime(std::chrono::system_clock::to_time_t(std::chrono::system_clock::now())));
}

/// The last line of uwx.log that reports an error.
std::string last_error_line(const fs::path& log) {
  std::ifstream in(log);
  std::string last;
  for (std::string line; std::getline(in, line);)
    if (line.find("error") != std::string::npos) last = line;
  return last;
}

}  // namespace

const char* to_string(RunStatus s) {
  switch (s) {
    case RunStatus::pending:
      return "pending";
    case RunStatus::running:
      return "running";
    case RunStatus::interrupted:
      return "interrupted";
    case RunStatus::finished:
      return "finished";
    case RunStatus::failed:
      return "failed";
  }
  return "?";
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string newest_checkpoint(const fs::path& dir) {
  std::error_code ec;
  fs::path best;
  fs::file_time_type best_time{};
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("checkpoint_", 0) != 0 || e.path().extension() != ".h5") continue;
    const auto t = fs::last_write_time(e.path(), ec);
    if (best.empty() || t > best_time || (t == best_time && e.path() > best)) {
      best = e.path();
      best_time = t;
    }
  }
  return best.string();
}

void log_attempt_start(const fs::path& run_dir, long pid, const std::string& from) {
  std::ofstream(run_dir / "attempts.log", std::ios::app)
      << utc_now() << " start pid=" << pid << " host=" << host_name() << " from=" << from << "\n";
}

void log_attempt_exit(const fs::path& run_dir, int code) {
  std::ofstream(run_dir / "attempts.log", std::ios::app) << utc_now() << " exit " << code << "\n";
}

RunState read_run_state(const fs::path& run_dir) {
  RunState s;
  // The runner's record: was the last invocation seen to end, and how?
  long pid = 0;
  std::string host;
  bool started = false, ended = false;
  {
    std::ifstream in(run_dir / "attempts.log");
    for (std::string line; std::getline(in, line);) {
      std::istringstream ls(line);
      std::string when, what;
      ls >> when >> what;
      if (what == "start") {
        started = true;
        ended = false;
        for (std::string f; ls >> f;) {
          if (f.rfind("pid=", 0) == 0) pid = std::atol(f.c_str() + 4);
          if (f.rfind("host=", 0) == 0) host = f.substr(5);
        }
      } else if (what == "exit") {
        ended = true;
        ls >> s.exit_code;
      }
    }
  }
  const auto blocks = provenance_blocks(run_dir / "provenance.txt");
  s.invocations = static_cast<long>(blocks.size());
  for (const auto& b : blocks) {
    const std::string v = (b.count("version") ? b.at("version") : "?") + " " +
                          (b.count("commit") ? b.at("commit") : "?");
    if (std::find(s.versions.begin(), s.versions.end(), v) == s.versions.end())
      s.versions.push_back(v);
    if (b.count("end")) {
      s.wall_seconds += number(b, "wall_seconds");
      s.particle_steps_per_second = number(b, "particle_steps_per_second");
      s.steps = static_cast<long>(number(b, "steps"));
      s.t = number(b, "t_end");
    }
  }
  if (!blocks.empty()) {
    s.version = blocks.back().count("version") ? blocks.back().at("version") : "";
    s.commit = blocks.back().count("commit") ? blocks.back().at("commit") : "";
  }
  if (!started && blocks.empty()) return s;  // pending
  if (started && !ended && alive_here(pid, host, run_dir)) {
    s.status = RunStatus::running;
    return s;
  }
  const std::string status =
      !blocks.empty() && blocks.back().count("status") ? blocks.back().at("status") : "";
  if (status == "finished") {
    s.status = RunStatus::finished;
    return s;
  }
  if (ended && s.exit_code != 0) {
    s.status = RunStatus::failed;
    s.last_error = last_error_line(run_dir / "uwx.log");
    if (s.last_error.empty()) s.last_error = "exit code " + std::to_string(s.exit_code);
    return s;
  }
  s.status = RunStatus::interrupted;
  std::error_code ec;
  // The runner starts uwx in the run's folder: the path it records is relative to it.
  const fs::path named = blocks.empty() || !blocks.back().count("checkpoint")
                             ? fs::path()
                             : run_dir / blocks.back().at("checkpoint");
  if (status == "stopped by signal" && !named.empty() && fs::exists(named, ec))
    s.checkpoint = named.string();
  else
    s.checkpoint = newest_checkpoint(run_dir);
  return s;
}

}  // namespace uwx::campaign
