#pragma once
// The definitions of BubbleStage (stage/bubble_stage.hpp), included by bubble_stage_<D>d.cpp, which
// instantiate them for one dimension each (they compile in parallel).
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <variant>

#include "adapt/level_lattice.hpp"
#include "bubble/radial_profile.hpp"
#include "core/dispatch.hpp"
#include "eos/cavitation.hpp"
#include "io/config_error.hpp"
#include "io/format_double.hpp"
#include "io/log.hpp"
#include "kernel/kernel.hpp"
#include "kernel/kernel_batch.hpp"
#include "kernel/lattice_sum.hpp"
#include "phys/continuity.hpp"
#include "phys/interface.hpp"
#include "phys/momentum.hpp"
#include "phys/surface_tension.hpp"
#include "phys/viscosity.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

template <>
struct Alternatives<ViscosityModel> {
  static constexpr std::array values{ViscosityModel::hu_adams, ViscosityModel::monaghan,
                                     ViscosityModel::none};
};

template <int D, class Kernel>
BubbleStage<D, Kernel>::BubbleStage(const CaseConfig& cfg, MPI_Comm comm)
    : Core(cfg, comm, Kernel::support * cfg.h()),
      h_(cfg.h()),
      eps2h2_(cfg.av_epsilon * cfg.av_epsilon * cfg.h() * cfg.h()),
      kernel_(cfg.h()),
      multiphase_(cfg.multiphase()),
      sigma_(cfg.surface_tension),
      variable_(cfg.refinement.enabled) {
  for (const auto& m : cfg.materials) {
    eos_.push_back(m.eos_model());
    p_cut_.push_back(m.cavitation_pressure);
    eta_.push_back(m.dynamic_viscosity);
  }
  if (variable_) {
    // A particle of level L has h_0 / 2^L (prepare_evaluation) and that level's kernel.
    rule_ = {&cfg_.refinement, lattice_volume(), cfg_.spacing, adapt::level_reach<D>(cfg_),
             Kernel::support * h_};
    for (int l = 0; l <= adapt::kMaxLevel; ++l) level_kernel_.emplace_back(std::ldexp(h_, -l));
  }
}

template <int D, class Kernel>
double BubbleStage<D, Kernel>::lattice_volume() const {
  // Summation density: the volume 1/sigma of a lattice particle, so that the first density pass
  // returns the EOS density of the initial pressure (kernel/lattice_sum.hpp).
  if (cfg_.density == DensityModel::summation)
    return 1.0 / lattice_number_density<D>(kernel_, cfg_.spacing);
  double v = 1.0;
  for (int d = 0; d < D; ++d) v *= cfg_.spacing;
  return v;
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::init_particles() {
  fill_particles({});
  if (!variable_ || !cfg_.refinement.at_interface.enabled) return;
  // The interface's refinement needs the phases, which the circles and spheres set last, so the
  // passes of the run refine the filled particles (a pass a level), and the particles are then
  // filled again, refined where the passes split them: each child takes the phase and state of
  // its own position, and the interface keeps the fine lattice's shape, not the coarse one's.
  for (int l = 0; l <= cfg_.refinement.max_level; ++l)
    if (refine_pass().splits == 0) break;
  std::vector<std::uint64_t> split;
  for (std::size_t i = 0; i < ps_.n_owned; ++i)
    for (std::uint64_t id = ps_.id[i]; adapt::level_of(id) > 0;) {
      id = adapt::parent_id(id);
      split.push_back(id);
    }
  split = adapt::gather_all(split, comm_);
  std::sort(split.begin(), split.end());
  split.erase(std::unique(split.begin(), split.end()), split.end());
  ps_.clear_ghosts();
  ps_.n_owned = 0;
  ps_.resize(0);
  fill_particles(split);
  for (int l = 0; l <= cfg_.refinement.max_level; ++l)
    if (refine_pass().splits == 0) break;
  refined_ = {};  // the run's splits and merges, as with the regions' refinement at the start
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::fill_particles(const std::vector<std::uint64_t>& split) {
  const auto split_also = [&split](std::uint64_t id) {
    return std::binary_search(split.begin(), split.end(), id);
  };
  const double dx = cfg_.spacing;
  const double cell_volume = lattice_volume();
  std::uint64_t next_id = 0;
  // Per particle: the fill block it was made by, and the block's highest corner against gravity.
  std::vector<std::size_t> block;
  std::vector<Vec<D>> tops(cfg_.fill.size(), Vec<D>::Zero());
  const auto set_state = [&](std::size_t i, int mat, double p_h) {
    const Eos& eos = eos_[mat];
    ps_.p[i] = p_h + reference_state_pressure(eos);
    ps_.rho[i] = density_at(eos, ps_.p[i]);
    ps_.m[i] = ps_.rho[i] * ps_.vol[i];
    ps_.c[i] = evaluate_eos(eos, ps_.rho[i], 0.0).c;
    ps_.phase[i] = static_cast<std::uint8_t>(
        cfg_.materials[mat].phase == MaterialPhase::gas ? Phase::gas : Phase::water);
    ps_.mat[i] = static_cast<std::uint8_t>(mat);
  };
  for (std::size_t b = 0; b < cfg_.fill.size(); ++b) {
    const FillConfig& f = cfg_.fill[b];
    if (f.shape != FillShape::block) {
      // A circle/sphere re-assigns the particles of the earlier blocks inside it. Its pressure
      // above its EOS's reference state, with its own hydrostatic gradient about the centre:
      // `equilibrium`, a bubble at rest in balance, adds the block's hydrostatic pressure at the
      // centre and the Laplace jump (D-1) sigma/R where the phase changes; `absolute`, an
      // explosion bubble at its maximum radius, keeps its gas law's absolute pressure P(Rmax)
      // (thesis eq. 2.43), far below the liquid's P_atm + rho g D: the head is the liquid's only.
      const Vec<D> centre = make_vec<D>(f.centre);
      const MaterialConfig& mat = cfg_.materials[f.material_index];
      const bool equilibrium = f.inner_pressure == InnerPressure::equilibrium;
      for (std::size_t i = 0; i < ps_.size(); ++i) {
        if ((ps_.x[i] - centre).squaredNorm() >= f.radius * f.radius) continue;
        const FillConfig& fb = cfg_.fill[block[i]];
        const MaterialConfig& around = cfg_.materials[fb.material_index];
        const bool hydrostatic = fb.initial_pressure == InitialPressure::hydrostatic;
        const double own = hydrostatic ? mat.density * gravity_.dot(ps_.x[i] - centre) : 0.0;
        double p_h = own;
        if (equilibrium) {
          if (hydrostatic) p_h = around.density * gravity_.dot(centre - tops[block[i]]) + own;
          if (mat.phase != around.phase) p_h += (D - 1) * cfg_.surface_tension / f.radius;
        }
        set_state(i, f.material_index, p_h);
      }
      if (f.rayleigh_pressure) add_rayleigh_pressure(f, block, tops, set_state);
      if (f.profile) add_profile_state(f, block, set_state);
      continue;
    }
    // Hydrostatic start: p = rho0 g.(x - x_top), x_top the block corner highest against gravity.
    Vec<D> top = make_vec<D>(f.lo);
    for (int d = 0; d < D; ++d)
      if (gravity_[d] < 0) top[d] = f.hi[d];
    tops[b] = top;
    const double rho0 = reference_density(eos_[f.material_index]);
    for_each_lattice_site<D>(f, dx, [&](const Vec<D>& site) {
      const auto add = [&](const Vec<D>& x, std::uint64_t id, int level) {
        const double p_h =
            f.initial_pressure == InitialPressure::hydrostatic ? rho0 * gravity_.dot(x - top) : 0.0;
        const std::size_t i = ps_.size();
        ps_.resize(i + 1);
        block.push_back(b);
        ps_.x[i] = x;
        ps_.vol[i] = std::ldexp(cell_volume, -D * level);  // a power of two: exact
        set_state(i, f.material_index, p_h);
        ps_.h[i] = std::ldexp(h_, -level);
        ps_.id[i] = id;
        ps_.key[i] = id * 32;
      };
      // Refinement: the site's descendants at the level its place asks for, each with the
      // state of its own position.
      if (variable_)
        rule_.for_each_initial_particle(site, next_id, dx, cell_volume, add, split_also);
      else
        add(site, next_id, 0);
      ++next_id;
    });
    if (next_id > adapt::kMaxRoot) throw std::runtime_error("more than 2^32 lattice sites");
  }
  // Every rank made every site; rank 0's copy cuts the domain (equal weights), then each rank
  // keeps the sites in its own box.
  this->keep_own_sites();
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::refine() {
  if (!variable_ || this->step_ % cfg_.refinement.every != 0) return;
  refine_pass();
}

template <int D, class Kernel>
adapt::RefineCounts BubbleStage<D, Kernel>::refine_pass() {
  const adapt::RefineCounts c = adapt::refine_particles<D>(ps_, decomp_, rule_, comm_);
  this->counters_.wall_putbacks += this->walls_.enforce(ps_);  // children by a wall
  refined_.splits += c.splits;
  refined_.merges += c.merges;
  refined_.merge_dke += c.merge_dke;
  n_global_ += (c.splits - c.merges) * (adapt::kChildren<D> - 1);
  return c;
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::advance_extra(double) {
  if (!variable_ || ++advances_ != 2) return;
  for (std::size_t i = 0; i < ps_.n_owned; ++i) ps_.x[i] += shift_[i];
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::prepare_evaluation() {
  if (!variable_) return;
  // h_i = h_0 / 2^L_i = kappa V_L^(1/D), the smoothing length of the particle's level L_i: the
  // volume criterion keeps V_i within [merge, split] V_L (adapt/refinement.hpp), and the number
  // density needs the kernels of the two sides of a gas-liquid interface alike, as in the
  // uniform scheme, where a compressed gas keeps h (a gas compressed 1000 times would have h/10
  // with h ~ V_i^(1/D) and sample the liquid next to it with a tenth of its kernel).
  double local[2] = {0.0, 0.0};  // max h, max 1/h
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    ps_.h[i] = std::ldexp(h_, -adapt::level_of(ps_.id[i]));
    local[0] = std::max(local[0], ps_.h[i]);
    local[1] = std::max(local[1], 1.0 / ps_.h[i]);
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, comm_);
  const double h_max = global[0];
  h_min_ = 1.0 / global[1];
  std::array<double, LevelCells<D>::kBands> band{};
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    double& b = band[LevelCells<D>::band_of(ps_.h[i], h_max)];
    b = std::max(b, ps_.h[i]);
  }
  MPI_Allreduce(band.data(), band_h_.data(), LevelCells<D>::kBands, MPI_DOUBLE, MPI_MAX, comm_);
  // The largest support K max h_ij = K max h, with the summation density's reach to another
  // level's lattice sites; the halo adds the farthest a particle moves in a step
  // (dt |u_i| <= cfl h_i).
  const double support = (Kernel::support + reach_slack()) * h_max;
  this->set_support(support, support + cfg_.cfl * h_max);
}

template <int D, class Kernel>
template <class SetState>
void BubbleStage<D, Kernel>::add_rayleigh_pressure(const FillConfig& f,
                                                   const std::vector<std::size_t>& block,
                                                   const std::vector<Vec<D>>& tops,
                                                   const SetState& set_state) {
  // The liquid of the block around the centre, outside the sphere, starts in the pressure field
  // of the bubble at rest (the liquid at rest, incompressible: p - p_inf harmonic, equal to the
  // liquid's pressure at the interface and 0 far away):
  //   p(x) = p_inf(x) + (p_L - p_inf(x_c)) R/r + (rho_in - rho_l) g.(x - x_c) (R/r)^3,
  // p_inf the block's (hydrostatic) pressure, p_L = p_B(x_c) - (D-1) sigma/R the liquid's
  // pressure at the interface level of the centre (Rayleigh-Plesset's boundary condition,
  // thesis eq. 2.44, at R' = 0). The monopole is the potential flow of eq. 2.44; the dipole
  // makes the pressure continuous all round the interface under gravity, where the bubble's
  // own hydrostatic gradient (rho_in) differs from the liquid's (rho_l).
  const Vec<D> centre = make_vec<D>(f.centre);
  const std::size_t around = block_holding(f.centre);
  if (around == cfg_.fill.size()) return;  // the config checks that the centre is in a block
  const FillConfig& fb = cfg_.fill[around];
  const int liquid = fb.material_index;
  const bool hydrostatic = fb.initial_pressure == InitialPressure::hydrostatic;
  const double p_ref_in = reference_state_pressure(eos_[f.material_index]);
  const double p_ref_l = reference_state_pressure(eos_[liquid]);
  // p_L - p_inf(x_c), both above the liquid's reference-state pressure.
  double monopole = p_ref_in - p_ref_l;  // equilibrium: the heads and the jump cancel
  if (f.inner_pressure == InnerPressure::absolute) {
    const double head_c =
        hydrostatic ? cfg_.materials[liquid].density * gravity_.dot(centre - tops[around]) : 0.0;
    const double jump = cfg_.materials[f.material_index].phase != cfg_.materials[liquid].phase
                            ? (D - 1) * cfg_.surface_tension / f.radius
                            : 0.0;
    monopole = (p_ref_in - jump) - p_ref_l - head_c;
  }
  const double drho =
      hydrostatic ? cfg_.materials[f.material_index].density - cfg_.materials[liquid].density : 0.0;
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    const Vec<D> d = ps_.x[i] - centre;
    const double r = d.norm();
    if (ps_.mat[i] != liquid || block[i] != around || r < f.radius) continue;
    double p_h = ps_.p[i] - p_ref_l + monopole * f.radius / r;
    if (drho != 0.0) {
      const double a = f.radius / r;
      p_h += drho * gravity_.dot(d) * a * a * a;
    }
    set_state(i, liquid, p_h);
  }
}

template <int D, class Kernel>
std::size_t BubbleStage<D, Kernel>::block_holding(const std::array<double, 3>& c) const {
  for (std::size_t b = 0; b < cfg_.fill.size(); ++b) {
    const FillConfig& fb = cfg_.fill[b];
    if (fb.shape != FillShape::block) continue;
    bool in = true;
    for (int d = 0; d < D; ++d) in = in && c[d] >= fb.lo[d] && c[d] <= fb.hi[d];
    if (in) return b;
  }
  return cfg_.fill.size();
}

template <int D, class Kernel>
template <class SetState>
void BubbleStage<D, Kernel>::add_profile_state(const FillConfig& f,
                                               const std::vector<std::size_t>& block,
                                               const SetState& set_state) {
  // The 1D spherical state at t* onto the lattice (bubble/radial_profile.hpp): a particle of
  // spacing dx at distance r from the centre takes the average over the shells of its phase in
  // [r - dx/2, r + dx/2] (the gas within R0, the water outside): the gas its density, with the
  // pressure of its polytropic law at that density (the law through P0 at the mean density
  // W/V0, charge_cases.cpp); the water its pressure on top of the block's hydrostatic one (the
  // shock stage's water starts at p = 0), with the density of its Tait law; both their radial
  // velocity. Mass, momentum and energy of the mapped state against the profile's are logged.
  const bubble::RadialProfile& q = *f.profile;
  const Vec<D> centre = make_vec<D>(f.centre);
  const std::size_t around = block_holding(f.centre);
  const int gas = f.material_index;
  const PolytropicGasEos* law = std::get_if<PolytropicGasEos>(&eos_[gas]);
  if (around == cfg_.fill.size() || law == nullptr)
    throw std::logic_error("add_profile_state: a polytropic gas in a liquid block");
  const int liquid = cfg_.fill[around].material_index;
  const double p_ref_g = reference_state_pressure(eos_[gas]);
  const double p_ref_l = reference_state_pressure(eos_[liquid]);
  const double r0 = f.radius;
  // The part of the sphere the domain models: halved by each face through the centre.
  double part = 1.0;
  for (int d = 0; d < D; ++d)
    if (f.centre[d] == cfg_.lo[d] || f.centre[d] == cfg_.hi[d]) part *= 0.5;
  double mass[2] = {0, 0}, kinetic[2] = {0, 0}, internal[2] = {0, 0};  // gas, water
  std::uint64_t count[2] = {0, 0};
  for (std::size_t i = 0; i < ps_.size(); ++i) {
    const bool in = ps_.mat[i] == gas;
    if (!in && (ps_.mat[i] != liquid || block[i] != around)) continue;
    const Vec<D> d = ps_.x[i] - centre;
    const double r = d.norm();
    const double half = 0.5 * std::ldexp(cfg_.spacing, -adapt::level_of(ps_.id[i]));
    const bubble::RadialProfile::State s =
        in ? q.average(std::max(0.0, r - half), std::min(r0, r + half), true)
           : q.average(std::max(r0, r - half), r + half, false);
    if (in)
      set_state(i, gas, law->pressure(s.rho) - p_ref_g);
    else
      set_state(i, liquid, ps_.p[i] - p_ref_l + s.p);
    ps_.v[i] = r > 0 ? Vec<D>(s.v / r * d) : Vec<D>::Zero();
    const int k = in ? 0 : 1;
    mass[k] += ps_.m[i];
    kinetic[k] += 0.5 * ps_.m[i] * ps_.v[i].squaredNorm();
    internal[k] += ps_.m[i] * barotropic_energy(eos_[in ? gas : liquid], ps_.rho[i]);
    ++count[k];
  }
  const std::array<double, 2> qg = q.energies(true), qw = q.energies(false);
  log_line(
      comm_,
      fmt::format("uwx: the state at t* mapped onto {} gas and {} water particles (the "
                  "domain holds {:g} of the sphere; energies of the whole sphere, the "
                  "profile's in brackets): gas mass {:.6g} kg ({:+.3f} % of the products'), "
                  "kinetic energy {:.5g} J ({:.5g} J), internal energy {:.5g} J on its "
                  "polytropic law (JWL's {:.5g} J); water kinetic energy {:.5g} J "
                  "({:.5g} J), compression energy {:.5g} J ({:.5g} J)",
                  count[0], count[1], part, mass[0] / part,
                  100 * (mass[0] / part / q.gas_mass() - 1), kinetic[0] / part, qg[1],
                  internal[0] / part, qg[0], kinetic[1] / part, qw[1], internal[1] / part, qw[0]));
  if (count[0] == 0)
    throw ConfigError(
        cfg_.source + ":" + std::to_string(f.line) +
        ": charge.bubble_start: transition: no particle lies inside R0 = " + format_double(r0) +
        " m; refine the charge region (refinement.regions, a spacing of R0/6 or "
        "finer there)");
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::density_pass() {
  const std::size_t n = ps_.n_owned;
  if (variable_)
    lcells_.build(ps_.x, ps_.key, ps_.h, ps_.size(), this->grid_box_, Kernel::support, band_h_);
  if (cfg_.density == DensityModel::continuity) {
    if (variable_) x_eval_.assign(ps_.x.begin(), ps_.x.begin() + n);
    for (std::size_t i = 0; i < n; ++i) ps_.vol[i] = ps_.m[i] / ps_.rho[i];
    return;
  }
  if (variable_)
    summation_pass<true>();
  else
    summation_pass<false>();
}

template <int D, class Kernel>
template <bool Variable>
void BubbleStage<D, Kernel>::summation_pass() {
  // Hu & Adams (2006) number density: sigma_i = sum_j W_ij, V_i = 1/sigma_i (thesis 2.22-2.24).
  // The neighbours found here are kept for the passes after it (nbr/neighbour_list.hpp).
  // Variable (refinement): the sum runs over the lattice of i's level with i's h
  // (adapt/level_lattice.hpp): a coarser neighbour counts as its descendants' sites, a finer
  // one, weighted 2^(D (L_i - L_j)), at its ancestor's site, so that a refined lattice at rest
  // gives each particle its level's lattice volume exactly, as the uniform lattice does (over
  // the particles as they are, W(r_ij, h_ij), the sum is 7 % off at a level interface, and a
  // stiff liquid turns a volume error of 1 % into rho c^2 / 100: 22 MPa for water).
  const std::size_t n = ps_.n_owned;
  [[maybe_unused]] const double r2max = kernel_.radius2;
  if constexpr (Variable) x_eval_.assign(ps_.x.begin(), ps_.x.begin() + n);
  nbrs_.reset(n, pair_loop_threads());
  blocks_.reserve(pair_loop_threads());
  this->for_each_owned([&](std::uint32_t i) {
    [[maybe_unused]] const double hi = ps_.h[i];
    [[maybe_unused]] const int li = adapt::level_of(ps_.id[i]);
    double sigma = 0.0;
    std::uint64_t visits = 0;
    const int thread = thread_index();
    nbrs_.begin(i, thread);
    // The candidates first, then their kernels at once (nbr/pair_block.hpp), then the sum in
    // the traversal's order.
    PairBlock<D>& b = blocks_[thread];
    typename PairBlock<D>::Writer fill(b);
    const auto gather = [&](std::uint32_t j, const Vec<D>& xij, double r2) {
      fill.add(j, xij, r2);
    };
    if constexpr (Variable)
      lcells_.for_each_neighbour(ps_.x[i], hi, gather, reach_slack());
    else
      cells_.for_each_neighbour(ps_.x[i], r2max, gather);
    fill.done();
    const Kernel& own = Variable ? level_kernel_[li] : kernel_;  // h_i
    kernel_w_r2_n(own, b.r2s(), b.kernels(), b.size());
    if constexpr (Variable) {
      for (std::size_t t = 0; t < b.size(); ++t) {
        const std::uint32_t j = b.j(t);
        if (adapt::level_of(ps_.id[j]) == li) {  // the common case, as fast as without refinement
          if (b.r2(t) >= own.radius2) continue;
          sigma += b.kernel(t);
        } else {
          sigma += lattice_w(i, j, b.dx(t));
        }
        nbrs_.add(thread, j);
        ++visits;
      }
    } else {
      for (std::size_t t = 0; t < b.size(); ++t) sigma += b.kernel(t);
      nbrs_.add_n(thread, b.js(), b.size());
      visits = b.size();
    }
    nbrs_.end(i, thread);
    ps_.vol[i] = 1.0 / sigma;
    ps_.rho[i] = ps_.m[i] * sigma;  // thesis eq. 2.23
    return visits;
  });
}

template <int D, class Kernel>
double BubbleStage<D, Kernel>::lattice_w(std::uint32_t a, std::uint32_t b,
                                         const Vec<D>& x_ab) const {
  double w = 0.0;
  const int la = adapt::level_of(ps_.id[a]);
  const Kernel& k = level_kernel_[la];  // h_a
  adapt::for_each_lattice_site<D>(
      la, x_ab, ps_.id[b], ps_.key[b], ps_.h[b] / cfg_.h_over_spacing,
      [&](double q, const Vec<D>& s) { w += q * k.w_r2(s.squaredNorm()); });
  return w;
}

template <int D, class Kernel>
Vec<D> BubbleStage<D, Kernel>::lattice_gradient(std::uint32_t a, std::uint32_t b,
                                                const Vec<D>& x_ab) const {
  Vec<D> g = Vec<D>::Zero();
  const int la = adapt::level_of(ps_.id[a]);
  const Kernel& k = level_kernel_[la];  // h_a
  adapt::for_each_lattice_site<D>(
      la, x_ab, ps_.id[b], ps_.key[b], ps_.h[b] / cfg_.h_over_spacing,
      [&](double q, const Vec<D>& s) { g += (q * k.fac_r2(s.squaredNorm())) * s; });
  return g;
}

template <int D, class Kernel>
template <bool Variable>
void BubbleStage<D, Kernel>::colour_gradient_pass() {
  // Adami et al. 2010 eqs. 9 and 13 (phys/surface_tension.hpp); C = 1 in the gas. Variable h:
  // h_ij, and 2 V_i V_j for V_i^2 + V_j^2 (the same for equal volumes; see force_pass_impl).
  const std::size_t n = ps_.n_owned;
  grad_c_.assign(n, Vec<D>::Zero());
  normal_.assign(ps_.size(), Vec<D>::Zero());
  this->for_each_owned([&](std::uint32_t i) {
    const std::uint8_t ph_i = ps_.phase[i];
    const double ci = ph_i == static_cast<std::uint8_t>(Phase::gas) ? 1.0 : 0.0;
    const double vol_i = ps_.vol[i], vol_i2 = vol_i * vol_i, rho_i = ps_.rho[i];
    const double hi = ps_.h[i];
    Vec<D> g = Vec<D>::Zero();
    std::uint64_t visits = 0;
    nbrs_.for_each(i, ps_.x, [&](std::uint32_t j, const Vec<D>& xij, double r2) {
      ++visits;
      if (ps_.phase[j] == ph_i) return;  // Ctilde_ij - C_i = 0
      if constexpr (Variable)
        g += colour_gradient_term<D>(ci, 1.0 - ci, rho_i, ps_.rho[j], 2.0 * vol_i * ps_.vol[j],
                                     vkernel_.fac(r2, 0.5 * (hi + ps_.h[j])), xij);
      else
        g += colour_gradient_term<D>(ci, 1.0 - ci, rho_i, ps_.rho[j],
                                     vol_i2 + ps_.vol[j] * ps_.vol[j], kernel_.fac_r2(r2), xij);
    });
    grad_c_[i] = g / ps_.vol[i];
    const double norm = grad_c_[i].norm();
    if (norm > 0.01 / (Variable ? hi : h_)) normal_[i] = grad_c_[i] / norm;
    return visits;
  });
}

template <int D, class Kernel>
template <ViscosityModel VM, bool Continuity, bool Interface, bool SurfaceTension, bool Variable>
void BubbleStage<D, Kernel>::force_pass_impl() {
  // Variable (refinement), summation density: the pressure force is the derivative of the
  // internal energy the density defines (summation_pass, adapt/level_lattice.hpp),
  //   m_i dv_i/dt = - sum_j [p_i V_i^2 grad_i sigma_i(j) - p_j V_j^2 grad_j sigma_j(i)],
  // sigma_i(j) j's term in sigma_i: Hu & Adams's where the levels agree, antisymmetric, and, being
  // the density's own, stable at a level interface, where any other force is not with c = 1500.
  // The viscous and interface terms take W(r_ij, h_ij), h_ij = (h_i + h_j)/2 (Monaghan 1992).
  // Variable, continuity density: W_ij = W(r_ij, h_ij), and the
  // volume products V_i V_j of Colagrossi & Landrini (2003) for the V_i^2, V_j^2 of Hu & Adams:
  //   m_i dv_i/dt = - sum_j (p_i + p_j) V_i V_j grad_i W_ij,
  // the Hu-Adams form where V_i = V_j, pairwise antisymmetric (momentum is conserved), which
  // weighs a coarse neighbour's pressure as a fine one's (the V^2 form weighs it 2^D too much).
  // A particle with a neighbour of another level sits where its neighbourhood is not symmetric:
  // g_i = sum_j V_j grad W_ij != 0 (the lattice's quadrature of the kernel jumps with the spacing
  // and h), and the form above turns it into a force 2 p_i V_i g_i, a large one under a large
  // pressure (a tank at rest with a refined band: 2 g at the level interfaces). There the force
  // is -V_i grad p_i with the consistent gradient
  //   grad p_i = B_i^-1 sum_j V_j (p_j - p_i) grad_i W_ij,  B_i = sum_j V_j grad_i W_ij (x) x_ji
  // (Bonet & Lok 1999's correction, exact for a linear p), and the particle is shifted down its
  // concentration gradient,
  // dx_i = -kShift h_i^2 g_i after each step (Lind et al. 2012), which keeps the level
  // interface ordered (the consistent gradient has no repulsion of its own: without the shift
  // the interface particles interpenetrate within 0.1 s). Where a free surface cuts the support
  // (det B_i <= 1/2) the pressure, and so the error of the antisymmetric form, is small, and
  // the consistent one, which does not hold a free surface together, is not used.
  // docs/theory.md "Adaptive resolution".
  const double p_momentum = cfg_.momentum_reference_pressure;  // 0: the thesis's form
  const std::size_t n = ps_.n_owned;
  [[maybe_unused]] const double r2max = kernel_.radius2;
  const double h = h_, eps2h2 = eps2h2_;
  [[maybe_unused]] const double eps2 = cfg_.av_epsilon * cfg_.av_epsilon;
  const double alpha = cfg_.av_alpha, beta = cfg_.av_beta;
  const double isf = cfg_.interface_sharpness, sigma = sigma_;
  acc_.resize(n);
  drho_.resize(n);
  if constexpr (Variable) shift_.resize(n);
  blocks_.reserve(pair_loop_threads());
  const auto& x = ps_.x;
  const auto& v = ps_.v;
  this->for_each_owned_costed(
      [&](std::uint32_t i) {
        std::uint64_t visits = 0;
        const Vec<D> vi = v[i];
        const double vol_i = ps_.vol[i], vol_i2 = vol_i * vol_i;
        const double pv_i = (ps_.p[i] - p_momentum) * vol_i2;  // background: docs/theory.md
        const double eta_i = eta_[ps_.mat[i]], rho_i = ps_.rho[i], c_i = ps_.c[i];
        [[maybe_unused]] const double p_i = ps_.p[i] - p_momentum, hi = ps_.h[i];
        Vec<D> force = Vec<D>::Zero();  // m_i dv_i/dt from pressure and Hu-Adams viscosity
        Vec<D> av = Vec<D>::Zero();     // dv_i/dt from Monaghan viscosity
        double div = 0.0;
        [[maybe_unused]] const std::uint8_t ph_i = ps_.phase[i];
        [[maybe_unused]] const double abs_pv_i = std::abs(ps_.p[i]) * vol_i2;
        [[maybe_unused]] double kappa_num = 0.0, kappa_den = 0.0;
        [[maybe_unused]] const bool has_normal = SurfaceTension && normal_[i].squaredNorm() > 0;
        [[maybe_unused]] Vec<D> fp = Vec<D>::Zero();   // the pair pressure forces
        [[maybe_unused]] Vec<D> g_i = Vec<D>::Zero();  // sum_j V_j grad W_ij
        [[maybe_unused]] Vec<D> s_i = Vec<D>::Zero();  // sum_j V_j (p_j - p_i) grad W_ij
        [[maybe_unused]] Eigen::Matrix<double, D, D> b_i =
            Eigen::Matrix<double, D, D>::Zero();  // sum_j V_j grad W_ij (x) x_ji
        [[maybe_unused]] bool mixed = false;      // a neighbour of another level
        [[maybe_unused]] const std::uint64_t level_i = ps_.id[i] >> adapt::kLevelShift;
        // fac_own: the kernel of i's h, from the block (the pair's own where h_j = h_i).
        // pi_pre: Pi_ij from the block (fixed h).
        const auto pair = [&](std::uint32_t j, const Vec<D>& xij, double r2, double fac_own,
                              [[maybe_unused]] double pi_pre) {
          ++visits;
          [[maybe_unused]] const double hij = Variable ? 0.5 * (hi + ps_.h[j]) : h;
          const double fac = !Variable || ps_.h[j] == hi ? fac_own : vkernel_.fac(r2, hij);
          const Vec<D> vij = vi - v[j];
          double vv_i, vv_j;  // the volume factors of i's and j's terms
          if constexpr (Variable && !Continuity) {
            // The summation density's own force (see above), Hu & Adams's where L_i = L_j.
            vv_i = vol_i * ps_.vol[j];
            vv_j = vv_i;
            const double pv_j = (ps_.p[j] - p_momentum) * ps_.vol[j] * ps_.vol[j];
            if (ps_.h[j] == hi)  // one level: h_ij = h_i = h_j
              force += hu_adams_pressure_force<D>(pv_i, pv_j, fac, xij);
            else
              force +=
                  pv_j * lattice_gradient(j, i, Vec<D>(-xij)) - pv_i * lattice_gradient(i, j, xij);
          } else if constexpr (Variable) {
            vv_i = vv_j = vol_i * ps_.vol[j];
            fp += hu_adams_pressure_force<D>(p_i * vv_i, (ps_.p[j] - p_momentum) * vv_j, fac, xij);
            const double vf = ps_.vol[j] * fac;
            g_i += vf * xij;
            s_i += (vf * (ps_.p[j] - ps_.p[i])) * xij;
            b_i -= vf * (xij * xij.transpose());
            mixed = mixed || (ps_.id[j] >> adapt::kLevelShift) != level_i;
          } else {
            vv_i = vol_i2;
            vv_j = ps_.vol[j] * ps_.vol[j];
            force += hu_adams_pressure_force<D>(pv_i, (ps_.p[j] - p_momentum) * vv_j, fac, xij);
          }
          if constexpr (VM == ViscosityModel::hu_adams)
            force += hu_adams_viscous_force<D>(eta_i, eta_[ps_.mat[j]], vv_i, vv_j, fac, r2,
                                               Variable ? eps2 * hij * hij : eps2h2, vij);
          if constexpr (VM == ViscosityModel::monaghan) {
            const double pi = !Variable ? pi_pre
                                        : monaghan_pi(vij.dot(xij), r2, hij, eps2 * hij * hij,
                                                      0.5 * (c_i + ps_.c[j]),
                                                      0.5 * (rho_i + ps_.rho[j]), alpha, beta);
            av -= (ps_.m[j] * pi * fac) * xij;
          }
          if constexpr (Continuity) div += continuity_rate_term<D>(ps_.vol[j], fac, xij, vij);
          if constexpr (Interface)
            if (ps_.phase[j] != ph_i)
              force +=
                  interface_sharpness_force<D>(isf, Variable ? std::abs(ps_.p[i]) * vv_i : abs_pv_i,
                                               std::abs(ps_.p[j]) * vv_j, fac, xij);
          if constexpr (SurfaceTension)
            if (has_normal && normal_[j].squaredNorm() > 0)
              curvature_terms<D>(normal_[i], normal_[j], ps_.vol[j], fac, r2, xij, kappa_num,
                                 kappa_den);
        };
        // The summation density's pass has found the neighbours; the continuity density has none.
        // Gathered first, their kernels at once, then the pair terms in the traversal's order.
        PairBlock<D>& b = blocks_[thread_index()];
        typename PairBlock<D>::Writer fill(b);
        const auto gather = [&](std::uint32_t j, const Vec<D>& xij, double r2) {
          fill.add(j, xij, r2);
        };
        if constexpr (Continuity && Variable)
          lcells_.for_each_neighbour(x[i], hi, gather);
        else if constexpr (Continuity)
          cells_.for_each_neighbour(x[i], r2max, gather);
        else
          nbrs_.for_each(i, x, gather);
        fill.done();
        kernel_fac_r2_n(Variable ? level_kernel_[level_i] : kernel_, b.r2s(), b.kernels(),
                        b.size());
        if constexpr (VM == ViscosityModel::monaghan && !Variable) {
          // Pi_ij of every pair ahead, in vector lanes: its two divisions, a dependent pair,
          // held up the pair loop, and a branch on approaching pairs is mispredicted (they
          // alternate at random in a flow). Computed for all, kept for the approaching.
          const double* vd = v.front().data();
          const double *x0 = b.dxs(0), *x1 = b.dxs(D > 1 ? 1 : 0), *x2 = b.dxs(D > 2 ? 2 : 0);
          const double *c = ps_.c.data(), *rho = ps_.rho.data();
          const std::uint32_t* js = b.js();
          double* pi_ij = b.extra(3);
          const std::size_t m = b.size();
          const double vi0 = vi[0], vi1 = vi[D > 1 ? 1 : 0], vi2 = vi[D > 2 ? 2 : 0];
          const double* r2 = b.r2s();
          double *vx = b.extra(0), *cbar = b.extra(1), *rhobar = b.extra(2);
          for (std::size_t t = 0; t < m; ++t) {
            const std::size_t j = js[t];
            // vij.dot(xij), vij = vi - v[j], in Eigen's order of the sum.
            vx[t] = dot<D>(vi0 - vd[D * j], D > 1 ? vi1 - vd[D * j + 1] : 0.0,
                           D > 2 ? vi2 - vd[D * j + 2] : 0.0, x0[t], x1[t], x2[t]);
            cbar[t] = 0.5 * (c_i + c[j]);
            rhobar[t] = 0.5 * (rho_i + rho[j]);
          }
          monaghan_pi_n(vx, r2, h, eps2h2, cbar, rhobar, alpha, beta, pi_ij, m);
        }
        for (std::size_t t = 0; t < b.size(); ++t)
          pair(b.j(t), b.dx(t), b.r2(t), b.kernel(t), b.extra(3)[t]);
        if constexpr (Variable && !Continuity) {
          shift_[i] = Vec<D>::Zero();
        } else if constexpr (Variable) {
          // A full neighbourhood (not a free surface): the corrected gradient and the shift.
          const bool full = b_i.determinant() > 0.5;
          if (mixed && full)  // the consistent gradient, first-order exact
            force -= vol_i * Vec<D>(b_i.inverse() * s_i);
          else
            force += fp;
          shift_[i] = mixed && full ? Vec<D>(-kShift * hi * hi * g_i) : Vec<D>::Zero();
        }
        if constexpr (SurfaceTension)
          if (kappa_den > 0) {
            const double kappa = D * kappa_num / kappa_den;      // Adami et al. 2010 eq. 14
            force += (ps_.vol[i] * sigma * kappa) * grad_c_[i];  // Adami et al. 2010 eq. 16
          }
        acc_[i] = force / ps_.m[i] + av + gravity_;
        drho_[i] = Continuity ? rho_i * div : 0.0;
        return visits;
      },
      0);
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::force_pass() {
  if (sigma_ > 0) {  // the normals of the curvature: Adami et al. 2010
    if (variable_)
      colour_gradient_pass<true>();
    else
      colour_gradient_pass<false>();
    decomp_.halo().refresh_field(normal_, comm_);
    this->walls_.refresh_vectors(normal_, this->ghost_src_, this->ghost_axes_);
  }
  // One phase: the continuity density or the summation's; a liquid and a gas (summation
  // density, see the config): the interface force, with surface tension or without. Variable h
  // (refinement) in 2D and 3D only.
  const bool cont = cfg_.density == DensityModel::continuity;
  dispatch(
      [&]<ViscosityModel VM, bool Continuity, bool Interface, bool SurfaceTension,
          bool Variable>() {
        if constexpr (!(Continuity && Interface) && (Interface || !SurfaceTension) &&
                      !(Variable && D == 1))
          force_pass_impl<VM, Continuity, Interface, SurfaceTension, Variable>();
      },
      cfg_.viscosity, !multiphase_ && cont, multiphase_, multiphase_ && sigma_ > 0, variable_);
}

template <int D, class Kernel>
void BubbleStage<D, Kernel>::eos_pass() {
  std::uint64_t cut_count = 0;
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    const EosState s = evaluate_eos(eos_[ps_.mat[i]], ps_.rho[i], 0.0);  // barotropic: no e
    bool cut = false;
    ps_.p[i] = cavitation_cutoff(s.p, p_cut_[ps_.mat[i]], cut);
    ps_.c[i] = s.c;
    cut_count += cut ? 1 : 0;
  }
  cavitating_ = cut_count;
}

template <int D, class Kernel>
GaugeReading BubbleStage<D, Kernel>::read_pressure(const std::vector<GaugePoint>& gauges) const {
  const auto owner = [this](const Vec<D>& x) { return decomp_.owner(x); };
  if (variable_)  // each particle's own kernel W(r, h_j), within the largest support
    return {eval_t_,
            read_gauges<D>(
                gauges, cells_, this->support_ * this->support_, ps_.vol, ps_.p, owner,
                [this](std::uint32_t j, double r2) { return vkernel_.w(r2, ps_.h[j]); }, comm_)};
  return {eval_t_, read_gauges<D>(
                       gauges, cells_, kernel_.radius2, ps_.vol, ps_.p, owner,
                       [this](std::uint32_t, double r2) { return kernel_.w_r2(r2); }, comm_)};
}

template <int D, class Kernel>
DtLimits BubbleStage<D, Kernel>::compute_dt() const {
  double local[3] = {0, 0, 0};  // c_max, |u|max, |a|max
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    local[0] = std::max(local[0], ps_.c[i]);
    local[1] = std::max(local[1], ps_.v[i].norm());
    local[2] = std::max(local[2], acc_[i].norm());
  }
  double global[3];
  MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_MAX, comm_);
  double nu_max = 0;
  for (std::size_t m = 0; m < eos_.size(); ++m)
    nu_max = std::max(nu_max, eta_[m] / reference_density(eos_[m]));
  if (cfg_.viscosity != ViscosityModel::hu_adams) nu_max = 0;
  const DtFactors factors{cfg_.viscous_factor, cfg_.cfl, cfg_.force_factor};
  DtLimits l = stable_dt(h_, global[0], global[1], global[2], nu_max, factors);
  if (variable_) {
    // Each particle's own h (thesis eq. 2.36 per particle): the smallest limit of any.
    double lim[3] = {l.viscous, l.acoustic, l.force};
    for (std::size_t i = 0; i < ps_.n_owned; ++i) {
      const DtLimits li =
          stable_dt(ps_.h[i], ps_.c[i], ps_.v[i].norm(), acc_[i].norm(), nu_max, factors);
      lim[0] = std::min(lim[0], li.viscous);
      lim[1] = std::min(lim[1], li.acoustic);
      lim[2] = std::min(lim[2], li.force);
    }
    double all[3];
    MPI_Allreduce(lim, all, 3, MPI_DOUBLE, MPI_MIN, comm_);
    l.viscous = all[0];
    l.acoustic = all[1];
    l.force = all[2];
  }
  if (sigma_ > 0) {
    double rho_min = reference_density(eos_[0]);
    for (const Eos& e : eos_) rho_min = std::min(rho_min, reference_density(e));
    l.capillary = capillary_dt(variable_ ? h_min_ : h_, rho_min, sigma_);
  }
  return l;
}

template <int D, class Kernel>
DtLimits BubbleStage<D, Kernel>::initial_dt_estimate(const CaseConfig& cfg) {
  double c_max = 0, nu_max = 0;
  for (const auto& m : cfg.materials) {
    c_max = std::max(c_max, m.sound_speed);
    nu_max = std::max(nu_max, m.dynamic_viscosity / m.density);
  }
  if (cfg.viscosity != ViscosityModel::hu_adams) nu_max = 0;
  double g = 0, rho_min = cfg.materials[0].density;
  for (int d = 0; d < D; ++d) g += cfg.gravity[d] * cfg.gravity[d];
  for (const auto& m : cfg.materials) rho_min = std::min(rho_min, m.density);
  // Refinement: the deepest region's h.
  int deepest = 0;
  for (const RefineRegion& q : cfg.refinement.regions) deepest = std::max(deepest, q.level);
  const double h = std::ldexp(cfg.h(), -deepest);
  DtLimits l = stable_dt(h, c_max, 0.0, std::sqrt(g), nu_max,
                         DtFactors{cfg.viscous_factor, cfg.cfl, cfg.force_factor});
  l.capillary = capillary_dt(h, rho_min, cfg.surface_tension);
  return l;
}

template <int D, class Kernel>
ExtraFields BubbleStage<D, Kernel>::output_fields() const {
  ExtraFields f;
  if (variable_) {
    std::vector<double> level(ps_.n_owned);
    for (std::size_t i = 0; i < ps_.n_owned; ++i) level[i] = adapt::level_of(ps_.id[i]);
    f.emplace_back("level", std::move(level));
  }
  if (!cfg_.has_gas()) return f;
  if (variable_) {
    // The positions of the last evaluation, each neighbour with W(r, h_ij).
    const std::size_t n = std::min(ps_.n_owned, x_eval_.size());
    const auto gas = static_cast<std::uint8_t>(Phase::gas);
    std::vector<double> frac(ps_.n_owned, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double all = 0.0, in_gas = 0.0;
      const double hi = ps_.h[i];
      lcells_.for_each_neighbour(x_eval_[i], hi, [&](std::uint32_t j, const Vec<D>&, double r2) {
        const double w = ps_.vol[j] * vkernel_.w(r2, 0.5 * (hi + ps_.h[j]));
        all += w;
        if (ps_.phase[j] == gas) in_gas += w;
      });
      frac[i] = all > 0.0 ? in_gas / all : 0.0;
    }
    f.emplace_back("gas_fraction", std::move(frac));
    return f;
  }
  // The positions the cell list binned at the last evaluation, for owned and ghost particles
  // alike: the same neighbours and bits on any number of ranks.
  const std::size_t n = ps_.n_owned;
  const auto gas = static_cast<std::uint8_t>(Phase::gas);
  std::vector<double> frac(n, 0.0);
  const std::vector<std::uint32_t>& order = cells_.sorted();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t i = order[k];
    if (i >= n) continue;
    double all = 0.0, in_gas = 0.0;
    cells_.for_each_neighbour(cells_.sorted_position(k), kernel_.radius2,
                              [&](std::uint32_t j, const Vec<D>&, double r2) {
                                const double w = ps_.vol[j] * kernel_.w_r2(r2);
                                all += w;
                                if (ps_.phase[j] == gas) in_gas += w;
                              });
    frac[i] = all > 0.0 ? in_gas / all : 0.0;
  }
  f.emplace_back("gas_fraction", std::move(frac));
  return f;
}

template <int D, class Kernel>
BubbleEnergy BubbleStage<D, Kernel>::energy() const {
  const auto gas = static_cast<std::uint8_t>(Phase::gas);
  double local[5] = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    const double m = ps_.m[i];
    const double kinetic = 0.5 * m * ps_.v[i].squaredNorm();
    const double stored = m * barotropic_energy(eos_[ps_.mat[i]], ps_.rho[i]);
    const bool in_gas = ps_.phase[i] == gas;
    local[in_gas ? 1 : 0] += kinetic;
    local[in_gas ? 2 : 3] += stored;
    local[4] -= m * gravity_.dot(ps_.x[i]);
  }
  double g[5];
  MPI_Allreduce(local, g, 5, MPI_DOUBLE, MPI_SUM, comm_);
  return {g[0], g[1], g[2], g[3], g[4]};
}

}  // namespace uwx
