// What a cluster run's decomposition holds, counted without the ranks (docs/performance.md
// "Scaling model"): a 3D case's lattice cut by the ORB for P virtual ranks in one process (the
// serial build that every rank runs: the same boxes), and per rank its owned particles, its halo
// (the particles of other ranks within the halo range of its box: what it receives each
// evaluation) and its peers (the boxes within that range: its messages). With a network model
// and a compute rate per core it predicts the step time, the speed-up and the efficiency of
// strong scaling (the case's N) and of weak scaling (the spacing shrunk so that N/P stays
// --per-rank). Unit weights: the lattice at rest, where the neighbour counts the ORB weighs by
// are uniform but at the walls and the free surface.
//
// Usage: bench_decomposition [--case FILE] [--spacing DX] [--ranks 1,2,4,...] [--rate R]
//                            [--latency S] [--bandwidth B] [--per-rank N] [--set k=v]
//   --case FILE      default inputs/tnt55g_full.yaml (the full tank, 522,000 particles)
//   --rate R         particle-evaluations/s per core (default 5.6e5: the headline's bubble stage,
//                    1.12e6 particle-steps/s on 2 ranks, one evaluation a step)
//   --latency S      per message (default 2e-6 s); --bandwidth B per rank's link (12e9 B/s)
//   --per-rank N     the weak-scaling table's particles per rank (default 0: no weak table)
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_args.hpp"
#include "decomp/orb.hpp"
#include "io/case_config.hpp"
#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/kernel.hpp"
#include "stage/stage_common.hpp"

namespace {

struct Options {
  std::string case_file = std::string(UWX_SOURCE_DIR) + "/inputs/tnt55g_full.yaml", spacing;
  std::vector<std::string> sets;
  std::vector<int> ranks{1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024};
  double rate = 5.6e5, latency = 2e-6, bandwidth = 12e9;
  double per_rank = 0;
};

/// Bytes a halo ghost costs an evaluation: the packed particle (128) and the refresh of rho, V,
/// p, c (32), as the run's summary counts them.
constexpr double kGhostBytes = 160.0;
/// Collectives a step: the time step, the agreed state check, the stop request.
constexpr int kReductionsPerStep = 3;

struct Counts {
  long n = 0;
  double owned_mean = 0, owned_max = 0, halo_mean = 0, halo_max = 0, peers_mean = 0;
  int peers_max = 0;
  double t_comp = 0, t_comm = 0;
  double step() const { return t_comp + t_comm; }
};

double box_distance2(const uwx::Box<3>& a, const uwx::Box<3>& b) {
  double s = 0;
  for (int d = 0; d < 3; ++d) {
    const double g = std::max({0.0, a.lo[d] - b.hi[d], b.lo[d] - a.hi[d]});
    s += g * g;
  }
  return s;
}

Counts count(const std::vector<uwx::Vec<3>>& x, const uwx::Box<3>& domain, int P, double range,
             const Options& o) {
  uwx::OrbTree<3> tree;
  tree.build(domain, x, {}, P);
  const auto& boxes = tree.boxes();
  const double r2 = range * range;
  std::vector<std::vector<int>> peers(P);
  for (int r = 0; r < P; ++r)
    for (int s = 0; s < P; ++s)
      if (s != r && box_distance2(boxes[r], boxes[s]) < r2) peers[r].push_back(s);
  std::vector<long> owned(P, 0), halo(P, 0);
  for (const uwx::Vec<3>& p : x) {
    const int o_rank = tree.owner(p);
    if (o_rank < 0) continue;
    ++owned[o_rank];
    for (const int s : peers[o_rank]) {
      double d2 = 0;
      for (int d = 0; d < 3; ++d) {
        const double g = std::max({0.0, boxes[s].lo[d] - p[d], p[d] - boxes[s].hi[d]});
        d2 += g * g;
      }
      if (d2 < r2) ++halo[s];
    }
  }
  Counts c;
  c.n = static_cast<long>(x.size());
  for (int r = 0; r < P; ++r) {
    c.owned_mean += static_cast<double>(owned[r]) / P;
    c.owned_max = std::max(c.owned_max, static_cast<double>(owned[r]));
    c.halo_mean += static_cast<double>(halo[r]) / P;
    c.halo_max = std::max(c.halo_max, static_cast<double>(halo[r]));
    c.peers_mean += static_cast<double>(peers[r].size()) / P;
    c.peers_max = std::max(c.peers_max, static_cast<int>(peers[r].size()));
    // A rank's messages go one after another through its link: the exchange and the refresh
    // to and from each peer, then the step's reductions (a tree of log2 P rounds).
    const double comm = 2.0 * static_cast<double>(peers[r].size()) * o.latency +
                        static_cast<double>(halo[r]) * kGhostBytes / o.bandwidth +
                        kReductionsPerStep * std::ceil(std::log2(std::max(P, 1))) * o.latency;
    c.t_comm = std::max(c.t_comm, comm);
  }
  c.t_comp = c.owned_max / o.rate;  // the slowest rank sets the pace (no overlap)
  return c;
}

std::vector<uwx::Vec<3>> lattice(const uwx::CaseConfig& cfg) {
  std::vector<uwx::Vec<3>> x;
  uwx::for_each_case_site<3>(cfg, [&](const uwx::Vec<3>& p, int) { x.push_back(p); });
  return x;
}

uwx::CaseConfig read(const Options& o, const std::string& spacing) {
  uwx::YamlReader reader = uwx::YamlReader::from_file(o.case_file);
  if (!spacing.empty()) reader.set_override("particles.spacing=" + spacing);
  for (const auto& s : o.sets) reader.set_override(s);
  uwx::CaseConfig cfg = uwx::read_case(reader);
  if (cfg.dimension != 3) throw uwx::ConfigError("this benchmark counts 3D cases");
  return cfg;
}

/// The halo range of the bubble stage: the kernel support plus a step's drift (cfl h).
double halo_range(const uwx::CaseConfig& cfg) {
  return uwx::kernel_support(cfg.kernel) * cfg.h() + cfg.cfl * cfg.h();
}

void print_row(int P, const Counts& c, const Counts& one) {
  const double speedup = one.step() / c.step();
  std::printf(
      "%6d %10ld %10.0f %6.3f %9.0f %9.0f %6.3f %6.1f %4d %9.3f %9.3f %9.3f %8.1f %6.1f %%\n", P,
      c.n, c.owned_mean, c.owned_max / c.owned_mean, c.halo_mean, c.halo_max,
      c.halo_mean / c.owned_mean, c.peers_mean, c.peers_max, 1e3 * c.t_comp, 1e3 * c.t_comm,
      1e3 * c.step(), speedup, 100.0 * speedup / P);
}

void print_header() {
  std::printf("%6s %10s %10s %6s %9s %9s %6s %6s %4s %9s %9s %9s %8s %8s\n", "ranks", "N", "owned",
              "max/mn", "halo", "halo max", "h/own", "peers", "max", "comp ms", "comm ms",
              "step ms", "speedup", "effic.");
}

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stoi(item));
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  bench::Args a(argc, argv);
  while (a.next()) {
    if (a.is("--case"))
      o.case_file = a.value();
    else if (a.is("--spacing"))
      o.spacing = a.value();
    else if (a.is("--ranks"))
      o.ranks = parse_list(a.value());
    else if (a.is("--rate"))
      o.rate = std::stod(a.value());
    else if (a.is("--latency"))
      o.latency = std::stod(a.value());
    else if (a.is("--bandwidth"))
      o.bandwidth = std::stod(a.value());
    else if (a.is("--per-rank"))
      o.per_rank = std::stod(a.value());
    else if (a.is("--set"))
      o.sets.push_back(a.value());
    else
      a.unknown(
          "bench_decomposition [--case FILE] [--spacing DX] [--ranks 1,2,4,...] "
          "[--rate R] [--latency S] [--bandwidth B] [--per-rank N] [--set k=v]");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rc = 0;
  try {
    const Options o = parse(argc, argv);
    const uwx::CaseConfig cfg = read(o, o.spacing);
    const uwx::Box<3> domain{uwx::make_vec<3>(cfg.lo), uwx::make_vec<3>(cfg.hi)};
    const std::vector<uwx::Vec<3>> x = lattice(cfg);
    const double range = halo_range(cfg);
    std::printf(
        "case %s: %zu particles, spacing %g m, halo range %.4g m (%.2f spacings); model: %.3g "
        "particle-evaluations/s a core, %.3g s a message, %.3g B/s a link, %g B a ghost, "
        "one evaluation a step\n\nstrong scaling (the same N):\n",
        cfg.name.c_str(), x.size(), cfg.spacing, range, range / cfg.spacing, o.rate, o.latency,
        o.bandwidth, kGhostBytes);
    print_header();
    const Counts one = count(x, domain, 1, range, o);
    for (const int P : o.ranks) print_row(P, P == 1 ? one : count(x, domain, P, range, o), one);
    if (o.per_rank > 0) {
      std::printf("\nweak scaling (%.0f particles a rank; the spacing shrunk with P):\n",
                  o.per_rank);
      print_header();
      Counts base;
      for (const int P : o.ranks) {
        const double dx = cfg.spacing * std::cbrt(static_cast<double>(x.size()) /
                                                  (o.per_rank * static_cast<double>(P)));
        const uwx::CaseConfig c = read(o, std::to_string(dx));
        const std::vector<uwx::Vec<3>> xp = lattice(c);
        const Counts k = count(xp, domain, P, halo_range(c), o);
        if (P == o.ranks.front()) base = k;
        // Weak efficiency: the first row's step over this one's (the ideal keeps it).
        const double eff = base.step() / k.step();
        std::printf(
            "%6d %10ld %10.0f %6.3f %9.0f %9.0f %6.3f %6.1f %4d %9.3f %9.3f %9.3f %8s %6.1f %%\n",
            P, k.n, k.owned_mean, k.owned_max / k.owned_mean, k.halo_mean, k.halo_max,
            k.halo_mean / k.owned_mean, k.peers_mean, k.peers_max, 1e3 * k.t_comp, 1e3 * k.t_comm,
            1e3 * k.step(), "-", 100.0 * eff);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_decomposition: error: %s\n", e.what());
    rc = 1;
  }
  MPI_Finalize();
  return rc;
}
