#pragma once
// Pieces shared by the stage solvers (BubbleStage, ShockStage): the state checks, the
// dt-collapse message, load balancing, and the checkpoint state of a stage.
#include <fmt/core.h>
#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bc/mirror_walls.hpp"
#include "core/particles.hpp"
#include "decomp/decomposition.hpp"
#include "io/case_config.hpp"
#include "io/hdf5_util.hpp"
#include "io/log.hpp"
#include "time/dt_control.hpp"

namespace uwx {

/// A non-finite value, an escaped particle or a collapsed time step: names the particle and the
/// step. Thrown on every rank alike (throw_agreed_state_error), so that the run stops everywhere
/// and rank 0 alone reports it.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The problem the ranks found (`local`: this rank's, empty if none; `severity`: which rank's to
/// report when several found one, the largest, then the lowest rank) as the same StateError on
/// every rank. Collective: no rank is left waiting in a collective for one that stopped.
inline void throw_agreed_state_error(const std::string& local, double severity, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  struct {
    double value;
    int rank;
  } mine{local.empty() ? -HUGE_VAL : severity, rank}, worst{};
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm);
  if (worst.value == -HUGE_VAL) return;
  std::string msg = hdf5::bcast_string(local, comm, worst.rank);
  if (size > 1) msg = fmt::format("rank {} of {}: {}", worst.rank, size, msg);
  throw StateError(msg);
}

/// Counters for the progress line and the benchmarks.
struct StageCounters {
  std::uint64_t evaluations = 0;       ///< force evaluations (two per step)
  std::uint64_t neighbour_visits = 0;  ///< (i, j) pairs within the support, summed over passes
  std::uint64_t wall_putbacks = 0;     ///< particles reflected back across a wall
  std::uint64_t migrated = 0;          ///< particles sent to another rank
  std::uint64_t rebalances = 0;        ///< ORB re-cuts after the first
};

/// Wall time split and halo size, for the run summary (not part of the state).
struct StageTimers {
  double exchange_seconds = 0.0;  ///< halo exchange and refresh, migration, rebalancing
  double compute_seconds = 0.0;   ///< ghosts, cell list, density, EOS, forces
  // The parts of compute_seconds (the benchmarks' breakdown per pass):
  double ghosts_cells_seconds = 0.0;  ///< mirror ghosts and the cell-list build
  double density_seconds = 0.0;       ///< density_pass
  double eos_seconds = 0.0;           ///< eos_pass
  double force_seconds = 0.0;         ///< mirror refresh and force_pass
  std::uint64_t halo_ghosts = 0;      ///< halo ghosts received, summed over evaluations
};

/// What the steps after a checkpoint depend on besides the owned particles (whose storage order
/// and sharing among ranks do not matter: neighbours are visited in key order on a global grid).
struct StageState {
  double t = 0.0;
  long step = 0;
  double first_dt = 0.0;   ///< dt of the first step: the dt-collapse guard compares with it
  double next_dt = 0.0;    ///< position Verlet: the dt of the next step (0: evaluate for it)
  StageCounters counters;  ///< totals over the ranks (evaluations, rebalances: per rank, equal)
};

template <int D>
Box<D> grown(const Box<D>& b, double by) {
  Box<D> g = b;
  g.lo.array() -= by;
  g.hi.array() += by;
  return g;
}

template <int D>
std::string format_vec(const Vec<D>& x) {
  std::ostringstream s;
  s.precision(6);
  s << "(";
  for (int d = 0; d < D; ++d) s << (d ? ", " : "") << x[d];
  s << ")";
  return s.str();
}

/// Calls f(x) for the lattice sites of a fill block (spacing dx, sites at the cell centres), x
/// fastest, then y, then z.
template <int D, class F>
void for_each_lattice_site(const FillConfig& fill, double dx, F&& f) {
  std::array<long, 3> n{1, 1, 1};
  for (int d = 0; d < D; ++d) n[d] = std::lround((fill.hi[d] - fill.lo[d]) / dx);  // >= 1
  const std::size_t count = static_cast<std::size_t>(n[0] * n[1] * n[2]);
  for (std::size_t k = 0; k < count; ++k) {
    std::array<long, 3> ijk{static_cast<long>(k % n[0]), static_cast<long>((k / n[0]) % n[1]),
                            static_cast<long>(k / (n[0] * n[1]))};
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = fill.lo[d] + (ijk[d] + 0.5) * dx;
    f(x);
  }
}

/// Calls f(x, material_index) for the lattice sites of the block fills of a case, block by block;
/// a site inside a sphere fill takes that fill's material (the last such sphere's).
template <int D, class F>
void for_each_case_site(const CaseConfig& cfg, F&& f) {
  for (const FillConfig& block : cfg.fill) {
    if (block.shape != FillShape::block) continue;
    for_each_lattice_site<D>(block, cfg.spacing, [&](const Vec<D>& x) {
      int mat = block.material_index;
      for (const FillConfig& s : cfg.fill)
        if (s.shape != FillShape::block &&
            (x - make_vec<D>(s.centre)).squaredNorm() < s.radius * s.radius)
          mat = s.material_index;
      f(x, mat);
    });
  }
}

/// The state for a checkpoint (collective: sums the per-rank counters).
inline StageState collect_stage_state(double t, long step, double first_dt,
                                      const StageCounters& counters, MPI_Comm comm) {
  StageState s;
  s.t = t;
  s.step = step;
  s.first_dt = first_dt;
  s.counters = counters;
  unsigned long long sums[3] = {counters.neighbour_visits, counters.wall_putbacks,
                                counters.migrated};
  MPI_Allreduce(MPI_IN_PLACE, sums, 3, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  s.counters.neighbour_visits = sums[0];
  s.counters.wall_putbacks = sums[1];
  s.counters.migrated = sums[2];
  return s;
}

/// Cut the domain for the owned particles of all ranks (equal weights; collective).
template <int D>
void partition_owned(Decomposition<D>& decomp, const ParticleSet<D>& ps) {
  decomp.partition(std::vector<Vec<D>>(ps.x.begin(), ps.x.begin() + ps.n_owned),
                   std::vector<double>(ps.n_owned, 1.0),
                   std::vector<std::uint64_t>(ps.id.begin(), ps.id.begin() + ps.n_owned));
}

/// Continue from a checkpoint: take `owned` (any share of the saved particles), the saved
/// state (totals on rank 0), cut the domain and send each particle to its owner (collective).
template <int D>
void restore_stage(ParticleSet<D>& ps, ParticleSet<D> owned, const StageState& state,
                   Decomposition<D>& decomp, double& t, long& step, double& first_dt,
                   StageCounters& counters, std::uint64_t& n_global, MPI_Comm comm) {
  ps = std::move(owned);
  ps.clear_ghosts();
  const unsigned long long n_local = ps.n_owned;
  unsigned long long n_all = 0;
  MPI_Allreduce(&n_local, &n_all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  n_global = n_all;
  t = state.t;
  step = state.step;
  first_dt = state.first_dt;
  // Totals on rank 0, so that the sums over the ranks in the summary stay right.
  counters = state.counters;
  if (decomp.rank() != 0)
    counters.neighbour_visits = counters.wall_putbacks = counters.migrated = 0;
  partition_owned(decomp, ps);
  decomp.migrate(ps);
}

/// Keep, of every rank's copy of all lattice sites, the sites in this rank's box (after rank
/// 0's copy cut the domain).
template <int D>
void keep_own_sites(Decomposition<D>& decomp, ParticleSet<D>& ps) {
  const bool root = decomp.rank() == 0;
  const std::size_t n_all = root ? ps.n_owned : 0;
  decomp.partition(std::vector<Vec<D>>(ps.x.begin(), ps.x.begin() + n_all),
                   std::vector<double>(n_all, 1.0),
                   std::vector<std::uint64_t>(ps.id.begin(), ps.id.begin() + n_all));
  if (decomp.size() > 1) {
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (decomp.owner(ps.x[i]) == decomp.rank()) keep.push_back(i);
    ps.permute_owned(keep);
    ps.resize(keep.size());
    ps.n_owned = keep.size();
  }
}

/// The ORB weights of the owned particles: the neighbour count of the last force pass
/// (`ParticleSet::cost`), or 1 each with OrbWeights::uniform and before the first pass (at the
/// start, after a restart). Collective.
template <int D>
std::vector<double> load_weights(const ParticleSet<D>& ps, OrbWeights mode, std::uint64_t n_global,
                                 MPI_Comm comm) {
  std::vector<double> w(ps.n_owned, 1.0);
  if (mode == OrbWeights::uniform) return w;
  unsigned long long counted = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) counted += ps.cost[i] > 0;
  MPI_Allreduce(MPI_IN_PLACE, &counted, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm);
  if (counted < n_global) return w;
  for (std::size_t i = 0; i < ps.n_owned; ++i) w[i] = double(ps.cost[i]);
  return w;
}

/// Migrate particles that left their box and, every `decomposition.rebalance_every` steps when
/// the load is uneven, re-cut the boxes (collective). A re-cut that could not get below the
/// threshold (the cuts lie between distinct coordinates) is not repeated until the load has
/// drifted 1 % further; `last_cut_imbalance` is the stage's record of that.
template <int D>
void migrate_and_rebalance(Decomposition<D>& decomp, ParticleSet<D>& ps, long step,
                           const CaseConfig& cfg, std::uint64_t n_global,
                           double& last_cut_imbalance, StageCounters& counters, StageTimers& timers,
                           MPI_Comm comm) {
  if (decomp.size() == 1) return;
  struct Timer {  // adds the time spent here to the exchange share
    double& total;
    double t0 = MPI_Wtime();
    ~Timer() { total += MPI_Wtime() - t0; }
  } timer{timers.exchange_seconds};
  counters.migrated += decomp.migrate(ps);
  if (step % cfg.rebalance_every != 0) return;
  const std::vector<double> w = load_weights(ps, cfg.orb_weights, n_global, comm);
  const double load = std::accumulate(w.begin(), w.end(), 0.0);
  if (!decomp.needs_rebalance(load)) return;
  const double before = decomp.imbalance(load);
  if (before <= 1.01 * last_cut_imbalance) return;
  decomp.partition(std::vector<Vec<D>>(ps.x.begin(), ps.x.begin() + ps.n_owned), w,
                   std::vector<std::uint64_t>(ps.id.begin(), ps.id.begin() + ps.n_owned));
  counters.migrated += decomp.migrate(ps);
  ++counters.rebalances;
  const std::vector<double> w_after = load_weights(ps, cfg.orb_weights, n_global, comm);
  last_cut_imbalance = decomp.imbalance(std::accumulate(w_after.begin(), w_after.end(), 0.0));
  log_line(comm,
           fmt::format("uwx: step {}: rebalanced the {} ranks (max/mean load {:.3f} -> {:.3f})",
                       step, decomp.size(), before, last_cut_imbalance));
}

/// The first owned particle with a non-finite state or outside the domain, as a message ("" if
/// none). `x_start` are the positions at the start of the step (named in the message).
template <int D>
std::string particle_state_problem(const ParticleSet<D>& ps, const std::vector<Vec<D>>& x_start,
                                   const Box<D>& domain, const MirrorWalls<D>& walls, long step,
                                   double t) {
  static const char* faces[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const char* bad = !ps.x[i].allFinite()        ? "position"
                      : !ps.v[i].allFinite()      ? "velocity"
                      : !std::isfinite(ps.rho[i]) ? "density"
                      : !std::isfinite(ps.p[i])   ? "pressure"
                      : !std::isfinite(ps.e[i])   ? "internal energy"
                                                  : nullptr;
    if (bad)
      return "step " + std::to_string(step) + " (t = " + std::to_string(t) + " s): particle id " +
             std::to_string(ps.id[i]) + " has a non-finite " + bad +
             " at x = " + format_vec<D>(x_start[i]) +
             " (the time step may be too large: lower time.cfl)";
    for (int d = 0; d < D; ++d)
      for (int s = 0; s < 2; ++s) {
        const bool out = s == 0 ? ps.x[i][d] < domain.lo[d] : ps.x[i][d] > domain.hi[d];
        if (out)
          return "step " + std::to_string(step) + " (t = " + std::to_string(t) +
                 " s): particle id " + std::to_string(ps.id[i]) +
                 (walls.has_wall(d, s) ? " escaped through the wall "
                                       : " left the domain through the open face ") +
                 faces[2 * d + s] + " at x = " + format_vec<D>(ps.x[i]);
      }
  }
  return "";
}

/// StateError on every rank when any rank's particles are in a bad state (collective).
template <int D>
void check_particles(const ParticleSet<D>& ps, const std::vector<Vec<D>>& x_start,
                     const Box<D>& domain, const MirrorWalls<D>& walls, long step, double t,
                     MPI_Comm comm) {
  throw_agreed_state_error(particle_state_problem(ps, x_start, domain, walls, step, t), 1.0, comm);
}

/// The dt-collapse error, naming the particle that sets the limit (largest c + |u| or |a| of all
/// ranks). dt is the same on every rank, so every rank comes here (collective).
template <int D>
[[noreturn]] void throw_dt_collapse(const ParticleSet<D>& ps, const std::vector<Vec<D>>& acc,
                                    double dt, const DtLimits& limits, long step, double t,
                                    double first_dt, MPI_Comm comm) {
  std::size_t worst = 0;
  double worst_val = -1;
  const bool acoustic = dt == limits.acoustic;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double val = acoustic ? ps.c[i] + ps.v[i].norm() : acc[i].norm();
    if (val > worst_val) {
      worst_val = val;
      worst = i;
    }
  }
  const std::string local = fmt::format(
      "step {} (t = {:.6g} s): the time step collapsed to {:.3g} s (first step "
      "{:.3g} s); particle id {} at x = {} has {} = {:.4g}; the run is unstable "
      "(try a smaller time.cfl or time.force_factor)",
      step, t, dt, first_dt, ps.n_owned ? ps.id[worst] : 0,
      ps.n_owned ? format_vec<D>(ps.x[worst]) : "-", acoustic ? "c + |u| [m/s]" : "|a| [m/s^2]",
      worst_val);
  throw_agreed_state_error(local, worst_val, comm);
  throw StateError(local);  // not reached: every rank's message is non-empty
}

}  // namespace uwx
