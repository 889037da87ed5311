#pragma once
// The state and the step skeleton every SPH stage shares (docs/architecture.md "One step"):
//
//   step:      migrate / rebalance -> refine -> reorder (every time.reorder_every steps) ->
//   begin_step
//              -> the integrator (predictor-corrector, or position Verlet)
//   evaluate:  prepare_evaluation -> halo exchange -> mirror ghosts -> cell list -> density_pass
//              -> eos_pass -> halo and mirror refresh -> force_pass
//
// A stage derives from StageCore<D, Stage> (CRTP) and supplies its physics as the hooks
// density_pass, eos_pass, force_pass and compute_dt, and where it needs them begin_step (the
// burn), refine (split and merge, after the migration), prepare_evaluation (a variable h),
// save_step_start / advance_extra (fields integrated beside x, v and rho) and after_move; the
// others default to nothing. Pair loops go through for_each_owned, which owns the loop order (the
// cell list's, so the same bits on any number of ranks) and the neighbour counting.
#include <mpi.h>

#include <cstdint>
#include <utility>
#include <vector>

#include "bc/mirror_walls.hpp"
#include "core/particles.hpp"
#include "core/threads.hpp"
#include "decomp/decomposition.hpp"
#include "io/case_config.hpp"
#include "nbr/cell_list.hpp"
#include "stage/stage_common.hpp"
#include "time/dt_control.hpp"
#include "time/predictor_corrector.hpp"

namespace uwx {

template <int D, class Stage>
class StageCore {
 public:
  /// The state for a checkpoint, with particles() [0, n_owned) (collective: sums the counters).
  StageState save_state() const;

  /// Continue from a checkpoint instead of init_particles(): `owned` is this rank's share of the
  /// saved particles (any share, no ghosts), `state` what save_state() gave. Cuts the domain for
  /// the particles of all ranks and sends each particle to its owner (collective). The steps that
  /// follow are bitwise those the saved run would have taken, on any number of ranks.
  void restore_state(ParticleSet<D> owned, const StageState& state);

  /// One step of time.scheme; returns the dt taken.
  double step();

  /// Density, pressure and the rates at the current positions (public for tests).
  void evaluate();

  ParticleSet<D>& particles() { return ps_; }
  const ParticleSet<D>& particles() const { return ps_; }
  const std::vector<Vec<D>>& acceleration() const { return acc_; }
  double time() const { return t_; }
  long steps() const { return step_; }
  const DtLimits& last_dt_limits() const { return dt_limits_; }
  const StageCounters& counters() const { return counters_; }
  const StageTimers& timers() const { return timers_; }
  const Decomposition<D>& decomposition() const { return decomp_; }
  std::uint64_t global_count() const { return n_global_; }

 protected:
  /// `support`: the kernel support of the first evaluation. The halo range is the support plus
  /// the farthest a particle moves between migrations (one step: dt |u| <= cfl h).
  StageCore(const CaseConfig& cfg, MPI_Comm comm, double support)
      : cfg_(cfg),
        comm_(comm),
        support_(support),
        domain_{make_vec<D>(cfg.lo), make_vec<D>(cfg.hi)},
        grid_box_(grown(domain_, support)),
        walls_(domain_, cfg.walls, support),
        decomp_(domain_, support + cfg.cfl * cfg.h(), cfg.rebalance_threshold, comm),
        gravity_(make_vec<D>(cfg.gravity)) {}

  // The hooks a stage may leave out.
  void refine() {}
  void begin_step() {}
  void prepare_evaluation() {}
  void save_step_start() {}
  void advance_extra(double /*frac_dt*/) {}
  void after_move() {}

  /// f(i) for the owned particles i in the cell list's order; f returns the neighbours it
  /// visited, which the counters sum. A pass that calls it is declared [[gnu::flatten]], so that
  /// the loop, f and f's pair loop are compiled as one loop body, as a hand-written loop is: GCC 12
  /// otherwise calls f per particle, and the 3D dam break's force pass runs 7 % slower.
  /// On several threads (core/threads.hpp) the particles are dealt out in blocks; f(i) writes
  /// i's results only, so each is the same whichever thread computes it.
  template <class F>
  void for_each_owned(F&& f) {
    const std::size_t n = ps_.n_owned;
    const std::vector<std::uint32_t>& order = cells_.sorted();
    std::uint64_t visits = 0;
    const int threads = pair_loop_threads();
    if (threads == 1) {
      for (const std::uint32_t i : order)
        if (i < n) visits += f(i);
    } else {
      const std::size_t m = order.size();
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64) reduction(+ : visits)
      for (std::size_t k = 0; k < m; ++k)
        if (order[k] < n) visits += f(order[k]);
    }
    counters_.neighbour_visits += visits;
  }

  /// for_each_owned that also records each particle's visits + `self` as its ORB weight.
  template <class F>
  void for_each_owned_costed(F&& f, std::uint32_t self) {
    for_each_owned([&](std::uint32_t i) {
      const std::uint64_t visits = f(i);
      ps_.cost[i] = static_cast<std::uint32_t>(visits) + self;
      return visits;
    });
  }

  /// A new kernel support (a variable h): the cell grid, the mirror range and the halo range
  /// (`halo_range`) follow it.
  void set_support(double support, double halo_range) {
    support_ = support;
    grid_box_ = grown(domain_, support_);
    walls_ = MirrorWalls<D>(domain_, cfg_.walls, support_);
    decomp_.set_range(halo_range);
  }

  /// After init_particles made every lattice site on every rank: cut the domain and keep this
  /// rank's sites.
  void keep_own_sites() {
    ps_.n_owned = ps_.size();
    n_global_ = ps_.n_owned;
    uwx::keep_own_sites(decomp_, ps_);
  }

  const CaseConfig& cfg_;
  MPI_Comm comm_;
  double support_;
  Box<D> domain_, grid_box_;
  MirrorWalls<D> walls_;
  Decomposition<D> decomp_;
  Vec<D> gravity_;

  ParticleSet<D> ps_;
  CellList<D> cells_;
  std::vector<std::uint32_t> ghost_src_;
  std::vector<std::uint8_t> ghost_axes_;  ///< axes each mirror image was reflected across
  std::vector<Vec<D>> acc_;
  std::vector<double> drho_;
  StepStart<D> start_;

  double t_ = 0.0;
  double eval_t_ = 0.0;  ///< time of the state of the last evaluation
  double first_dt_ = 0.0;
  double next_dt_ = 0.0;  ///< position Verlet: dt for the next step, from the last evaluation
  long step_ = 0;
  DtLimits dt_limits_;
  StageCounters counters_;
  StageTimers timers_;
  std::uint64_t n_global_ = 0;
  double last_cut_imbalance_ = 0.0;  ///< max/mean load right after the last re-cut

 private:
  Stage& stage() {
    return static_cast<Stage&>(*this);
  }

  void reorder();

  void check_dt(double dt) const {
    if (!(dt >= 1e-4 * first_dt_))
      throw_dt_collapse(ps_, acc_, dt, dt_limits_, step_, t_, first_dt_, comm_);
  }

  /// x, v (and rho, and the stage's own fields) from the step's start by frac_dt, then the walls.
  void advance(double frac_dt);

  double step_predictor_corrector();

  double step_position_verlet();
};

// The skeleton, out of the class so that a stage instantiates it once, in its own .cpp
// (`extern template` in its header).

template <int D, class Stage>
StageState StageCore<D, Stage>::save_state() const {
  StageState s = collect_stage_state(t_, step_, first_dt_, counters_, comm_);
  s.next_dt = next_dt_;
  return s;
}

template <int D, class Stage>
void StageCore<D, Stage>::restore_state(ParticleSet<D> owned, const StageState& state) {
  restore_stage(ps_, std::move(owned), state, decomp_, t_, step_, first_dt_, counters_, n_global_,
                comm_);
  next_dt_ = state.next_dt;
  eval_t_ = t_;
}

template <int D, class Stage>
double StageCore<D, Stage>::step() {
  migrate_and_rebalance(decomp_, ps_, step_, cfg_, n_global_, last_cut_imbalance_, counters_,
                        timers_, comm_);
  stage().refine();
  if (step_ % cfg_.reorder_every == 0) reorder();
  stage().begin_step();
  return cfg_.scheme == TimeScheme::position_verlet ? step_position_verlet()
                                                    : step_predictor_corrector();
}

template <int D, class Stage>
void StageCore<D, Stage>::evaluate() {
  const double t0 = MPI_Wtime();
  ps_.clear_ghosts();
  stage().prepare_evaluation();
  decomp_.halo().exchange(ps_, comm_);  // foreign particles near this rank's box
  timers_.halo_ghosts += decomp_.halo().ghost_count();
  const double t1 = MPI_Wtime();
  walls_.make_ghosts(ps_, ghost_src_, &ghost_axes_);  // images of owned and halo particles
  cells_.build(ps_.x, ps_.key, ps_.size(), grid_box_, support_);
  const double t_cells = MPI_Wtime();
  stage().density_pass();
  const double t_density = MPI_Wtime();
  stage().eos_pass();
  const double t2 = MPI_Wtime();
  decomp_.halo().refresh(ps_, comm_);
  const double t3 = MPI_Wtime();
  walls_.refresh(ps_, ghost_src_);
  stage().force_pass();
  const double t4 = MPI_Wtime();
  ++counters_.evaluations;
  timers_.exchange_seconds += (t1 - t0) + (t3 - t2);
  timers_.compute_seconds += (t2 - t1) + (t4 - t3);
  timers_.ghosts_cells_seconds += t_cells - t1;
  timers_.density_seconds += t_density - t_cells;
  timers_.eos_seconds += t2 - t_density;
  timers_.force_seconds += t4 - t3;
}

template <int D, class Stage>
void StageCore<D, Stage>::reorder() {
  ps_.clear_ghosts();
  cells_.build(ps_.x, ps_.key, ps_.size(), grid_box_, support_);
  ps_.permute_owned(cells_.sorted());
}

template <int D, class Stage>
void StageCore<D, Stage>::advance(double frac_dt) {
  advance_from_start(ps_, start_, acc_, drho_, cfg_.density == DensityModel::continuity, frac_dt);
  stage().advance_extra(frac_dt);
  counters_.wall_putbacks += walls_.enforce(ps_);
  stage().after_move();
}

template <int D, class Stage>
double StageCore<D, Stage>::step_predictor_corrector() {
  eval_t_ = t_;
  evaluate();  // density, pressure and a^n at x^n
  dt_limits_ = stage().compute_dt();
  const double dt = dt_limits_.dt();
  if (step_ == 0) first_dt_ = dt;
  check_dt(dt);
  start_.save(ps_);
  stage().save_step_start();
  advance(0.5 * dt);  // thesis eq. 2.34
  eval_t_ = t_ + 0.5 * dt;
  evaluate();   // at x^{n+1/2}
  advance(dt);  // thesis eq. 2.35
  t_ += dt;
  ++step_;
  check_particles(ps_, start_.x, domain_, walls_, step_, t_, comm_);
  return dt;
}

template <int D, class Stage>
double StageCore<D, Stage>::step_position_verlet() {
  // Drift-kick-drift (position Verlet, Hairer, Lubich & Wanner 2003 eq. I.1.17 with the roles
  // of x and v as there): x* = x^n + dt/2 v^n, v^{n+1} = v^n + dt a(x*, v^n),
  // x^{n+1} = x* + dt/2 v^{n+1}. One evaluation per step; the summation density follows x*;
  // the viscous terms see v^n (first order in them only). dt comes from the last evaluation's
  // c, |a| and the current |u|; the first step evaluates at x^n for it.
  if (!(next_dt_ > 0)) {
    eval_t_ = t_;
    evaluate();
    next_dt_ = stage().compute_dt().dt();
  }
  const double dt = next_dt_;
  if (step_ == 0) first_dt_ = dt;
  check_dt(dt);
  start_.save(ps_);
  const std::size_t n = ps_.n_owned;
  for (std::size_t i = 0; i < n; ++i) ps_.x[i] += (0.5 * dt) * ps_.v[i];
  counters_.wall_putbacks += walls_.enforce(ps_);
  stage().after_move();
  eval_t_ = t_ + 0.5 * dt;
  evaluate();  // at x*
  for (std::size_t i = 0; i < n; ++i) {
    ps_.v[i] += dt * acc_[i];
    ps_.x[i] += (0.5 * dt) * ps_.v[i];
  }
  counters_.wall_putbacks += walls_.enforce(ps_);
  stage().after_move();
  dt_limits_ = stage().compute_dt();
  next_dt_ = dt_limits_.dt();
  t_ += dt;
  ++step_;
  check_particles(ps_, start_.x, domain_, walls_, step_, t_, comm_);
  return dt;
}

}  // namespace uwx
