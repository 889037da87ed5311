// Shock-stage throughput (docs/performance.md "Shock stage"): ShockStage<D, Gaussian> stepped for
// a fixed number of steps from the start of a case, on any number of ranks, with the parts of an
// evaluation timed separately and, on the final state, how many candidates the pair loop weighs
// for each pair it keeps (the variable h: a particle's query radius is 3 (h_i + h_near)/2, h_near
// the largest h around it; 3 (h_i + h_max)/2 before).
//
// Usage: bench_shock_stage [--case FILE | --explosion FILE] [--spacing DX] [--steps N]
//                          [--warmup N] [--repeat N] [--set key.path=value ...]
//   --case FILE       a shock-stage case (default inputs/shock_3d_sphere.yaml: the 3D octant of
//                     a 60 g sphere of TNT, 3,375 particles)
//   --explosion FILE  the 1D spherical shock stage an explosion case runs first (its
//                     charge.shock_shells), e.g. inputs/tnt55g_ci.yaml
//   --steps N         timed steps (default 400); --warmup N untimed steps first (default 0)
//   --repeat N        rerun from a fresh stage N times, report the best (default 1)
// The last line is a hash of the state (x, v, rho, p by particle id) for bitwise comparisons.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_args.hpp"
#include "bench_state.hpp"
#include "core/particles.hpp"
#include "core/threads.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "kernel/vector_exp.hpp"
#include "nbr/cell_list.hpp"
#include "stage/charge_cases.hpp"
#include "stage/shock_stage.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string case_file, explosion, spacing;
  std::vector<std::string> sets;
  long steps = 400, warmup = 0, repeat = 1;
};

/// On this rank's owned particles at the last evaluation's positions, with the particle itself:
/// the candidates within 3 (h_i + h_max)/2, those within 3 (h_i + h_near)/2 (h_near the largest
/// h in the stencil of i's cell: what the pair loops weigh), and the pairs within 3 h_ij.
template <int D>
std::array<double, 3> candidates_and_pairs(const uwx::ParticleSet<D>& ps, double h_max,
                                           const uwx::CaseConfig& cfg) {
  const double K = uwx::GaussianKernel<D>::support;
  const uwx::Box<D> domain{uwx::make_vec<D>(cfg.lo), uwx::make_vec<D>(cfg.hi)};
  const uwx::Box<D> grid_box = uwx::grown(domain, K * h_max);
  uwx::CellList<D> cells;
  cells.build(ps.x, ps.key, ps.size(), grid_box, K * h_max);
  std::vector<double> near;
  cells.stencil_max(ps.h, near);
  std::array<double, 3> n{0, 0, 0};
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double rq = K * 0.5 * (ps.h[i] + h_max), rn = K * 0.5 * (ps.h[i] + near[i]);
    cells.for_each_neighbour(ps.x[i], rq * rq, [&](std::uint32_t j, const uwx::Vec<D>&, double r2) {
      n[0] += 1;
      n[1] += r2 < rn * rn ? 1 : 0;
      const double s = K * 0.5 * (ps.h[i] + ps.h[j]);
      n[2] += r2 < s * s ? 1 : 0;
    });
  }
  return n;
}

template <int D>
int run(const uwx::CaseConfig& cfg, const Options& o) {
  using Stage = uwx::ShockStage<D, uwx::GaussianKernel<D>>;
  if (cfg.kernel != uwx::KernelType::gaussian)
    throw uwx::ConfigError("this benchmark runs the Gaussian kernel only");
  const MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  double best_wall = std::numeric_limits<double>::infinity();
  for (long r = 0; r < o.repeat; ++r) {
    Stage stage(cfg, comm);
    stage.init_particles();
    for (long s = 0; s < o.warmup; ++s) stage.step();
    const auto c0 = stage.counters();
    const uwx::StageTimers tm0 = stage.timers();
    const long s0 = stage.steps();
    const double t0_sim = stage.time();
    MPI_Barrier(comm);
    const auto t0 = Clock::now();
    for (long s = 0; s < o.steps; ++s) stage.step();
    const double local_wall = std::chrono::duration<double>(Clock::now() - t0).count();
    double wall = 0;
    MPI_Allreduce(&local_wall, &wall, 1, MPI_DOUBLE, MPI_MAX, comm);
    const uwx::StageTimers& tm = stage.timers();
    // Per rank: the parts of the evaluations (seconds), visits; then the slowest rank's parts.
    double parts[5] = {tm.ghosts_cells_seconds - tm0.ghosts_cells_seconds,
                       tm.density_seconds - tm0.density_seconds, tm.eos_seconds - tm0.eos_seconds,
                       tm.force_seconds - tm0.force_seconds,
                       tm.exchange_seconds - tm0.exchange_seconds};
    double max_parts[5];
    MPI_Allreduce(parts, max_parts, 5, MPI_DOUBLE, MPI_MAX, comm);
    const std::array<double, 3> cp = candidates_and_pairs(stage.particles(), stage.h_max(), cfg);
    double counts[4] = {
        static_cast<double>(stage.counters().neighbour_visits - c0.neighbour_visits), cp[0], cp[1],
        cp[2]};
    double total[4];
    MPI_Allreduce(counts, total, 4, MPI_DOUBLE, MPI_SUM, comm);
    const std::uint64_t hash =
        bench::state_hash(bench::global_state_by_id(stage.particles(), comm));
    best_wall = std::min(best_wall, wall);
    if (rank != 0 || r + 1 != o.repeat) continue;
    const long done = stage.steps() - s0;
    const double n = static_cast<double>(stage.global_count());
    const double evals = static_cast<double>(stage.counters().evaluations - c0.evaluations);
    const double passes = evals * (cfg.density == uwx::DensityModel::summation ? 2.0 : 1.0);
    const int threads = uwx::pair_loop_threads();
    std::printf(
        "case %s, %dD, ShockStage<%d, Gaussian>, %d rank%s x %d thread%s, double precision, "
        "exp %s\n",
        cfg.name.c_str(), D, D, ranks, ranks == 1 ? "" : "s", threads, threads == 1 ? "" : "s",
        uwx::exp_n_path());
    std::printf(
        "  particles                     %.0f, spacing %g m, h0 %g m, h_max %g m (%.2f h0)\n", n,
        cfg.spacing, cfg.h(), stage.h_max(), stage.h_max() / cfg.h());
    std::printf("  steps timed                   %ld (after %ld warm-up), t = %.4e to %.4e s\n",
                done, o.warmup, t0_sim, stage.time());
    std::printf("  wall                          %.3f s (best of %ld)\n", best_wall, o.repeat);
    std::printf("  particle-steps/s              %.3e\n", done * n / best_wall);
    std::printf("  evaluations per step          %.2f\n", evals / done);
    std::printf("  mean neighbours per pass      %.1f (pairs within 3 h_ij, self included)\n",
                total[0] / (passes * n));
    std::printf("  neighbour visits/s per core   %.3e\n", total[0] / best_wall / (ranks * threads));
    std::printf("  wall per neighbour visit      %.2f ns (per core)\n",
                1e9 * best_wall * ranks * threads / total[0]);
    std::printf(
        "  the slowest rank's parts:     ghosts + cells %.3f s, density %.3f s, EOS %.3f s, "
        "forces %.3f s, exchange %.3f s\n",
        max_parts[0], max_parts[1], max_parts[2], max_parts[3], max_parts[4]);
    std::printf(
        "  final state, per particle:    %.1f candidates within 3 (h_i + h_max)/2, %.1f "
        "within 3 (h_i + h_near)/2 (weighed), %.1f pairs within 3 h_ij (kept)\n",
        total[1] / n, total[2] / n, total[3] / n);
    std::printf("state hash %016llx\n", static_cast<unsigned long long>(hash));
  }
  return 0;
}

Options parse(int argc, char** argv) {
  Options o;
  bench::Args a(argc, argv);
  while (a.next()) {
    if (a.is("--case"))
      o.case_file = a.value();
    else if (a.is("--explosion"))
      o.explosion = a.value();
    else if (a.is("--spacing"))
      o.spacing = a.value();
    else if (a.is("--steps"))
      o.steps = std::stol(a.value());
    else if (a.is("--warmup"))
      o.warmup = std::stol(a.value());
    else if (a.is("--repeat"))
      o.repeat = std::max(1L, std::stol(a.value()));
    else if (a.is("--set"))
      o.sets.push_back(a.value());
    else
      a.unknown(
          "bench_shock_stage [--case FILE | --explosion FILE] [--spacing DX] "
          "[--steps N] [--warmup N] [--repeat N] [--set k=v]");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rc = 0;
  try {
    const Options o = parse(argc, argv);
    const std::string file = !o.explosion.empty() ? o.explosion
                             : !o.case_file.empty()
                                 ? o.case_file
                                 : std::string(UWX_SOURCE_DIR) + "/inputs/shock_3d_sphere.yaml";
    uwx::YamlReader reader = uwx::YamlReader::from_file(file);
    if (!o.spacing.empty()) reader.set_override("particles.spacing=" + o.spacing);
    for (const auto& s : o.sets) reader.set_override(s);
    uwx::CaseConfig cfg = uwx::read_case(reader);
    if (!o.explosion.empty()) {
      if (!cfg.charge.enabled) throw uwx::ConfigError(file + ": has no charge: section");
      cfg = uwx::shock_case(cfg);
    } else if (cfg.stage != uwx::StageKind::shock) {
      throw uwx::ConfigError(file + ": not a shock-stage case (stage: shock)");
    }
    if (cfg.dimension == 1)
      rc = run<1>(cfg, o);
    else if (cfg.dimension == 2)
      rc = run<2>(cfg, o);
    else
      rc = run<3>(cfg, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_shock_stage: error: %s\n", e.what());
    rc = 1;
  }
  MPI_Finalize();
  return rc;
}
