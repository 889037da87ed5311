// uwx-campaign: sweeps of a base case over parameters, run here or on Slurm, and their results
// in one table (docs/campaigns.md).
//   uwx-campaign CAMPAIGN.yaml [-o DIR] --dry-run | --local N | --slurm   (also `uwx campaign`)
//   uwx-campaign status DIR | cancel DIR | collect DIR | task DIR INDEX
// Exit codes: 0 done, 1 a run failed (or a command it needs did), 2 bad input (nothing written),
// 130 stopped by a signal (the runs checkpointed).
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "campaign/campaign_config.hpp"
#include "campaign/collect.hpp"
#include "campaign/expand.hpp"
#include "campaign/process.hpp"
#include "campaign/run_state.hpp"
#include "campaign/runner.hpp"
#include "campaign/slurm.hpp"
#include "cli.hpp"
#include "io/config_error.hpp"

namespace fs = std::filesystem;
using namespace uwx;
using namespace uwx::campaign;

namespace {

const char* kSynopsis =
    "usage: uwx-campaign CAMPAIGN.yaml [-o DIR] (--dry-run | --local N | --slurm) "
    "[--retry-failed]\n"
    "                    [--uwx PATH] [--partition P] [--account A] [--time LIMIT]\n"
    "       uwx-campaign status DIR\n"
    "       uwx-campaign cancel DIR\n"
    "       uwx-campaign collect DIR [--mixed-versions] [--no-plots]\n"
    "       uwx-campaign task DIR INDEX [--uwx PATH]   (what the Slurm job script runs)";

struct Args {
  std::string command;  ///< "", "status", "cancel", "collect", "task"
  std::string campaign_file, out_dir, dir, uwx, partition, account, time;
  long local = 0, index = -1;
  bool dry_run = false, slurm = false, retry_failed = false, mixed_versions = false,
       no_plots = false;
  std::string print_and_exit;
};

/// The uwx beside this executable (the build's app/ folder, or the installed bin/).
std::string default_uwx() {
  const fs::path self = this_executable();
  return self.empty() ? std::string("uwx") : (self.parent_path() / "uwx").string();
}

Args parse_args(int argc, char** argv) {
  Args a;
  cli::CommandLine cl("uwx-campaign", kSynopsis);
  CLI::App& app = cl.app();
  std::vector<std::string> files;
  app.add_option("CAMPAIGN.yaml", files, "the campaign file")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("-o,--output", a.out_dir,
                 "the campaign folder (default: out/campaigns/<campaign>)")
      ->type_name("DIR");
  app.add_flag("--dry-run", a.dry_run,
               "list the runs, their values and particle counts (with --slurm: the job script); "
               "write nothing");
  app.add_option("--local", a.local, "run the campaign here, N runs at a time")
      ->type_name("N")
      ->check(CLI::Range(1L, 4096L));
  app.add_flag("--slurm", a.slurm,
               "submit the unfinished runs as a Slurm job array (each task requeues itself until "
               "its run is finished)");
  app.add_flag("--retry-failed", a.retry_failed, "run failed runs again (afresh)");
  app.add_option("--uwx", a.uwx, "the uwx executable (default: the one beside uwx-campaign)")
      ->type_name("PATH");
  app.add_option("--partition", a.partition, "Slurm partition (overrides slurm.partition)");
  app.add_option("--account", a.account, "Slurm account (overrides slurm.account)");
  app.add_option("--time", a.time, "Slurm time limit of one job (overrides slurm.time)")
      ->type_name("LIMIT");
  CLI::App* status =
      app.add_subcommand("status", "every run's state, from its folder and the queue");
  CLI::App* cancel = app.add_subcommand("cancel", "cancel the campaign's Slurm jobs");
  CLI::App* collect = app.add_subcommand(
      "collect", "one table of the runs' parameters and results (DIR/campaign.csv) and its plots");
  CLI::App* task = app.add_subcommand("task", "run one segment of run INDEX (the job script's)");
  for (CLI::App* sub : {status, cancel, collect, task}) {
    sub->add_option("DIR", a.dir, "the campaign folder")->required();
    sub->allow_extras();
  }
  collect->add_flag("--mixed-versions", a.mixed_versions,
                    "collect runs written by different uwx versions or commits");
  collect->add_flag("--no-plots", a.no_plots, "the table only");
  task->add_option("INDEX", a.index, "the run's index (its array task id)")->required();
  task->add_option("--uwx", a.uwx, "the uwx executable");
  if (const std::optional<std::string> text = cl.parse(argc, argv)) {
    a.print_and_exit = *text;
    return a;
  }
  for (CLI::App* sub : {status, cancel, collect, task})
    if (sub->parsed()) {
      a.command = sub->get_name();
      for (const std::string& extra : sub->remaining())
        throw cl.usage_error("unknown option or argument " + extra);
    }
  if (a.uwx.empty()) a.uwx = default_uwx();
  if (!a.command.empty()) {
    if (!files.empty()) throw cl.usage_error("a campaign file and " + a.command + " given");
    return a;
  }
  if (files.empty()) throw cl.usage_error("no campaign file given");
  if (files.size() > 1)
    throw cl.usage_error(
        fmt::format("more than one campaign file given ({}, {})", files[0], files[1]));
  a.campaign_file = files[0];
  const int modes = (a.dry_run && !a.slurm ? 1 : 0) + (a.local > 0 ? 1 : 0) + (a.slurm ? 1 : 0);
  if (modes != 1)
    throw cl.usage_error(
        "choose one of --dry-run, --local N and --slurm (--slurm --dry-run "
        "prints the job script)");
  return a;
}

void check_uwx(const std::string& uwx) {
  if (!on_path(uwx))
    throw ConfigError("--uwx " + uwx + ": not an executable (build uwx, or name it with --uwx)");
}

std::string thousands(std::uint64_t n) {
  const std::string digits = std::to_string(n);
  std::string s;
  for (std::size_t k = 0; k < digits.size(); ++k) {
    if (k > 0 && (digits.size() - k) % 3 == 0) s.push_back(',');
    s.push_back(digits[k]);
  }
  return s;
}

int run_campaign(const Args& a) {
  CampaignConfig c = read_campaign(a.campaign_file);
  for (const auto& [flag, value, field] :
       {std::tuple{"--partition", &a.partition, &c.slurm.partition},
        std::tuple{"--account", &a.account, &c.slurm.account}}) {
    if (value->empty()) continue;
    if (!slurm_word(*value))
      throw ConfigError(std::string(flag) + " " + *value +
                        ": expected a Slurm name (letters, digits, _ - . and commas)");
    *field = *value;
  }
  if (!a.time.empty()) {
    c.slurm.time = a.time;
    c.slurm.time_seconds = slurm_time_seconds(a.time);
    if (c.slurm.time_seconds <= c.slurm.signal_seconds)
      throw ConfigError("--time " + a.time +
                        ": not a time limit longer than slurm.signal_seconds (" +
                        std::to_string(c.slurm.signal_seconds) + " s)");
  }
  const std::vector<Run> runs = expand_runs(c);
  // Every run's case is checked before anything is written or started.
  std::vector<RunCase> cases;
  for (const Run& r : runs) cases.push_back(make_run_case(c, r));
  const fs::path dir =
      fs::absolute(a.out_dir.empty() ? fs::path("out") / "campaigns" / c.name : fs::path(a.out_dir))
          .lexically_normal();
  std::cout << fmt::format("campaign {}: {} runs of {} ({}), {} rank{} each\n", c.name, runs.size(),
                           c.base, c.combine == Combine::zip ? "zip" : "product", c.ranks,
                           c.ranks > 1 ? "s" : "");
  if (a.dry_run) {
    std::uint64_t total = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      std::cout << fmt::format("  {}  {:>11} particles  {}\n", runs[k].id,
                               thousands(cases[k].particles), runs[k].label());
      total += cases[k].particles;
    }
    std::cout << fmt::format("  {} particles in all at the start; the folder would be {}\n",
                             thousands(total), dir.string());
  }
  if (a.dry_run && !a.slurm) return 0;
  check_uwx(a.uwx);
  // Runs whose tasks are in the queue (an earlier --slurm) are theirs: neither submitted again
  // nor run here.
  std::string note;
  const auto queued =
      a.dry_run ? std::map<std::size_t, std::string>() : queue_states(submitted_jobs(dir), note);
  for (const auto& [index, state] : queued)
    std::cout << fmt::format("{} is in the Slurm queue ({}): left to it\n", runs[index].id, state);
  if (a.slurm) {
    std::vector<std::size_t> todo;
    for (const Run& r : runs) {
      const RunStatus s = a.dry_run ? RunStatus::pending : read_run_state(dir / r.id).status;
      if (s != RunStatus::finished && s != RunStatus::running && !queued.count(r.index) &&
          (s != RunStatus::failed || a.retry_failed))
        todo.push_back(r.index);
    }
    const std::string uwxc = fs::absolute(this_executable()).string();
    const std::string uwx = fs::absolute(a.uwx).string();
    if (a.dry_run) {
      std::cout << "the job script (not submitted: --dry-run):\n"
                << sbatch_script(dir, c, todo, uwxc, uwx);
      return 0;
    }
    write_campaign_folder(dir, c, runs, cases);
    if (todo.empty()) {
      std::cout << "every run is finished, running or queued (or failed: --retry-failed); "
                   "nothing submitted\n";
      return 0;
    }
    const std::string id = submit(dir, sbatch_script(dir, c, todo, uwxc, uwx));
    std::cout << fmt::format(
        "submitted job array {} ({} tasks, a time limit of {} each): `uwx-campaign status {}`\n",
        id, todo.size(), c.slurm.time, dir.string());
    return 0;
  }
  write_campaign_folder(dir, c, runs, cases);
  std::cout << "folder " << dir.string() << "\n";
  LocalOptions opt;
  opt.parallel = static_cast<int>(a.local);
  opt.uwx = fs::absolute(a.uwx).string();
  opt.retry_failed = a.retry_failed;
  std::vector<Run> here;
  for (const Run& r : runs)
    if (!queued.count(r.index)) here.push_back(r);
  return run_local(dir, c, here, opt, std::cout);
}

int status(const fs::path& dir) {
  const CampaignConfig c = read_campaign_folder(dir);
  const std::vector<Run> runs = expand_runs(c);
  std::string note;
  const auto queue = queue_states(submitted_jobs(dir), note);
  std::map<std::string, int> counts;
  std::cout << fmt::format("campaign {} ({}): {} runs\n", c.name, dir.string(), runs.size());
  for (const Run& r : runs) {
    const RunState s = read_run_state(dir / r.id);
    std::string state = to_string(s.status);
    const auto q = queue.find(r.index);
    if (q != queue.end() && s.status != RunStatus::finished) state = "slurm " + q->second;
    std::string detail;
    if (s.status == RunStatus::finished)
      detail = fmt::format("t = {:.6g} s, {} steps, {:.0f} s wall, {} segment{}", s.t, s.steps,
                           s.wall_seconds, s.invocations, s.invocations == 1 ? "" : "s");
    else if (s.status == RunStatus::failed)
      detail = s.last_error;
    else if (s.status == RunStatus::interrupted)
      detail = s.checkpoint.empty()
                   ? std::string("no checkpoint: starts again")
                   : "continues from " + fs::path(s.checkpoint).filename().string();
    ++counts[to_string(s.status)];
    std::cout << fmt::format("  {}  {:<24} {}  {}\n", r.id, state, r.label(), detail);
  }
  std::string summary;
  for (const auto& [k, n] : counts)
    summary += fmt::format("{}{} {}", summary.empty() ? "" : ", ", n, k);
  std::cout << "  " << summary << "\n";
  if (!note.empty()) std::cout << "  (" << note << ")\n";
  return 0;
}

int cancel_jobs(const fs::path& dir) {
  (void)read_campaign_folder(dir);
  const auto jobs = submitted_jobs(dir);
  if (jobs.empty()) {
    std::cout << "no Slurm jobs were submitted for " << dir.string() << "\n";
    return 0;
  }
  const std::string err = cancel(jobs);
  if (!err.empty()) {
    std::cerr << "uwx-campaign: error: " << err << "\n";
    return 1;
  }
  std::cout << "cancelled job" << (jobs.size() > 1 ? "s " : " ")
            << std::accumulate(std::next(jobs.begin()), jobs.end(), jobs.front(),
                               [](std::string x, const std::string& y) { return x + " " + y; })
            << " (the runs checkpoint on the signal; --slurm again continues them)\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    if (!a.print_and_exit.empty()) {
      std::cout << a.print_and_exit;
      return 0;
    }
    if (a.command == "status") return status(a.dir);
    if (a.command == "cancel") return cancel_jobs(a.dir);
    if (a.command == "collect") {
      CollectOptions opt;
      opt.mixed_versions = a.mixed_versions;
      opt.plots = !a.no_plots;
      return collect(a.dir, opt, std::cout);
    }
    if (a.command == "task")
      return run_slurm_task(fs::absolute(a.dir), static_cast<std::size_t>(a.index), a.uwx,
                            std::cout);
    return run_campaign(a);
  } catch (const ConfigError& e) {
    std::cerr << "uwx-campaign: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "uwx-campaign: error: " << e.what() << "\n";
    return 1;
  }
}
