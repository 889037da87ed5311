#pragma once
// The bubble-stage solver: weakly compressible SPH in the Hu & Adams (2006) volume form
// (thesis §2.3, §2.4, §2.5.2). With one material it is the dam-break / hydrostatic solver; the
// multiphase issue adds the gas phase and interface terms to the same pair loop.
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bc/mirror_walls.hpp"
#include "core/particles.hpp"
#include "decomp/decomposition.hpp"
#include "diag/gauges.hpp"
#include "eos/bubble_eos.hpp"
#include "io/case_config.hpp"
#include "io/hdf5_writer.hpp"
#include "nbr/cell_list.hpp"
#include "nbr/neighbour_list.hpp"
#include "stage/stage_common.hpp"
#include "time/dt_control.hpp"
#include "time/predictor_corrector.hpp"

namespace uwx {

template <int D, class Kernel>
class BubbleStage {
 public:
  using KernelType = Kernel;
  static constexpr const char* stage_name = "bubble stage";

  BubbleStage(const CaseConfig& cfg, MPI_Comm comm);

  /// Fill the blocks of the case on the lattice and cut the domain among the ranks; each rank
  /// keeps the lattice sites in its box.
  void init_particles();

  /// The state for a checkpoint, with particles() [0, n_owned) (collective: sums the counters).
  StageState save_state() const;

  /// Continue from a checkpoint instead of init_particles(): `owned` is this rank's share of the
  /// saved particles (any share, no ghosts), `state` what save_state() gave. Cuts the domain for
  /// the particles of all ranks and sends each particle to its owner (collective). The steps that
  /// follow are bitwise those the saved run would have taken, on any number of ranks.
  void restore_state(ParticleSet<D> owned, const StageState& state);

  /// One step of time.scheme (the modified predictor-corrector by default, or position
  /// Verlet); returns the dt taken.
  double step();

  /// Evaluate density, pressure and accelerations at the current positions (public for tests).
  void evaluate();

  /// Pressure at the gauges from the last evaluation (collective; the same on every rank), and
  /// the time of that state: the corrector's evaluation at t - dt/2 after a step.
  GaugeReading read_pressure(const std::vector<GaugePoint>& gauges) const;
  /// Output fields besides those every stage writes: two-phase cases the smoothed gas fraction
  /// C_i = sum_gas V_j W_ij / sum_j V_j W_ij of the last evaluation's state (a contour C = 0.5
  /// in ParaView is the bubble surface; docs/input.md "Output files").
  ExtraFields output_fields() const;
  /// The registry's on-request fields this stage writes: none (h, e are constant here).
  static std::vector<std::string> requested_outputs() { return {}; }

  ParticleSet<D>& particles() { return ps_; }
  const ParticleSet<D>& particles() const { return ps_; }
  const std::vector<Vec<D>>& acceleration() const { return acc_; }
  /// Colour gradient grad C of the owned particles (surface tension on; C = 1 in the gas).
  const std::vector<Vec<D>>& colour_gradient() const { return grad_c_; }
  double time() const { return t_; }
  long steps() const { return step_; }
  const DtLimits& last_dt_limits() const { return dt_limits_; }
  const StageCounters& counters() const { return counters_; }
  const StageTimers& timers() const { return timers_; }
  const Decomposition<D>& decomposition() const { return decomp_; }
  std::uint64_t global_count() const { return n_global_; }
  /// Owned liquid particles whose pressure the cavitation cut-off set at the last evaluation.
  std::uint64_t cavitating_count() const { return cavitating_; }
  double h() const { return h_; }
  /// Estimate of the first time step (for --check), from the reference sound speeds.
  static DtLimits initial_dt_estimate(const CaseConfig& cfg);

 private:
  /// fill entry f (a sphere, liquid_pressure: rayleigh): the liquid around it starts in the
  /// pressure field of a bubble at rest; `tops` the blocks' corners highest against gravity.
  template <class SetState>
  void add_rayleigh_pressure(const FillConfig& f, const std::vector<std::size_t>& block,
                             const std::vector<Vec<D>>& tops, const SetState& set_state);
  void eos_pass();  ///< p and c of the owned particles from their density, with the cut-off
  void density_pass();
  void force_pass();
  template <ViscosityModel VM, bool Continuity, bool Interface, bool SurfaceTension>
  void force_pass_impl();
  void colour_gradient_pass();  ///< grad C and the unit normals (surface tension)
  DtLimits compute_dt() const;
  double step_predictor_corrector();
  double step_position_verlet();
  void reorder();
  void rebalance_if_needed();
  void check_state() const;
  [[noreturn]] void throw_dt_collapse(double dt) const;

  const CaseConfig& cfg_;
  MPI_Comm comm_;
  double h_, support_, eps2h2_;
  Kernel kernel_;
  Box<D> domain_, grid_box_;
  MirrorWalls<D> walls_;
  Decomposition<D> decomp_;
  std::vector<BubbleEos> eos_;  ///< per material (Tait or polytropic gas)
  std::vector<double> p_cut_;   ///< per material: the cavitation cut-off pressure (-inf: off)
  std::vector<double> eta_;
  Vec<D> gravity_;
  bool multiphase_;  ///< a liquid and a gas: interface sharpness force (2.33)
  double sigma_;     ///< surface tension coefficient (0: off)

  ParticleSet<D> ps_;
  CellList<D> cells_;
  NeighbourList<D> nbrs_;  ///< the summation density pass's neighbours, for the later passes
  std::vector<std::uint32_t> ghost_src_;
  std::vector<std::uint8_t> ghost_axes_;  ///< axes each mirror image was reflected across
  std::vector<Vec<D>> grad_c_;            ///< colour gradient of the owned particles
  std::vector<Vec<D>> normal_;            ///< unit interface normal (zero: none), owned + ghosts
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
  std::uint64_t cavitating_ = 0;     ///< owned particles cut off at the last evaluation
  double last_cut_imbalance_ = 0.0;  ///< max/mean load right after the last re-cut
};

}  // namespace uwx
