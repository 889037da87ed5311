// uwx: run an underwater-explosion (or any SPH) case from a YAML file.
//   uwx CASE.yaml [-o DIR] [--set key.path=value ...] [--restart FILE] [--check] [--overwrite]
//       [--quiet]
//   uwx --help | --version | --keys
//   uwx campaign ...   (runs uwx-campaign: parameter sweeps, here or on Slurm)
// Exit codes: 0 done (or stopped by SIGTERM/SIGUSR1 after a checkpoint), 1 run-time failure,
// 2 bad input (nothing written), 3 bad state (NaN, escaped particle; output up to the last good
// step stays valid).
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <mpi.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "adapt/initial_count.hpp"
#include "campaign/process.hpp"
#include "cli.hpp"
#include "core/version.hpp"
#include "io/case_config.hpp"
#include "io/case_schema.hpp"
#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/log.hpp"
#include "io/yaml_reader.hpp"
#include "stage/bubble_stage.hpp"
#include "stage/charge_cases.hpp"
#include "stage/memory_estimate.hpp"
#include "stage/shock_stage.hpp"
#include "stage/simulation.hpp"
#include "stage/stop_signal.hpp"

namespace fs = std::filesystem;
using namespace uwx;

namespace {

const char* kSynopsis =
    "usage: uwx CASE.yaml [-o DIR] [--set key.path=value ...] [--restart FILE] [--check]\n"
    "           [--overwrite] [--quiet] [--max-memory SIZE]\n"
    "       uwx campaign CAMPAIGN.yaml ...   (parameter sweeps: uwx-campaign --help)";

struct Args {
  std::string case_file, out_dir, restart, max_memory;
  std::vector<std::string> sets;
  bool check = false, overwrite = false, quiet = false;
  std::string print_and_exit;  ///< the text of --help or --version
};

/// The command line (cli::UsageError for a bad one); the case file is checked later, when read.
Args parse_args(int argc, char** argv) {
  Args a;
  cli::CommandLine cl("uwx", kSynopsis);
  CLI::App& app = cl.app();
  std::vector<std::string> case_files;
  // Every argument that is not an option; exactly one is wanted, which CLI11 would say less
  // clearly ("The following argument was not expected").
  app.add_option("CASE.yaml", case_files, "the case file")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("-o,--output", a.out_dir,
                 "output folder (default: out/<case name>; with --restart, the checkpoint's)")
      ->type_name("DIR");
  // One key=value per --set: a value never swallows the next argument (the case file).
  app.add_option("--set", a.sets,
                 "override a key of the case file, e.g. --set particles.spacing=0.01 "
                 "(repeatable)")
      ->type_name("k=v")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--restart", a.restart,
                 "continue the run saved in the checkpoint FILE (same case; time.end, output.* "
                 "and checkpoint.* may change) into its output folder")
      ->type_name("FILE");
  app.add_flag("--check", a.check, "validate the case, print the resolved set-up, write nothing");
  app.add_option("--max-memory", a.max_memory,
                 "the memory this machine may give the run (e.g. 8G, 500M; default: what it has "
                 "available): a case estimated to need more is refused")
      ->type_name("SIZE");
  app.add_flag("--overwrite", a.overwrite, "replace the output of an earlier run in DIR");
  app.add_flag("--quiet", a.quiet, "no progress lines");
  bool keys = false;
  app.add_flag("--keys", keys,
               "print every key of a case file (type, unit, default, allowed values, meaning) "
               "as the Markdown tables of docs/input.md, and exit");
  if (const std::optional<std::string> text = cl.parse(argc, argv)) {
    a.print_and_exit = *text;
    return a;
  }
  if (keys) {
    a.print_and_exit = schema_tables();
    return a;
  }
  if (case_files.empty()) throw cl.usage_error("no case file given");
  if (case_files.size() > 1)
    throw cl.usage_error(
        fmt::format("more than one case file given ({}, {})", case_files[0], case_files[1]));
  a.case_file = case_files[0];
  return a;
}

template <int D>
DtLimits dt_estimate(const CaseConfig& c) {
  return c.stage == StageKind::shock ? ShockStage<D, GaussianKernel<D>>::initial_dt_estimate(c)
                                     : BubbleStage<D, GaussianKernel<D>>::initial_dt_estimate(c);
}

/// ", cavitation cut-off at P Pa" for a material with one, else "".
std::string cavitation_note(const MaterialConfig& m) {
  if (!std::isfinite(m.cavitation_pressure)) return "";
  return fmt::format(", cavitation cut-off at {:g} Pa", m.cavitation_pressure);
}

void print_check(const CaseConfig& c, MPI_Comm comm) {
  static const char* axes = "xyz";
  std::size_t total = 0;
  log_line(comm, fmt::format("case {} ({}): {}D", c.name, c.source, c.dimension));
  std::string dom = "  domain:";
  for (int d = 0; d < c.dimension; ++d)
    dom += fmt::format(" {} [{:g}, {:g}] m (walls {}/{})", axes[d], c.lo[d], c.hi[d],
                       to_string(c.walls[2 * d]), to_string(c.walls[2 * d + 1]));
  log_line(comm, dom);
  for (const auto& f : c.fill) {
    const std::size_t n = count_fill_particles(c, f);
    total += n;
    if (f.shape != FillShape::block)
      log_line(comm, fmt::format("  fill (line {}): {}, {} of radius {:g} m: re-assigns the "
                                 "particles inside it",
                                 f.line, f.material,
                                 f.shape == FillShape::circle ? "circle" : "sphere", f.radius));
    else
      log_line(comm, fmt::format("  fill (line {}): {}, {} particles", f.line, f.material, n));
  }
  if (c.charge.enabled) {
    const TransitionConfig& t = c.charge.transition;
    log_line(comm,
             fmt::format("  charge (line {}): {:g} kg of TNT at {:g} m depth: an explosion "
                         "run, first the charge's shock stage (1D spherical, radius {:g} m) "
                         "until the transition, then this bubble stage with a {} bubble of "
                         "the sized Rmax centred at ({:g}, {:g}, {:g}) m",
                         c.charge.line, c.charge.mass, t.depth, charge_radius(c.charge.mass),
                         c.charge.gas, c.charge.centre[0], c.charge.centre[1], c.charge.centre[2]));
    log_line(comm, fmt::format("  the charge's water (the liquid block that holds it): rho = {:g} "
                               "kg/m^3, P_atm = {:g} Pa at its top, g = {:g} m/s^2: P_ref = {:g} "
                               "Pa at the charge",
                               t.water_density, t.atmospheric_pressure, t.gravity,
                               t.atmospheric_pressure + t.water_density * t.gravity * t.depth));
  }
  if (c.refinement.enabled) {
    const std::vector<std::uint64_t> levels = adapt::initial_level_counts(c);
    std::string per;
    for (std::size_t l = 0; l < levels.size(); ++l)
      per += fmt::format("{}{}", l ? "/" : "", levels[l]);
    total = adapt::initial_particle_count(c);
    const RefineInterface& q = c.refinement.at_interface;
    log_line(comm,
             fmt::format("  refinement: levels 0-{} (spacing down to {:g} m), {} regions{}; "
                         "at the start {} particles per level{}",
                         c.refinement.max_level, std::ldexp(c.spacing, -c.refinement.max_level),
                         c.refinement.regions.size(),
                         q.enabled ? fmt::format(", level {} within {:g} m of the gas-liquid "
                                                 "interface",
                                                 q.level, q.width)
                                   : "",
                         per, q.enabled ? " before the interface's" : ""));
  }
  log_line(comm,
           fmt::format("  particles: {}, spacing {:g} m, kernel {}, h = {:g} m (h/dx = {:g}), "
                       "support {:g} m",
                       total, c.spacing,
                       with_kernel<2>(c.kernel, [](auto k) { return decltype(k)::name; }), c.h(),
                       c.h_over_spacing, c.support_radius()));
  for (const auto& m : c.materials)
    if (m.eos == EosType::jwl)
      log_line(comm,
               fmt::format("  material {}: JWL, rho0 = {:g} kg/m^3, A = {:g} Pa, B = {:g} Pa, "
                           "R1 = {:g}, R2 = {:g}, omega = {:g}, e0 = {:g} J/kg, D = {:g} m/s",
                           m.name, m.density, m.jwl.A, m.jwl.B, m.jwl.R1, m.jwl.R2, m.jwl.omega,
                           m.jwl.e0, m.jwl.D));
    else if (m.eos == EosType::mie_gruneisen)
      log_line(comm, fmt::format("  material {}: Mie-Grueneisen, rho0 = {:g} kg/m^3, C = {:g} m/s, "
                                 "S1 = {:g}, S2 = {:g}, S3 = {:g}, gamma0 = {:g}, a = {:g}",
                                 m.name, m.density, m.mie_gruneisen.C, m.mie_gruneisen.S1,
                                 m.mie_gruneisen.S2, m.mie_gruneisen.S3, m.mie_gruneisen.gamma0,
                                 m.mie_gruneisen.a));
    else if (m.eos == EosType::polytropic)
      log_line(comm, fmt::format("  material {}: polytropic gas, rho0 = {:g} kg/m^3, p(rho0) = "
                                 "{:.6g} Pa, exponent {:g}, c(rho0) = {:g} m/s, eta = {:g} Pa s",
                                 m.name, m.density, m.polytropic.p_ref, m.polytropic.kappa,
                                 m.sound_speed, m.dynamic_viscosity));
    else if (m.eos == EosType::polynomial)
      log_line(comm, fmt::format("  material {}: polynomial, rho0 = {:g} kg/m^3, A1 = {:g} Pa, "
                                 "A2 = {:g} Pa, A3 = {:g} Pa, B0 = {:g}, B1 = {:g}",
                                 m.name, m.density, m.polynomial.A1, m.polynomial.A2,
                                 m.polynomial.A3, m.polynomial.B0, m.polynomial.B1));
    else
      log_line(comm, fmt::format("  material {}: rho0 = {:g} kg/m^3, Tait c0 = {:g} m/s, gamma = "
                                 "{:g}, P0 = {:.4g} Pa, eta = {:g} Pa s{}",
                                 m.name, m.density, m.sound_speed, m.gamma,
                                 m.sound_speed * m.sound_speed * m.density / m.gamma,
                                 m.dynamic_viscosity, cavitation_note(m)));
  const DtLimits l = c.dimension == 1   ? dt_estimate<1>(c)
                     : c.dimension == 3 ? dt_estimate<3>(c)
                                        : dt_estimate<2>(c);
  const std::string capillary =
      std::isfinite(l.capillary) ? fmt::format(", capillary {:.3e}", l.capillary) : std::string();
  log_line(comm, fmt::format("  dt estimate: {:.3e} s (acoustic {:.3e}, force {:.3e}, viscous "
                             "{:.3e}{}); ~{:.0f} steps to t = {:g} s",
                             l.dt(), l.acoustic, l.force, l.viscous, capillary, c.t_end / l.dt(),
                             c.t_end));
}

/// Refuse to mix with or overwrite an earlier run unless asked to. A restart may continue into a
/// folder holding a run of the same case (`resolved_yaml` its resolved configuration).
void prepare_output(const fs::path& dir, bool overwrite, bool restart,
                    const std::string& resolved_yaml) {
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw ConfigError("-o " + dir.string() + ": exists and is not a folder");
  const fs::path earlier = dir / "config.resolved.yaml";
  if (restart && fs::exists(earlier)) {
    std::ifstream in(earlier, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string diff;
    try {
      diff = restart_difference(text, YAML::Load(resolved_yaml));
    } catch (const ConfigError& e) {
      diff = e.what();
    }
    if (!diff.empty())
      throw ConfigError("output folder " + dir.string() +
                        " holds a run of another case (its config.resolved.yaml differs at " +
                        diff + "); pass -o to choose another folder");
  } else if (fs::exists(earlier) && !overwrite) {
    throw ConfigError(
        "output folder " + dir.string() +
        " holds an earlier run; pass --overwrite to replace it or -o to choose another");
  }
  if (fs::exists(dir) && overwrite) {
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".h5" || ext == ".xmf" || ext == ".csv" || ext == ".tmp" ||
          e.path().filename() == "config.resolved.yaml")
        fs::remove(e.path());
    }
  }
  fs::create_directories(dir);
}

/// Check that the checkpoint `file` holds a state of `cfg`'s case (on every rank; ConfigError).
CheckpointMeta check_restart(const std::string& file, const CaseConfig& cfg, YamlReader& reader,
                             MPI_Comm comm) {
  const CheckpointMeta meta = read_checkpoint_meta(file, comm);
  // An explosion run (charge:) checkpoints both its stages with the case itself (the shock
  // stage's case is made from it, stage/charge_cases.hpp).
  const std::string diff = restart_difference(meta.config_yaml, reader.root());
  if (!diff.empty())
    throw ConfigError("--restart " + file + ": the case differs from the checkpoint's at " + diff +
                      "; a restart may change only time.end, time.max_steps, output.* and "
                      "checkpoint.*");
  if (meta.dimension != cfg.dimension && !(cfg.charge.enabled && meta.dimension == 1))
    throw ConfigError("--restart " + file + ": the checkpoint holds a " +
                      std::to_string(meta.dimension) + "D state");
  return meta;
}

/// The memory the run will need on this machine against what it may have: a line for --check;
/// a ConfigError (nothing allocated yet) when it needs more.
std::string check_memory(const CaseConfig& cfg, const std::string& max_memory, MPI_Comm comm) {
  int size = 1, node_ranks = 1;
  MPI_Comm_size(comm, &size);
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_ranks);
  MPI_Comm_free(&node);
  const MemoryEstimate m = estimate_memory(cfg, adapt::initial_particle_count(cfg));
  double need = m.on_node(node_ranks, size);
  double limit = available_memory();
  std::string source = "available here (MemAvailable)";
  if (!max_memory.empty()) {
    limit = parse_memory_size(max_memory);
    if (limit <= 0)
      throw ConfigError("--max-memory " + max_memory + ": expected a size such as 8G or 500M");
    source = "allowed by --max-memory";
  }
  // Every rank decides on the figures of the machine that is shortest of memory, so that all stop
  // or none does.
  struct {
    double ratio;
    int rank;
  } mine{limit > 0 ? need / limit : 0.0, 0}, worst{};
  MPI_Comm_rank(comm, &mine.rank);
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm);
  double figures[3] = {need, limit, static_cast<double>(node_ranks)};
  MPI_Bcast(figures, 3, MPI_DOUBLE, worst.rank, comm);
  const int at_worst = static_cast<int>(figures[2]);
  const std::string line = fmt::format(
      "  memory: about {} on this machine ({} particles x {:.1f} KB + {} a rank, {} of {} "
      "ranks here); {} {}",
      memory_text(need), m.particles, m.bytes_per_particle / 1024, memory_text(m.bytes_per_rank),
      node_ranks, size, limit > 0 ? memory_text(limit) : std::string("unknown"), source);
  if (worst.ratio > 1) {
    need = figures[0];
    limit = figures[1];
    node_ranks = at_worst;
  }
  if (worst.ratio > 1)
    throw ConfigError(fmt::format(
        "the case would need about {} of memory on this machine ({} particles at the start, "
        "~{:.1f} KB each, on {} rank{}), more than the {} {}: coarsen particles.spacing, run on "
        "more machines, or pass --max-memory SIZE if the estimate is wrong for this case",
        memory_text(need), m.particles, m.bytes_per_particle / 1024, node_ranks,
        node_ranks == 1 ? "" : "s", memory_text(limit), source));
  return line;
}

/// `arg` as the shell would need it typed (quoted where it holds anything but safe characters).
std::string shell_quoted(const std::string& arg) {
  const bool safe = !arg.empty() && arg.find_first_not_of(
                                        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_./=:,+@%^-") == std::string::npos;
  if (safe) return arg;
  std::string q = "'";
  for (const char ch : arg) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

/// The provenance block of this run: which uwx (version, git commit), how it was started (the
/// command line, its folder), on how many ranks, where and when.
std::string provenance(int argc, char** argv, int ranks, std::chrono::system_clock::time_point t0) {
  std::string command;
  for (int k = 0; k < argc; ++k) command += (k ? " " : "") + shell_quoted(argv[k]);
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  int host_len = 0;
  MPI_Get_processor_name(host, &host_len);
  const std::time_t start = std::chrono::system_clock::to_time_t(t0);
  return fmt::format(
      "program: uwx\nversion: {}\ncommit: {}\ncommit_date: {}\ncommand: {}\ndirectory: {}\n"
      "ranks: {}\nhost: {}\nstart: {:%Y-%m-%dT%H:%M:%SZ}\n",
      version(), git_commit(), git_commit_date(), command, fs::current_path().string(), ranks,
      std::string(host, static_cast<std::size_t>(host_len)), fmt::gmtime(start));
}

/// Rank 0 writes (or appends) a small file of the run's start or end; std::runtime_error naming
/// the file and the system's reason (a full disk, say) if it cannot.
void write_run_file(const fs::path& path, const std::string& text, bool append) {
  errno = 0;
  std::ofstream out(path, append ? std::ios::app : std::ios::trunc);
  out << text;
  if (!out.flush())
    throw std::runtime_error(path.string() + ": cannot write" +
                             (errno ? std::string(": ") + std::strerror(errno) : std::string()));
}

/// provenance.txt: a run writes its block, a restart appends its own after a blank line, so the
/// folder names every binary and command line that wrote into it.
void record_provenance(const fs::path& dir, const std::string& block, bool restart) {
  const fs::path path = dir / "provenance.txt";
  const bool append = restart && fs::exists(path);
  write_run_file(path, (append ? "\n" : "") + block, append);
}

/// How the run ended, appended to its provenance block: the time and the status (finished or
/// stopped by a signal, with the checkpoint to continue from), the steps, the simulated time
/// reached, the wall time and the rate, one key per line for a campaign's collection.
void record_end(const fs::path& dir, const RunSummary& s) {
  const std::time_t end = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::string text = fmt::format(
      "end: {:%Y-%m-%dT%H:%M:%SZ}\nstatus: {}\nsteps: {}\nt_end: {:.9g}\n"
      "wall_seconds: {:.3f}\nparticle_steps_per_second: {:.4g}\n",
      fmt::gmtime(end), s.stopped_by_signal ? "stopped by signal" : "finished", s.steps, s.t_end,
      s.wall_seconds, s.particle_steps_per_second);
  if (s.stopped_by_signal) text += "checkpoint: " + s.checkpoint + "\n";
  write_run_file(dir / "provenance.txt", text, true);
}

/// `uwx campaign ...` is `uwx-campaign ...`: the executable beside this one takes over.
int exec_campaign(int argc, char** argv) {
  const fs::path self = campaign::this_executable();
  const std::string tool =
      (self.empty() ? fs::path("uwx-campaign") : self.parent_path() / "uwx-campaign").string();
  std::vector<char*> args{const_cast<char*>(tool.c_str())};
  for (int k = 2; k < argc; ++k) args.push_back(argv[k]);
  args.push_back(nullptr);
  ::execv(tool.c_str(), args.data());
  fmt::print(stderr, "uwx: error: cannot run {} for `uwx campaign`: {}\n", tool,
             std::strerror(errno));
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "campaign") return exec_campaign(argc, argv);
  const auto started = std::chrono::system_clock::now();
  // Open MPI's default shared-file-pointer component (sharedfp sm) guards every file MPI-IO opens
  // with a POSIX semaphore named after the file's base name (/dev/shm/sem.OMPIO_<name>): a rank
  // killed while it holds it leaves it taken, and the next open of that name on the machine (the
  // restart writing the same field file) waits for ever. uwx uses no shared file pointers; the
  // other components lock a file beside the output instead (the kernel releases the lock of a
  // process that dies), which a restart removes with the unfinished writes. A user's choice
  // (OMPI_MCA_sharedfp set) is kept.
  ::setenv("OMPI_MCA_sharedfp", "^sm", 0);
  // A rank that waits for a message gives its core away instead of spinning on it: the same
  // speed with a core per rank (tnt55g_ci on 2 ranks here: 18.75 s either way), 36x faster with
  // more ranks than cores (4 ranks on 2 cores, the first 0.01 s: 157 s spinning, 4.3 s
  // yielding; docs/performance.md "Waiting ranks"). A user's own setting is kept.
  ::setenv("OMPI_MCA_mpi_yield_when_idle", "1", 0);
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // From here a SIGTERM or SIGUSR1 is a request to stop: before the output folder is touched the
  // run ends with nothing written, during the set-up it stops after its first step (with a
  // checkpoint), as a batch system's warning before its time limit expects.
  const StopSignals signals;
  int rc = 0;
  try {
    const Args args = parse_args(argc, argv);
    if (!args.print_and_exit.empty()) {
      if (rank == 0) std::fputs(args.print_and_exit.c_str(), stdout);
      MPI_Finalize();
      return 0;
    }
    YamlReader reader = YamlReader::from_file(args.case_file);
    for (const auto& s : args.sets) reader.set_override(s);
    const CaseConfig cfg = read_case(reader);
    for (const std::string& w : fill_warnings(cfg)) log_line(comm, "uwx: warning: " + w);
    const bool restart = !args.restart.empty();
    if (restart && args.overwrite)
      throw ConfigError(
          "--overwrite and --restart exclude each other: a restart continues the "
          "run in its folder");
    if (restart) {
      const CheckpointMeta meta = check_restart(args.restart, cfg, reader, comm);
      if (args.check)
        log_line(comm, fmt::format("restart from {}: step {}, t = {:.6g} s, {} particles",
                                   args.restart, meta.step, meta.t, meta.global_n));
    }
    // Before anything is allocated (the particles are made in run_case).
    const std::string memory = check_memory(cfg, args.max_memory, comm);
    if (args.check) {
      print_check(cfg, comm);
      log_line(comm, memory);
      MPI_Finalize();
      return 0;
    }
    int stop = stop_requested() ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &stop, 1, MPI_INT, MPI_MAX, comm);
    if (stop) {
      log_line(comm, "uwx: stopped by signal before the run started; nothing written");
      MPI_Finalize();
      return 0;
    }
    fs::path out = args.out_dir.empty() ? fs::path("out") / cfg.name : fs::path(args.out_dir);
    if (restart && args.out_dir.empty()) {
      out = fs::path(args.restart).parent_path();
      if (out.empty()) out = ".";
    }
    const std::string resolved = "# resolved by uwx " + std::string(version()) + " from " +
                                 cfg.source + "\n" + cfg.resolved_yaml + "\n";
    // A folder that cannot take the run is bad input (exit 2); a write into it that fails (a
    // full disk) is a run-time failure (exit 1), with the file and the cause.
    int failed = 0;
    std::string err;
    if (rank == 0) {
      try {
        prepare_output(out, args.overwrite, restart, cfg.resolved_yaml);
      } catch (const std::exception& e) {
        failed = 2;
        err = e.what();
      }
      if (!failed) {
        try {
          if (!restart) write_run_file(out / "config.resolved.yaml", resolved, false);
          record_provenance(out, provenance(argc, argv, size, started), restart);
        } catch (const std::exception& e) {
          failed = 1;
          err = e.what();
        }
      }
    }
    MPI_Bcast(&failed, 1, MPI_INT, 0, comm);
    if (failed == 1) {
      if (rank == 0) fmt::print(stderr, "uwx: error: {}\n", err);
      MPI_Finalize();
      return 1;
    }
    if (failed) throw ConfigError(err.empty() ? "cannot prepare the output folder" : err);
    RunOptions opt;
    opt.out_dir = out.string();
    opt.progress = !args.quiet;
    opt.restart_file = args.restart;
    if (restart) opt.resolved_config_text = resolved;
    const RunSummary s = run_case(cfg, opt, comm);
    if (rank == 0) record_end(out, s);
    if (s.stopped_by_signal) {
      log_line(comm, fmt::format("uwx: step {}, t = {:.6g} s: stopped by signal; restart with "
                                 "--restart {}",
                                 s.steps, s.t_end, s.checkpoint));
      MPI_Finalize();
      return 0;
    }
    log_line(comm, fmt::format("uwx: done: {} particles, {} steps to t = {:.6g} s, wall {:.2f} s, "
                               "{:.3e} particle-steps/s, {:.3e} neighbour visits/s",
                               s.particles, s.steps, s.t_end, s.wall_seconds,
                               s.particle_steps_per_second, s.neighbour_visits_per_second));
    if (s.stages.size() > 1)
      for (const StageFigures& f : s.stages)
        log_line(comm, fmt::format("uwx:   {}: {} particles, {} steps in {:.2f} s on {} rank(s), "
                                   "{:.3e} particle-steps/s, {:.3e} neighbour visits/s",
                                   f.name, f.particles, f.steps, f.wall_seconds, f.ranks,
                                   f.particle_steps_per_second, f.neighbour_visits_per_second));
    if (!s.refinement.empty()) log_line(comm, "uwx: refinement: " + s.refinement);
    log_line(comm, "uwx: open in ParaView: " + s.xmf_path);
    log_line(comm, "uwx: to continue: --restart " + s.checkpoint);
  } catch (const ConfigError& e) {  // cli::UsageError included
    if (rank == 0) fmt::print(stderr, "uwx: error: {}\n", e.what());
    rc = 2;
  } catch (const StateError& e) {  // every rank has it (throw_agreed_state_error)
    if (rank == 0) fmt::print(stderr, "uwx: error: {}\n", e.what());
    rc = 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "uwx: error (rank {} of {}): {}\n", rank, size, e.what());
    rc = 1;
    if (size > 1) MPI_Abort(comm, rc);
  }
  MPI_Finalize();
  return rc;
}
