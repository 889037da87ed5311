// Whole-solver throughput on the 3D dam break (inputs/dam_break_3d.yaml, 128,000 particles at
// the default spacing): BubbleStage<3, Gaussian> stepped for a fixed number of steps, compared
// with a DualSPHysics 5.4 anchor. Under mpirun the figures are the whole run's (visits summed
// over the ranks, the slowest rank's wall, visits/s per core = per rank and thread; threads:
// OMP_NUM_THREADS). See docs/performance.md.
//
// Usage: bench_dam_break_3d [--2d] [--spacing DX] [--steps N] [--warmup N] [--repeat N]
//                           [--set key.path=value ...] [--breakdown] [--case FILE]
//                           [--dump FILE]
//   --2d          inputs/dam_break_2d.yaml with BubbleStage<2, Gaussian> (quick runs)
//   --spacing DX  override particles.spacing (3D: 0.0118 gives 149,940 particles)
//   --steps N     timed steps (default 20); --warmup N untimed steps first (default 1)
//   --repeat N    rerun the timed steps N times from a fresh stage, report the best (default 1)
//   --breakdown   afterwards, time the parts of one evaluation separately
//   --dump FILE   write the final state (per particle in id order: x, v, rho, p as doubles)
// The last line is a hash of the state (x, v, rho, p, by particle id) after warmup + steps, so
// that two builds can be checked for bitwise-identical results.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "bc/mirror_walls.hpp"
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
#include "stage/bubble_stage.hpp"
#include "time/predictor_corrector.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Options {
  bool two_d = false, breakdown = false;
  std::string case_file, spacing, dump;
  std::vector<std::string> sets;
  long steps = 20, warmup = 1, repeat = 1;
};

// DualSPHysics 5.4 anchor (CPU, single precision, one core): 3D dam break with 171,665
// particles and ~170 neighbours per particle.
constexpr double kDspParticleSteps = 2.3e5;
constexpr double kDspVisitsLo = 3e7, kDspVisitsHi = 4e7;

// Best-of-`reps` seconds of f().
template <class F>
double best_time(int reps, F&& f) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, seconds_since(t0));
  }
  return best;
}

// Times the pieces of one evaluation on the state the stage has reached (run after the timed
// steps; it leaves the stage's state unchanged apart from the counters).
template <int D>
void breakdown(uwx::BubbleStage<D, uwx::GaussianKernel<D>>& stage, const uwx::CaseConfig& cfg) {
  const int reps = 5;
  const double support = uwx::GaussianKernel<D>::support * cfg.h();
  const uwx::Box<D> domain{uwx::make_vec<D>(cfg.lo), uwx::make_vec<D>(cfg.hi)};
  const uwx::Box<D> grid_box = uwx::grown(domain, support);
  const uwx::MirrorWalls<D> walls(domain, cfg.walls, support);
  uwx::ParticleSet<D> ps = stage.particles();
  ps.clear_ghosts();
  std::vector<std::uint32_t> src;
  const double t_ghost = best_time(reps, [&] {
    ps.clear_ghosts();
    walls.make_ghosts(ps, src);
  });
  const std::size_t n_owned = ps.n_owned, n_all = ps.size();
  uwx::CellList<D> cells;
  const double t_cells =
      best_time(reps, [&] { cells.build(ps.x, ps.key, ps.size(), grid_box, support); });
  const double r2 = support * support;
  std::uint64_t visits = 0;
  const double t_scan = best_time(reps, [&] {
    visits = 0;
    for (const std::uint32_t i : cells.sorted()) {
      if (i >= n_owned) continue;
      cells.for_each_neighbour(ps.x[i], r2,
                               [&](std::uint32_t, const uwx::Vec<D>&, double) { ++visits; });
    }
  });
  const double t_refresh = best_time(reps, [&] { walls.refresh(ps, src); });
  uwx::StepStart<D> start;
  const double t_save = best_time(reps, [&] { start.save(ps); });
  const double t_eval = best_time(reps, [&] { stage.evaluate(); });
  uwx::ParticleSet<D> owned = stage.particles();
  owned.clear_ghosts();
  cells.build(owned.x, owned.key, owned.size(), grid_box, support);
  const std::vector<std::uint32_t> perm = cells.sorted();
  const double t_permute = best_time(reps, [&] { owned.permute_owned(perm); });

  std::printf("\nbreakdown of one evaluation (best of %d; %zu owned + %zu ghosts):\n", reps,
              n_owned, n_all - n_owned);
  std::printf("  evaluate() total            %9.3f ms\n", 1e3 * t_eval);
  std::printf("    clear + make ghosts       %9.3f ms %5.1f %%\n", 1e3 * t_ghost,
              100 * t_ghost / t_eval);
  std::printf("    cell-list build           %9.3f ms %5.1f %%\n", 1e3 * t_cells,
              100 * t_cells / t_eval);
  std::printf("    refresh ghosts            %9.3f ms %5.1f %%\n", 1e3 * t_refresh,
              100 * t_refresh / t_eval);
  const double rest = t_eval - t_ghost - t_cells - t_refresh;
  std::printf("    rest (EOS + force pass)   %9.3f ms %5.1f %%\n", 1e3 * rest, 100 * rest / t_eval);
  std::printf("      of which search only    %9.3f ms %5.1f %%  (%.3e visits, %.3e visits/s)\n",
              1e3 * t_scan, 100 * t_scan / t_eval, static_cast<double>(visits), visits / t_scan);
  std::printf(
      "  per step, outside evaluate(): StepStart::save %.3f ms; permute_owned %.3f ms "
      "(every %ld steps)\n",
      1e3 * t_save, 1e3 * t_permute, cfg.reorder_every);
}

template <int D>
int run(const uwx::CaseConfig& cfg, const Options& o) {
  using Stage = uwx::BubbleStage<D, uwx::GaussianKernel<D>>;
  if (cfg.kernel != uwx::KernelType::gaussian)
    throw uwx::ConfigError("this benchmark runs the Gaussian kernel only");
  double best_wall = std::numeric_limits<double>::infinity(), worst_wall = 0.0, best_cpu = 0.0;
  const MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  std::uint64_t evals = 0, visits = 0, n = 0, hash = 0;
  unsigned long long ghosts = 0;
  double t_sim = 0.0;
  long done = 0;
  for (long r = 0; r < o.repeat; ++r) {
    Stage stage(cfg, comm);
    stage.init_particles();
    for (long s = 0; s < o.warmup; ++s) stage.step();
    const auto c0 = stage.counters();
    const uwx::StageTimers tm0 = stage.timers();
    const long s0 = stage.steps();
    MPI_Barrier(comm);
    const auto t0 = Clock::now();
    const std::clock_t cpu0 = std::clock();
    for (long s = 0; s < o.steps; ++s) stage.step();
    // The slowest rank's wall, all ranks' CPU, all ranks' visits: the run's figures.
    double times[2] = {seconds_since(t0),
                       static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC};
    double wall = 0.0, cpu = 0.0;
    MPI_Allreduce(&times[0], &wall, 1, MPI_DOUBLE, MPI_MAX, comm);
    MPI_Allreduce(&times[1], &cpu, 1, MPI_DOUBLE, MPI_SUM, comm);
    unsigned long long local_visits = stage.counters().neighbour_visits - c0.neighbour_visits;
    unsigned long long all_visits = 0;
    MPI_Allreduce(&local_visits, &all_visits, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    worst_wall = std::max(worst_wall, wall);
    if (wall < best_wall) {
      best_wall = wall;
      best_cpu = cpu;
      evals = stage.counters().evaluations - c0.evaluations;  // every rank evaluates alike
      visits = all_visits;
      done = stage.steps() - s0;
    }
    // Per rank: the parts of its evaluations, its owned particles and its visits; the least and
    // the most over the ranks (where a second rank's time goes).
    const uwx::StageTimers& tm = stage.timers();
    double part[8] = {tm.ghosts_cells_seconds - tm0.ghosts_cells_seconds,
                      tm.density_seconds - tm0.density_seconds,
                      tm.eos_seconds - tm0.eos_seconds,
                      tm.force_seconds - tm0.force_seconds,
                      tm.exchange_seconds - tm0.exchange_seconds,
                      times[0],
                      static_cast<double>(stage.particles().n_owned),
                      static_cast<double>(local_visits)};
    part[5] -= part[0] + part[1] + part[2] + part[3] + part[4];  // outside the evaluations
    double part_min[8], part_max[8];
    MPI_Allreduce(part, part_min, 8, MPI_DOUBLE, MPI_MIN, comm);
    MPI_Allreduce(part, part_max, 8, MPI_DOUBLE, MPI_MAX, comm);
    if (rank == 0 && r + 1 == o.repeat && ranks > 1) {
      const char* names[8] = {"ghosts + cells",  "density pass",    "EOS",
                              "force pass",      "exchange",        "rest of the step",
                              "owned particles", "neighbour visits"};
      std::printf("per rank, least and most (the last repeat):\n");
      for (int k = 0; k < 8; ++k)
        std::printf(k < 6 ? "  %-18s %10.3f s %10.3f s\n" : "  %-18s %10.0f   %10.0f\n", names[k],
                    part_min[k], part_max[k]);
    }
    n = stage.global_count();
    unsigned long long local_ghosts = stage.particles().size() - stage.particles().n_owned;
    MPI_Allreduce(&local_ghosts, &ghosts, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
    t_sim = stage.time();
    const std::vector<double> state = bench::global_state_by_id(stage.particles(), comm);
    hash = bench::state_hash(state);
    if (rank == 0 && r + 1 == o.repeat && !o.dump.empty()) {
      std::FILE* f = std::fopen(o.dump.c_str(), "wb");
      if (!f || std::fwrite(state.data(), sizeof(double), state.size(), f) != state.size())
        throw std::runtime_error("cannot write " + o.dump);
      std::fclose(f);
    }
    if (r + 1 == o.repeat && rank == 0) {
      const double passes =
          static_cast<double>(evals) * (cfg.density == uwx::DensityModel::summation ? 2.0 : 1.0);
      const double ps_rate = static_cast<double>(done) * static_cast<double>(n) / best_wall;
      const double nbr = static_cast<double>(visits) / (passes * static_cast<double>(n));
      const int threads = uwx::pair_loop_threads();
      const double vrate = static_cast<double>(visits) / best_wall / (ranks * threads);
      std::printf(
          "case %s, %dD, BubbleStage<%d, Gaussian>, %d rank%s x %d thread%s (OMP_NUM_THREADS), "
          "double precision, exp %s\n",
          cfg.name.c_str(), D, D, ranks, ranks == 1 ? "" : "s", threads, threads == 1 ? "" : "s",
          uwx::exp_n_path());
      std::printf(
          "  particles                     %llu (+ %llu mirror and halo ghosts), spacing %g m, "
          "h %g m\n",
          static_cast<unsigned long long>(n), ghosts, cfg.spacing, cfg.h());
      std::printf("  steps timed                   %ld (after %ld warm-up), t = %.4e s\n", done,
                  o.warmup, t_sim);
      std::printf(
          "  wall                          %.3f s (best of %ld; worst %.3f s); cpu %.3f s "
          "(all ranks)\n",
          best_wall, o.repeat, worst_wall, best_cpu);
      std::printf("  particle-steps/s              %.3e\n", ps_rate);
      std::printf("  evaluations per step          %.2f\n",
                  static_cast<double>(evals) / static_cast<double>(done));
      std::printf("  neighbour passes per eval     %.0f (%s density)\n",
                  cfg.density == uwx::DensityModel::summation ? 2.0 : 1.0,
                  cfg.density == uwx::DensityModel::summation ? "summation" : "continuity");
      std::printf("  mean neighbours per pass      %.1f (pairs within 3h, self included)\n", nbr);
      std::printf("  neighbour visits/s per core   %.3e\n", vrate);
      std::printf("  wall per neighbour visit      %.2f ns\n", 1e9 / vrate);
      std::printf(
          "DualSPHysics 5.4 anchor (1 core, single precision, 171,665 particles, ~170 "
          "neighbours): %.1e particle-steps/s, %.0e-%.0e neighbour visits/s\n",
          kDspParticleSteps, kDspVisitsLo, kDspVisitsHi);
      std::printf(
          "  ratio uwx/DSPH                particle-steps %.2f, neighbour visits %.2f-%.2f\n",
          ps_rate / kDspParticleSteps, vrate / kDspVisitsHi, vrate / kDspVisitsLo);
      std::printf("state hash %016llx\n", static_cast<unsigned long long>(hash));
    }
    if (r + 1 == o.repeat && o.breakdown) {
      if (ranks == 1)
        breakdown<D>(stage, cfg);
      else if (rank == 0)
        std::printf("(--breakdown times one rank's evaluation: run it on 1 rank)\n");
    }
  }
  return 0;
}

Options parse(int argc, char** argv) {
  Options o;
  bench::Args a(argc, argv);
  while (a.next()) {
    if (a.is("--2d"))
      o.two_d = true;
    else if (a.is("--breakdown"))
      o.breakdown = true;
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
    else if (a.is("--case"))
      o.case_file = a.value();
    else if (a.is("--dump"))
      o.dump = a.value();
    else
      a.unknown(
          "bench_dam_break_3d [--2d] [--spacing DX] [--steps N] "
          "[--warmup N] [--repeat N] [--set k=v] [--breakdown] [--case FILE] [--dump FILE]");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rc = 0;
  try {
    const Options o = parse(argc, argv);
    const std::string file = !o.case_file.empty() ? o.case_file
                                                  : std::string(UWX_SOURCE_DIR) +
                                                        (o.two_d ? "/inputs/dam_break_2d.yaml"
                                                                 : "/inputs/dam_break_3d.yaml");
    uwx::YamlReader reader = uwx::YamlReader::from_file(file);
    if (!o.spacing.empty()) reader.set_override("particles.spacing=" + o.spacing);
    for (const auto& s : o.sets) reader.set_override(s);
    const uwx::CaseConfig cfg = uwx::read_case(reader);
    if (cfg.dimension == 2)
      rc = run<2>(cfg, o);
    else if (cfg.dimension == 3)
      rc = run<3>(cfg, o);
    else
      throw uwx::ConfigError("this benchmark runs 2D and 3D cases");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dam_break_3d: error: %s\n", e.what());
    rc = 1;
  }
  MPI_Finalize();
  return rc;
}
