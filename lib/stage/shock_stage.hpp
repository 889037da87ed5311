#pragma once
// The shock-stage solver (thesis §2.3, §2.5.1, §3.2; docs/theory.md "Shock-stage equations"):
// compressible SPH with the JWL detonation products and Mie-Grueneisen water, the energy equation,
// Monaghan artificial viscosity and a variable smoothing length h = h0 (rho0/rho)^(1/D) with
// symmetric h_ij. The explosive (materials with eos: jwl) is detonated by a programmed burn from an
// initiation point at its detonation velocity, or all at once (constant-volume detonation).
//
// One step: migrate / rebalance, burn, then the modified predictor-corrector of BubbleStage with
// e advanced alongside v and rho. One evaluation: h from rho, the support from the largest h
// (cell size, halo range and mirror range follow it), halo, mirror ghosts, cell list, density
// (summation) or V = m/rho (continuity), the EOS pass (p, c per particle from its material), the
// halo/mirror refresh, then one gather pair loop for a_i, drho_i/dt and de_i/dt.
//
// In 1D, domain.geometry: cylindrical | spherical makes x the radius: the line mass of a particle
// follows m r^a = const, the divergence in the continuity and energy equations gains a u/r, and
// energy() and the transition weigh each particle by its shell (core/geometry.hpp).
#include <mpi.h>

#include <cstdint>
#include <string>
#include <vector>

#include "bc/mirror_walls.hpp"
#include "core/particles.hpp"
#include "decomp/decomposition.hpp"
#include "diag/gauges.hpp"
#include "eos/eos_table.hpp"
#include "io/case_config.hpp"
#include "io/hdf5_writer.hpp"
#include "kernel/kernel.hpp"
#include "nbr/cell_list.hpp"
#include "nbr/pair_block.hpp"
#include "phys/symmetric_kernel.hpp"
#include "stage/stage_common.hpp"
#include "stage/stage_core.hpp"
#include "time/dt_control.hpp"
#include "time/predictor_corrector.hpp"

namespace uwx {

/// Energy of the whole system (summed over the ranks). Detonation moves energy from the
/// unreleased chemical store into internal energy; total() is conserved.
struct EnergyBudget {
  double kinetic = 0.0;            ///< sum m |v|^2/2 [J (per m^(3-D))]
  double internal = 0.0;           ///< sum m e
  double chemical_released = 0.0;  ///< sum m e0 over burnt explosive particles
  double chemical_total = 0.0;     ///< sum m e0 over all explosive particles
  double total() const { return kinetic + internal + (chemical_total - chemical_released); }
};

template <int D, class Kernel>
class ShockStage : public StageCore<D, ShockStage<D, Kernel>> {
  using Core = StageCore<D, ShockStage>;
  friend Core;

 public:
  using KernelType = Kernel;
  static constexpr const char* stage_label = "[shock] ";  ///< the progress line's tag
  static constexpr const char* stage_name = "shock stage";

  ShockStage(const CaseConfig& cfg, MPI_Comm comm);

  /// Fill the blocks on the lattice (rho = rho0, e = 0, v = 0; the explosive unburnt, or burnt
  /// at once for detonation.mode: instantaneous) and cut the domain among the ranks.
  void init_particles();

  /// Collective.
  EnergyBudget energy() const;
  /// Pressure at the gauges from the last evaluation, and the time of that state (collective).
  GaugeReading read_pressure(const std::vector<GaugePoint>& gauges) const;
  /// Output fields besides those every stage writes: none computed here.
  ExtraFields output_fields() const { return {}; }
  /// The registry's on-request fields this stage writes: what it evolves per particle.
  std::vector<std::string> requested_outputs() const {
    return {"internal_energy", "smoothing_length", "sound_speed", "material"};
  }

  const std::vector<double>& energy_rate() const { return de_; }
  /// The shock stage's water (Mie-Grueneisen) has no cavitation cut-off: always 0.
  std::uint64_t cavitating_count() const { return 0; }
  /// Initial smoothing length h0 = h_over_spacing * spacing.
  double h() const { return cfg_.h(); }
  /// Largest smoothing length of the last evaluation (all ranks).
  double h_max() const { return h_max_; }
  static DtLimits initial_dt_estimate(const CaseConfig& cfg);

 private:
  using Core::acc_;
  using Core::cells_;
  using Core::cfg_;
  using Core::comm_;
  using Core::decomp_;
  using Core::drho_;
  using Core::eval_t_;
  using Core::gravity_;
  using Core::ps_;
  using Core::start_;
  using Core::t_;

  // The stage's hooks (stage/stage_core.hpp); the pair passes are flattened (for_each_owned).
  void begin_step() { burn(); }
  void prepare_evaluation();  ///< h from rho; the support, cells, mirrors and halo follow it
  [[gnu::flatten]] void density_pass();
  void eos_pass();
  void force_pass();
  DtLimits compute_dt() const;
  void save_step_start();
  void advance_extra(double frac_dt);  ///< e = e^n + frac_dt de/dt
  /// Line masses m_i = m_i^n (r_i^n / r_i)^a after a move (1D cylinder / sphere;
  /// core/geometry.hpp).
  void after_move();

  void burn();
  double burn_fraction(std::size_t i, const JwlEos& j) const;
  /// The pair loops' search radius for particle i (see h_near_).
  double query_radius(std::uint32_t i) const;
  /// The calling thread's PairBlock, filled with i's candidates within radius rq and their
  /// h_ij = (h_i + h_j)/2 in extra(0).
  [[gnu::always_inline]] inline PairBlock<D>& gather_block(std::uint32_t i, double rq) {
    PairBlock<D>& b = blocks_[thread_index()];
    typename PairBlock<D>::Writer fill(b);
    cells_.for_each_neighbour(
        ps_.x[i], rq * rq,
        [&](std::uint32_t j, const Vec<D>& xij, double r2) { fill.add(j, xij, r2); });
    fill.done();
    const double hi = ps_.h[i];
    double* hij = b.extra(0);
    for (std::size_t t = 0; t < b.size(); ++t) hij[t] = 0.5 * (hi + ps_.h[b.j(t)]);
    return b;
  }
  template <bool Continuity, bool Viscous, bool Curved>
  [[gnu::flatten]] void force_pass_impl();

  double kappa_;  ///< h = kappa (m/rho)^(1/D)
  double h_max_ = 0.0;
  SymmetricKernel<D, Kernel> kernel_;
  std::vector<Eos> eos_;
  std::vector<double> rho_cj_;  ///< CJ density per material (explosives; 0 otherwise)
  Vec<D> det_point_;
  Geometry geometry_ = Geometry::planar;  ///< 1D: slab, cylinder or sphere about x = 0

  std::vector<double> de_, phi_max_;
  /// Per particle of the cell list, the largest h in its cell's stencil (CellList::stencil_max).
  std::vector<double> h_near_;
  PairBlocks<D> blocks_;  ///< one neighbourhood a thread, its kernels evaluated at once
  std::vector<double> e_start_, m_start_;
};

// The skeleton of each solver is instantiated once, in shock_stage_<D>d.cpp.
extern template class StageCore<1, ShockStage<1, GaussianKernel<1>>>;
extern template class StageCore<1, ShockStage<1, WendlandC2Kernel<1>>>;
extern template class StageCore<1, ShockStage<1, CubicSplineKernel<1>>>;
extern template class StageCore<2, ShockStage<2, GaussianKernel<2>>>;
extern template class StageCore<2, ShockStage<2, WendlandC2Kernel<2>>>;
extern template class StageCore<2, ShockStage<2, CubicSplineKernel<2>>>;
extern template class StageCore<3, ShockStage<3, GaussianKernel<3>>>;
extern template class StageCore<3, ShockStage<3, WendlandC2Kernel<3>>>;
extern template class StageCore<3, ShockStage<3, CubicSplineKernel<3>>>;

}  // namespace uwx
