// uwx: run an underwater-explosion (or any SPH) case from a YAML file.
//   uwx CASE.yaml [-o DIR] [--set key.path=value ...] [--restart FILE] [--check] [--overwrite]
//       [--quiet]
// Exit codes: 0 done (or stopped by SIGTERM/SIGUSR1 after a checkpoint), 1 run-time failure,
// 2 bad input (nothing written), 3 bad state (NaN, escaped particle; output up to the last good
// step stays valid).
#include <fmt/format.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/version.hpp"
#include "io/case_config.hpp"
#include "io/checkpoint.hpp"
#include "io/config_error.hpp"
#include "io/log.hpp"
#include "io/yaml_reader.hpp"
#include "stage/bubble_stage.hpp"
#include "stage/charge_cases.hpp"
#include "stage/shock_stage.hpp"
#include "stage/simulation.hpp"

namespace fs = std::filesystem;
using namespace uwx;

namespace {

const char* kUsage =
    "usage: uwx CASE.yaml [-o DIR] [--set key.path=value ...] [--restart FILE] [--check]\n"
    "           [--overwrite] [--quiet]\n"
    "  -o DIR        output folder (default: out/<case name>; with --restart, the checkpoint's)\n"
    "  --set k=v     override a key of the case file, e.g. --set particles.spacing=0.01\n"
    "  --restart F   continue the run saved in the checkpoint F (same case; time.end, output.*\n"
    "                and checkpoint.* may change) into its output folder\n"
    "  --check       validate the case, print the resolved set-up, write nothing\n"
    "  --overwrite   replace the output of an earlier run in DIR\n"
    "  --quiet       no progress lines\n";

struct Args {
  std::string case_file, out_dir, restart;
  std::vector<std::string> sets;
  bool check = false, overwrite = false, quiet = false, help = false;
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int k = 1; k < argc; ++k) {
    const std::string s = argv[k];
    auto value = [&](const char* opt) {
      if (k + 1 >= argc) throw ConfigError(std::string(opt) + ": needs a value");
      return std::string(argv[++k]);
    };
    if (s == "-h" || s == "--help")
      a.help = true;
    else if (s == "-o" || s == "--output")
      a.out_dir = value("-o");
    else if (s == "--set")
      a.sets.push_back(value("--set"));
    else if (s.rfind("--set=", 0) == 0)
      a.sets.push_back(s.substr(6));
    else if (s == "--restart")
      a.restart = value("--restart");
    else if (s.rfind("--restart=", 0) == 0)
      a.restart = s.substr(10);
    else if (s == "--check")
      a.check = true;
    else if (s == "--overwrite")
      a.overwrite = true;
    else if (s == "--quiet")
      a.quiet = true;
    else if (!s.empty() && s[0] == '-')
      throw ConfigError("unknown option " + s + "\n" + kUsage);
    else if (a.case_file.empty())
      a.case_file = s;
    else
      throw ConfigError("more than one case file given (" + a.case_file + ", " + s + ")");
  }
  if (a.case_file.empty() && !a.help)
    throw ConfigError(std::string("no case file given\n") + kUsage);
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
  if (c.charge.enabled)
    log_line(comm, fmt::format("  charge (line {}): {:g} kg of TNT at {:g} m depth: an explosion "
                               "run, first the charge's shock stage (1D spherical, radius {:g} m) "
                               "until the transition, then this bubble stage with a {} bubble of "
                               "the sized Rmax centred at ({:g}, {:g}, {:g}) m",
                               c.charge.line, c.charge.mass, c.charge.transition.depth,
                               charge_radius(c.charge.mass), c.charge.gas, c.charge.centre[0],
                               c.charge.centre[1], c.charge.centre[2]));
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
  // An explosion run (charge:) checkpoints its bubble stage as the case itself, its shock stage
  // (1D) as the shock case it generates (stage/charge_cases.hpp).
  if (cfg.charge.enabled && meta.dimension == 1 && cfg.dimension != 1) {
    YamlReader shock = YamlReader::from_string(shock_case_yaml(cfg), cfg.name + "_shock.yaml");
    (void)read_case(shock);  // fills the defaults in, as for the case itself
    const std::string diff = restart_difference(meta.config_yaml, shock.root());
    if (!diff.empty())
      throw ConfigError("--restart " + file +
                        ": the shock stage differs from the checkpoint's at " + diff +
                        "; a restart may change only time.end, time.max_steps, output.* "
                        "and checkpoint.*");
    return meta;
  }
  const std::string diff = restart_difference(meta.config_yaml, reader.root());
  if (!diff.empty())
    throw ConfigError("--restart " + file + ": the case differs from the checkpoint's at " + diff +
                      "; a restart may change only time.end, time.max_steps, output.* and "
                      "checkpoint.*");
  if (meta.dimension != cfg.dimension)
    throw ConfigError("--restart " + file + ": the checkpoint holds a " +
                      std::to_string(meta.dimension) + "D state");
  return meta;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int rc = 0;
  try {
    const Args args = parse_args(argc, argv);
    if (args.help) {
      log_line(comm, std::string("uwx ") + version() + "\n" + kUsage);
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
    if (args.check) {
      print_check(cfg, comm);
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
    int ok = 1;
    std::string err;
    if (rank == 0) {
      try {
        prepare_output(out, args.overwrite, restart, cfg.resolved_yaml);
        if (!restart) std::ofstream(out / "config.resolved.yaml") << resolved;
      } catch (const std::exception& e) {
        ok = 0;
        err = e.what();
      }
    }
    MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
    if (!ok) throw ConfigError(err.empty() ? "cannot prepare the output folder" : err);
    RunOptions opt;
    opt.out_dir = out.string();
    opt.progress = !args.quiet;
    opt.restart_file = args.restart;
    if (restart) opt.resolved_config_text = resolved;
    const RunSummary s = run_case(cfg, opt, comm);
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
    log_line(comm, "uwx: open in ParaView: " + s.xmf_path);
    log_line(comm, "uwx: to continue: --restart " + s.checkpoint);
  } catch (const ConfigError& e) {
    if (rank == 0) std::fprintf(stderr, "uwx: error: %s\n", e.what());
    rc = 2;
  } catch (const StateError& e) {
    if (size > 1)
      std::fprintf(stderr, "uwx: error (rank %d of %d): %s\n", rank, size, e.what());
    else
      std::fprintf(stderr, "uwx: error: %s\n", e.what());
    rc = 3;
    if (size > 1) MPI_Abort(comm, rc);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "uwx: error (rank %d of %d): %s\n", rank, size, e.what());
    rc = 1;
    if (size > 1) MPI_Abort(comm, rc);
  }
  MPI_Finalize();
  return rc;
}
