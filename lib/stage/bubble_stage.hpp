#pragma once
// The bubble-stage solver: weakly compressible SPH in the Hu & Adams (2006) volume form
// (thesis §2.3, §2.4, §2.5.2). With one material it is the dam-break / hydrostatic solver; a
// liquid-gas case adds the gas phase and the interface terms to the same pair loop
// (docs/theory.md "Two phases").
#include <mpi.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "adapt/refine_pass.hpp"
#include "adapt/refinement.hpp"
#include "bc/mirror_walls.hpp"
#include "core/particles.hpp"
#include "decomp/decomposition.hpp"
#include "diag/gauges.hpp"
#include "eos/eos_table.hpp"
#include "io/case_config.hpp"
#include "io/hdf5_writer.hpp"
#include "kernel/kernel.hpp"
#include "nbr/cell_list.hpp"
#include "nbr/level_cells.hpp"
#include "nbr/neighbour_list.hpp"
#include "nbr/pair_block.hpp"
#include "phys/symmetric_kernel.hpp"
#include "stage/stage_common.hpp"
#include "stage/stage_core.hpp"
#include "time/dt_control.hpp"
#include "time/predictor_corrector.hpp"

namespace uwx {

/// Energy of the bubble stage's system (summed over the ranks; energy.csv): with barotropic
/// materials the pressure work is stored in each particle's e(rho) (TaitEos::energy,
/// PolytropicGasEos::energy), so total() changes only by the viscous dissipation, the merges'
/// kinetic-energy change and the time integration's error [J (per m^(3-D))].
struct BubbleEnergy {
  double liquid_kinetic = 0.0;      ///< sum over the liquid of m |v|^2/2
  double gas_kinetic = 0.0;         ///< sum over the gas of m |v|^2/2
  double gas_internal = 0.0;        ///< sum over the gas of m e(rho)
  double liquid_compression = 0.0;  ///< sum over the liquid of m e(rho), 0 at rho0
  double potential = 0.0;           ///< -sum m g.x
  double total() const {
    return liquid_kinetic + gas_kinetic + gas_internal + liquid_compression + potential;
  }
};

template <int D, class Kernel>
class BubbleStage : public StageCore<D, BubbleStage<D, Kernel>> {
  using Core = StageCore<D, BubbleStage>;
  friend Core;

 public:
  using KernelType = Kernel;
  static constexpr const char* stage_label = "[bubble]";  ///< the progress line's tag
  static constexpr const char* stage_name = "bubble stage";

  BubbleStage(const CaseConfig& cfg, MPI_Comm comm);

  /// Fill the blocks of the case on the lattice and cut the domain among the ranks; each rank
  /// keeps the lattice sites in its box.
  void init_particles();

  /// Pressure at the gauges from the last evaluation (collective; the same on every rank), and
  /// the time of that state: the corrector's evaluation at t - dt/2 after a step.
  GaugeReading read_pressure(const std::vector<GaugePoint>& gauges) const;
  /// Output fields besides those every stage writes: two-phase cases the smoothed gas fraction
  /// C_i = sum_gas V_j W_ij / sum_j V_j W_ij of the last evaluation's state (a contour C = 0.5
  /// in ParaView is the bubble surface; docs/input.md "Output files").
  ExtraFields output_fields() const;
  /// The registry's on-request fields this stage writes: h where it varies (refinement).
  std::vector<std::string> requested_outputs() const {
    return variable_ ? std::vector<std::string>{"smoothing_length"} : std::vector<std::string>{};
  }

  /// Colour gradient grad C of the owned particles (surface tension on; C = 1 in the gas).
  const std::vector<Vec<D>>& colour_gradient() const { return grad_c_; }
  /// The energy budget of the current state (collective).
  BubbleEnergy energy() const;
  /// Owned liquid particles whose pressure the cavitation cut-off set at the last evaluation.
  std::uint64_t cavitating_count() const { return cavitating_; }
  double h() const { return h_; }
  /// Refinement on: each particle has its own h (below), and particles split and merge.
  bool variable_h() const { return variable_; }
  /// Splits, merges and their kinetic-energy change since the start of the run (a restart
  /// continues the checkpoint's).
  const adapt::RefineCounts& refinement_counts() const { return refined_; }
  void set_refinement_counts(const adapt::RefineCounts& c) { refined_ = c; }
  /// Estimate of the first time step (for --check), from the reference sound speeds.
  static DtLimits initial_dt_estimate(const CaseConfig& cfg);

 private:
  using Core::acc_;
  using Core::cells_;
  using Core::cfg_;
  using Core::comm_;
  using Core::counters_;
  using Core::decomp_;
  using Core::drho_;
  using Core::eval_t_;
  using Core::gravity_;
  using Core::n_global_;
  using Core::ps_;

  /// fill entry f (a sphere, liquid_pressure: rayleigh): the liquid around it starts in the
  /// pressure field of a bubble at rest; `tops` the blocks' corners highest against gravity.
  template <class SetState>
  void add_rayleigh_pressure(const FillConfig& f, const std::vector<std::size_t>& block,
                             const std::vector<Vec<D>>& tops, const SetState& set_state);
  /// fill entry f with a profile (charge.bubble_start: transition): its gas and the liquid of
  /// the block around it start in the profile's radial state, averaged over each particle.
  template <class SetState>
  void add_profile_state(const FillConfig& f, const std::vector<std::size_t>& block,
                         const SetState& set_state);
  /// The fill block that holds point c (cfg_.fill.size(): none).
  std::size_t block_holding(const std::array<double, 3>& c) const;
  // The stage's hooks (stage/stage_core.hpp); the pair passes are flattened (for_each_owned).
  double lattice_volume() const;  ///< volume of a level-0 particle at rest
  /// The fill of init_particles, the sites with ids in `split` (sorted) refined as well.
  void fill_particles(const std::vector<std::uint64_t>& split);
  void refine();                      ///< refinement on: split and merge (adapt/refine_pass.hpp)
  adapt::RefineCounts refine_pass();  ///< one pass of refine(), counted
  void save_step_start() { advances_ = 0; }
  void advance_extra(double frac_dt);  ///< refinement on: the shift after the corrector
  void prepare_evaluation();           ///< refinement on: h from the volume, the support follows it
  [[gnu::flatten]] void density_pass();
  /// sigma_a's term for neighbour b at x_ab = x_a - x_b, over the lattice of a's level
  /// (adapt/level_lattice.hpp), and its gradient with respect to x_a.
  double lattice_w(std::uint32_t a, std::uint32_t b, const Vec<D>& x_ab) const;
  Vec<D> lattice_gradient(std::uint32_t a, std::uint32_t b, const Vec<D>& x_ab) const;
  /// How far past K h_i the summation density reaches for another level's lattice sites, in
  /// units of the larger h: sqrt(D)/2 spacings bound their offsets (adapt/level_lattice.hpp).
  double reach_slack() const {
    return variable_ && cfg_.density == DensityModel::summation
               ? 0.5 * std::sqrt(static_cast<double>(D)) / cfg_.h_over_spacing
               : 0.0;
  }
  template <bool Variable>
  [[gnu::flatten]] void summation_pass();  ///< sigma_i, V_i, rho_i and the neighbour list
  void eos_pass();  ///< p and c of the owned particles from their density, with the cut-off
  void force_pass();
  DtLimits compute_dt() const;

  template <ViscosityModel VM, bool Continuity, bool Interface, bool SurfaceTension, bool Variable>
  [[gnu::flatten]] void force_pass_impl();
  template <bool Variable>
  [[gnu::flatten]] void colour_gradient_pass();  ///< grad C and the unit normals (surface tension)

  double h_, eps2h2_;
  Kernel kernel_;
  std::vector<Kernel> level_kernel_;  ///< the kernel of each level's h (refinement)
  std::vector<Eos> eos_;              ///< per material (Tait or polytropic gas)
  std::vector<double> p_cut_;         ///< per material: the cavitation cut-off pressure (-inf: off)
  std::vector<double> eta_;
  bool multiphase_;  ///< a liquid and a gas: interface sharpness force (2.33)
  double sigma_;     ///< surface tension coefficient (0: off)

  NeighbourList<D> nbrs_;         ///< the summation density pass's neighbours, for the later passes
  PairBlocks<D> blocks_;          ///< one neighbourhood a thread, its kernels evaluated at once
  std::vector<Vec<D>> grad_c_;    ///< colour gradient of the owned particles
  std::vector<Vec<D>> normal_;    ///< unit interface normal (zero: none), owned + ghosts
  std::uint64_t cavitating_ = 0;  ///< owned particles cut off at the last evaluation

  // Refinement (variable h): h_i = h_0 / 2^L_i, the pairs of two levels with h_ij
  // (phys/symmetric_kernel.hpp).
  bool variable_;
  SymmetricKernel<D, Kernel> vkernel_;
  double h_min_ = 0.0;  ///< smallest h of the last evaluation (all ranks)
  std::array<double, LevelCells<D>::kBands> band_h_{};
  LevelCells<D> lcells_;
  adapt::RefineRule<D> rule_;
  adapt::RefineCounts refined_;
  std::vector<Vec<D>> x_eval_;  ///< owned positions of the last evaluation (output fields)
  std::vector<Vec<D>> shift_;   ///< the shift of the mixed-level particles (force_pass_impl)
  /// Shift coefficient per step: 0.05 and 0.3 leave more noise in a tank at rest, 0 lets the
  /// level interface come apart.
  static constexpr double kShift = 0.02;
  int advances_ = 0;
};

// The skeleton of each solver is instantiated once, in bubble_stage_<D>d.cpp.
extern template class StageCore<1, BubbleStage<1, GaussianKernel<1>>>;
extern template class StageCore<1, BubbleStage<1, WendlandC2Kernel<1>>>;
extern template class StageCore<1, BubbleStage<1, CubicSplineKernel<1>>>;
extern template class StageCore<2, BubbleStage<2, GaussianKernel<2>>>;
extern template class StageCore<2, BubbleStage<2, WendlandC2Kernel<2>>>;
extern template class StageCore<2, BubbleStage<2, CubicSplineKernel<2>>>;
extern template class StageCore<3, BubbleStage<3, GaussianKernel<3>>>;
extern template class StageCore<3, BubbleStage<3, WendlandC2Kernel<3>>>;
extern template class StageCore<3, BubbleStage<3, CubicSplineKernel<3>>>;

}  // namespace uwx
