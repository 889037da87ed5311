// The whole explosion pipeline as a user runs it (docs/performance.md "Explosion"): an
// explosion case (default inputs/tnt55g_ci.yaml: 55 g of TNT, the 1D spherical shock stage, the
// transition, the bubble stage to the first collapse) through run_case on any number of ranks,
// writing its outputs into a scratch folder, then each stage's particle-steps/s and neighbour
// visits/s and the wall time of the whole run.
//
// Usage: bench_explosion [--case FILE] [--out DIR] [--set key.path=value ...]
//   --out DIR   the output folder (default: a new folder under /tmp, named in the output)
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_args.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"
#include "stage/simulation.hpp"

namespace {

struct Options {
  std::string case_file = std::string(UWX_SOURCE_DIR) + "/inputs/tnt55g_ci.yaml", out;
  std::vector<std::string> sets;
};

Options parse(int argc, char** argv) {
  Options o;
  bench::Args a(argc, argv);
  while (a.next()) {
    if (a.is("--case"))
      o.case_file = a.value();
    else if (a.is("--out"))
      o.out = a.value();
    else if (a.is("--set"))
      o.sets.push_back(a.value());
    else
      a.unknown("bench_explosion [--case FILE] [--out DIR] [--set k=v]");
  }
  return o;
}

/// A new empty folder: `wanted`, or one under /tmp made by rank 0 (its name on every rank).
std::string output_folder(const std::string& wanted, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  char name[256] = {};
  if (rank == 0) {
    if (wanted.empty()) {
      std::string t = "/tmp/uwx_bench_explosion_XXXXXX";
      if (!::mkdtemp(t.data())) throw std::runtime_error("cannot make a folder under /tmp");
      t.copy(name, sizeof name - 1);
    } else {
      std::filesystem::create_directories(wanted);
      wanted.copy(name, sizeof name - 1);
    }
  }
  MPI_Bcast(name, sizeof name, MPI_CHAR, 0, comm);
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rc = 0, rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  try {
    const Options o = parse(argc, argv);
    uwx::YamlReader reader = uwx::YamlReader::from_file(o.case_file);
    for (const auto& s : o.sets) reader.set_override(s);
    const uwx::CaseConfig cfg = uwx::read_case(reader);
    if (!cfg.charge.enabled) throw uwx::ConfigError(o.case_file + ": has no charge: section");
    uwx::RunOptions opt;
    opt.out_dir = output_folder(o.out, MPI_COMM_WORLD);
    opt.progress = false;
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    const uwx::RunSummary s = uwx::run_case(cfg, opt, MPI_COMM_WORLD);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (rank == 0) {
      std::printf("case %s: explosion run on %d rank%s, outputs in %s\n", cfg.name.c_str(), ranks,
                  ranks == 1 ? "" : "s", opt.out_dir.c_str());
      for (const uwx::StageFigures& f : s.stages)
        std::printf(
            "  %-13s %8llu particles %7ld steps %9.3f s on %d rank%s: %.3e particle-steps/s, "
            "%.3e neighbour visits/s (%.3e per rank)\n",
            f.name.c_str(), static_cast<unsigned long long>(f.particles), f.steps, f.wall_seconds,
            f.ranks, f.ranks == 1 ? " " : "s", f.particle_steps_per_second,
            f.neighbour_visits_per_second, f.neighbour_visits_per_second / f.ranks);
      std::printf(
          "  whole run     %.3f s wall (set-up, output and the transition included), to t = "
          "%.6g s\n",
          wall, s.t_end);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_explosion: error: %s\n", e.what());
    rc = 1;
  }
  MPI_Finalize();
  return rc;
}
