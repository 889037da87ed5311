#pragma once
// The definitions of ShockStage (stage/shock_stage.hpp), included by shock_stage_<D>d.cpp, which
// instantiate them for one dimension each (they compile in parallel).
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <variant>

#include "core/dispatch.hpp"
#include "kernel/kernel.hpp"
#include "phys/continuity.hpp"
#include "phys/energy.hpp"
#include "phys/momentum.hpp"
#include "phys/viscosity.hpp"
#include "stage/shock_stage.hpp"

namespace uwx {

/// The JWL parameters of an explosive material, or null.
inline const JwlEos* explosive_eos(const Eos& eos) {
  return std::get_if<JwlEos>(&eos);
}

template <int D, class Kernel>
ShockStage<D, Kernel>::ShockStage(const CaseConfig& cfg, MPI_Comm comm)
    : Core(cfg, comm, Kernel::support * cfg.h()),
      kappa_(cfg.h_over_spacing),
      h_max_(cfg.h()),
      det_point_(make_vec<D>(cfg.detonation_point)),
      geometry_(D == 1 ? cfg.geometry : Geometry::planar) {
  for (const auto& m : cfg.materials) {
    eos_.push_back(m.eos_model());
    const JwlEos* j = explosive_eos(eos_.back());
    rho_cj_.push_back(j ? j->cj_density() : 0.0);
  }
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::init_particles() {
  double cell_volume = 1.0;
  for (int d = 0; d < D; ++d) cell_volume *= cfg_.spacing;
  std::uint64_t next_id = 0;
  for_each_case_site<D>(cfg_, [&](const Vec<D>& x, int mat) {
    const Eos& eos = eos_[mat];
    const double rho0 = reference_density(eos);
    const bool expl = explosive_eos(eos) != nullptr;
    const std::size_t i = ps_.size();
    ps_.resize(i + 1);
    ps_.x[i] = x;
    ps_.rho[i] = rho0;
    ps_.m[i] = rho0 * cell_volume;
    ps_.vol[i] = cell_volume;
    ps_.e[i] = 0.0;
    ps_.h[i] = cfg_.h();
    ps_.phase[i] = static_cast<std::uint8_t>(expl ? Phase::explosive : Phase::water);
    ps_.mat[i] = static_cast<std::uint8_t>(mat);
    ps_.id[i] = next_id;
    ps_.key[i] = next_id * 32;
    ++next_id;
  });
  this->keep_own_sites();
  if (cfg_.detonation == DetonationMode::instantaneous) burn();
  eos_pass();
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::burn() {
  // Programmed burn: the front is the sphere (1D: the points, 2D: the circle) of radius D t about
  // the initiation point; a particle it has reached becomes detonation products and receives the
  // chemical energy e0 (docs/theory.md "Shock-stage equations", Detonation). With compression_burn,
  // so does a particle that the arriving wave compresses first (rho > rho0: the beta burn of
  // Wilkins). All at t = 0 for the instantaneous (constant-volume) detonation.
  const bool all = cfg_.detonation == DetonationMode::instantaneous;
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    if (ps_.phase[i] != static_cast<std::uint8_t>(Phase::explosive)) continue;
    const JwlEos* j = explosive_eos(eos_[ps_.mat[i]]);
    if (!j) continue;
    const bool reached = (ps_.x[i] - det_point_).norm() <= j->D * t_;
    const bool compressed = cfg_.compression_burn && ps_.rho[i] > j->rho0;
    if (all || reached || compressed) {
      ps_.phase[i] = static_cast<std::uint8_t>(Phase::gas);
      ps_.e[i] += j->e0;
    }
  }
}

template <int D, class Kernel>
double ShockStage<D, Kernel>::burn_fraction(std::size_t i, const JwlEos& j) const {
  // F = max(F1, F2) in [0, 1] (Wilkins 1964; the LS-DYNA programmed burn):
  //   F1 = (D t - |x - x_det|)/w, w = burn_width * dx, the ramp behind the programmed front;
  //   F2 = (1 - rho0/rho)/(1 - rho0/rho_CJ), the compression (beta) burn.
  // The products pressure is F p_JWL; F = 1 once the front has passed by w.
  if (cfg_.detonation == DetonationMode::instantaneous) return 1.0;
  const double w = cfg_.burn_width * cfg_.spacing;
  const double f1 = (j.D * t_ - (ps_.x[i] - det_point_).norm()) / w;
  const double rho_cj = rho_cj_[ps_.mat[i]];
  const double f2 =
      cfg_.compression_burn ? (1.0 - j.rho0 / ps_.rho[i]) / (1.0 - j.rho0 / rho_cj) : 0.0;
  return std::clamp(std::max(f1, f2), 0.0, 1.0);
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::prepare_evaluation() {
  // h_i = h0 (rho0/rho_i)^(1/D), from the density the particle has now (continuity: this
  // evaluation's; summation: the last evaluation's).
  double local = 0.0;
  const double h_min = cfg_.h_floor * cfg_.h();
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    ps_.h[i] = std::max(smoothing_length<D>(kappa_, ps_.m[i], ps_.rho[i]), h_min);
    local = std::max(local, ps_.h[i]);
  }
  MPI_Allreduce(&local, &h_max_, 1, MPI_DOUBLE, MPI_MAX, comm_);
  // The largest support: radius * max h_ij = radius * max h. Halo range: the support plus the
  // farthest a particle moves in a step (dt |u| <= cfl h).
  const double support = Kernel::support * h_max_;
  this->set_support(support, support + cfg_.cfl * h_max_);
}

template <int D, class Kernel>
double ShockStage<D, Kernel>::query_radius(std::uint32_t i) const {
  // Every pair of i within the support K h_ij lies in the stencil of i's cell (cells are at least
  // K h_max wide), so K (h_i + h_near_i)/2 bounds it; 1e-12 more keeps the rounding of that
  // product from dropping a pair that K (h_i + h_max)/2 would keep: the same pairs are visited.
  const double K = Kernel::support, hi = ps_.h[i];
  return std::min(K * 0.5 * (hi + h_near_[i]) * (1 + 1e-12), K * 0.5 * (hi + h_max_));
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::density_pass() {
  const std::size_t n = ps_.n_owned;
  // The largest h around each particle: where the products have expanded (h several h0) the
  // water around them would otherwise search the products' support.
  cells_.stencil_max(ps_.h, h_near_);
  if (cfg_.density == DensityModel::continuity) {
    for (std::size_t i = 0; i < n; ++i) ps_.vol[i] = ps_.m[i] / ps_.rho[i];
    return;
  }
  // Summation density with h_ij (thesis eqs. 2.22-2.24): sigma_i = sum_j W(r_ij, h_ij).
  blocks_.reserve(pair_loop_threads());
  this->for_each_owned([&](std::uint32_t i) {
    const double rq = query_radius(i);
    double sigma = 0.0;
    std::uint64_t visits = 0;
    PairBlock<D>& b = gather_block(i, rq);
    const std::size_t m = b.size();
    const double* w = b.kernels();
    kernel_.w_n(b.r2s(), b.extra(0), b.extra(1), b.kernels(), m);
    for (std::size_t t = 0; t < m; ++t) {
      if (w[t] == 0.0) continue;
      sigma += w[t];
      ++visits;
    }
    ps_.vol[i] = 1.0 / sigma;
    ps_.rho[i] = ps_.m[i] * sigma;
    return visits;
  });
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::eos_pass() {
  // Per particle, from its material (no virtual call, none in the pair loop). Unburnt explosive
  // is inert (p = 0) until the front reaches it; its sound speed, for the viscosity and the time
  // step, is that of the products it becomes.
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    const Eos& eos = eos_[ps_.mat[i]];
    if (ps_.phase[i] == static_cast<std::uint8_t>(Phase::explosive)) {
      const JwlEos& j = std::get<JwlEos>(eos);
      ps_.p[i] = 0.0;
      ps_.c[i] = j.sound_speed(ps_.rho[i], ps_.e[i] + j.e0);
      continue;
    }
    const EosState s = evaluate_eos(eos, ps_.rho[i], ps_.e[i]);
    const JwlEos* j = explosive_eos(eos);
    ps_.p[i] = j ? burn_fraction(i, *j) * s.p : s.p;
    ps_.c[i] = s.c;
  }
}

template <int D, class Kernel>
template <bool Continuity, bool Viscous, bool Curved>
void ShockStage<D, Kernel>::force_pass_impl() {
  // Curved (1D cylinder or sphere, a = 1 or 2; docs/theory.md): with the shell weights
  // w_i = |r_i|^a the pair terms carry w_i p_i V_i^2 and the viscosity (w_i + w_j)/2, divided by
  // w_i, and the hoop term a p_i/(rho_i r_i) completes -(1/rho) dp/dr; the energy equation takes
  // the same pair terms and -a p_i u_i/(rho_i r_i), so that the shells' kinetic + internal energy
  // sum_i w_i m_i (u_i^2/2 + e_i) is conserved by the semi-discrete form, as in the planar case.
  const std::size_t n = ps_.n_owned;
  const double eps2 = cfg_.av_epsilon * cfg_.av_epsilon;
  const double alpha = cfg_.av_alpha, beta = cfg_.av_beta;
  const int a = geometry_exponent(geometry_);
  const double r_min = 1e-3 * cfg_.spacing;
  acc_.resize(n);
  drho_.resize(n);
  de_.resize(n);
  blocks_.reserve(pair_loop_threads());
  phi_max_.resize(n);
  const auto& x = ps_.x;
  const auto& v = ps_.v;
  const auto weight = [&](std::uint32_t k) {
    const double r = std::max(std::abs(x[k][0]), r_min);
    return a == 2 ? r * r : r;
  };
  this->for_each_owned_costed(
      [&](std::uint32_t i) {
        const Vec<D> vi = v[i];
        const double rho_i = ps_.rho[i], c_i = ps_.c[i];
        const double w_i = Curved ? weight(i) : 1.0;
        const double pv_i = w_i * ps_.p[i] * ps_.vol[i] * ps_.vol[i];
        const double rq = query_radius(i);
        Vec<D> force = Vec<D>::Zero();  // m_i dv_i/dt from pressure (2.25)
        Vec<D> av = Vec<D>::Zero();     // dv_i/dt from the Monaghan viscosity (2.26)
        double work = 0.0;              // m_i de_i/dt from pressure (2.25)
        double heat = 0.0;              // de_i/dt from the viscosity
        double div = 0.0, phi_max = 0.0;
        std::uint64_t visits = 0;
        PairBlock<D>& b = gather_block(i, rq);
        const std::size_t m = b.size();
        const double *hij_t = b.extra(0), *fac_t = b.kernels();
        kernel_.fac_n(b.r2s(), b.extra(0), b.extra(1), b.kernels(), m);
        for (std::size_t t = 0; t < m; ++t) {
          const std::uint32_t j = b.j(t);
          const Vec<D> xij = b.dx(t);
          const double r2 = b.r2(t), hij = hij_t[t], fac = fac_t[t];
          if (fac == 0.0) continue;  // outside the pair's support (or the particle itself)
          ++visits;
          const double w_j = Curved ? weight(j) : 1.0;
          const double pv = pv_i + w_j * ps_.p[j] * ps_.vol[j] * ps_.vol[j];
          const Vec<D> vij = vi - v[j];
          const double vx = vij.dot(xij);
          force += hu_adams_pressure_force<D>(pv_i, pv - pv_i, fac, xij);
          work += pressure_work_term(pv, fac, vx);
          if constexpr (Viscous) {
            const double eps2h2 = eps2 * hij * hij;
            const double pi = monaghan_pi(vx, r2, hij, eps2h2, 0.5 * (c_i + ps_.c[j]),
                                          0.5 * (rho_i + ps_.rho[j]), alpha, beta);
            if (pi != 0.0) {
              const double mj = Curved ? ps_.m[j] * 0.5 * (w_i + w_j) / w_i : ps_.m[j];
              av -= (mj * pi * fac) * xij;
              heat += viscous_heating_term(mj, pi, fac, vx);
              phi_max = std::max(phi_max, std::abs(hij * vx / (r2 + eps2h2)));  // phi_ij (2.28)
            }
          }
          if constexpr (Continuity) div += continuity_rate_term<D>(ps_.vol[j], fac, xij, vij);
        }
        acc_[i] = force / (w_i * ps_.m[i]) + av + gravity_;
        de_[i] = work / (w_i * ps_.m[i]) + heat;
        drho_[i] = Continuity ? rho_i * div : 0.0;
        if constexpr (Curved) {
          // The curvature parts: div u = du/dr + a u/r, -(1/rho) dp/dr = -(1/(w rho)) d(w p)/dr
          // + a p/(rho r) (the hoop term).
          const double r_i = std::max(x[i][0], r_min);
          const double p_rho_r = ps_.p[i] / (rho_i * r_i);
          acc_[i][0] += a * p_rho_r;
          de_[i] -= a * p_rho_r * vi[0];
          if constexpr (Continuity) drho_[i] -= a * rho_i * vi[0] / r_i;
        }
        phi_max_[i] = phi_max;
        return visits;
      },
      1);  // + 1: the particle itself
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::force_pass() {
  dispatch(
      [&]<bool Continuity, bool Viscous, bool Curved>() {
        force_pass_impl<Continuity, Viscous, Curved>();
      },
      cfg_.density == DensityModel::continuity, cfg_.viscosity == ViscosityModel::monaghan,
      geometry_ != Geometry::planar);
}

template <int D, class Kernel>
DtLimits ShockStage<D, Kernel>::compute_dt() const {
  // Acoustic limit per particle with the viscous signal speed of Monaghan (1992):
  //   dt <= C h_i / (c_i + |v_i| + 0.6 (alpha c_i + beta max_j phi_ij)),
  // and the force limit F sqrt(h_i/|a_i|); the smallest over all particles of all ranks.
  const double alpha = cfg_.viscosity == ViscosityModel::monaghan ? cfg_.av_alpha : 0.0;
  const double beta = cfg_.viscosity == ViscosityModel::monaghan ? cfg_.av_beta : 0.0;
  double local[2] = {std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    const double s = ps_.c[i] + ps_.v[i].norm() + 0.6 * (alpha * ps_.c[i] + beta * phi_max_[i]);
    if (s > 0) local[0] = std::min(local[0], ps_.h[i] / s);
    const double a = acc_[i].norm();
    if (a > 0) local[1] = std::min(local[1], std::sqrt(ps_.h[i] / a));
  }
  double global[2];
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MIN, comm_);
  DtLimits l;
  l.acoustic = cfg_.cfl * global[0];
  l.force = cfg_.force_factor * global[1];
  return l;
}

template <int D, class Kernel>
DtLimits ShockStage<D, Kernel>::initial_dt_estimate(const CaseConfig& cfg) {
  double c_max = 0;
  for (const auto& m : cfg.materials) {
    const Eos eos = m.eos_model();
    const JwlEos* j = explosive_eos(eos);
    const double e = j ? j->e0 : 0.0;
    c_max = std::max(c_max, evaluate_eos(eos, m.density, e).c);
  }
  return stable_dt(cfg.h(), c_max, 0.0, 0.0, 0.0,
                   DtFactors{cfg.viscous_factor, cfg.cfl, cfg.force_factor});
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::save_step_start() {
  const std::size_t n = ps_.n_owned;
  e_start_.assign(ps_.e.begin(), ps_.e.begin() + n);
  m_start_.assign(ps_.m.begin(), ps_.m.begin() + n);
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::advance_extra(double frac_dt) {
  for (std::size_t i = 0; i < ps_.n_owned; ++i) ps_.e[i] = e_start_[i] + frac_dt * de_[i];
}

template <int D, class Kernel>
void ShockStage<D, Kernel>::after_move() {
  if (geometry_ == Geometry::planar) return;
  const double r_min = 1e-3 * cfg_.spacing;
  for (std::size_t i = 0; i < ps_.n_owned; ++i)
    ps_.m[i] = m_start_[i] * line_mass_factor(geometry_, std::max(start_.x[i][0], r_min),
                                              std::max(ps_.x[i][0], r_min));
}

template <int D, class Kernel>
GaugeReading ShockStage<D, Kernel>::read_pressure(const std::vector<GaugePoint>& gauges) const {
  // Each particle's own h (the gauge point has none): W(x - x_j, h_j).
  return {eval_t_,
          read_gauges<D>(
              gauges, cells_, this->support_ * this->support_, ps_.vol, ps_.p,
              [this](const Vec<D>& x) { return decomp_.owner(x); },
              [this](std::uint32_t j, double r2) { return kernel_.w(r2, ps_.h[j]); }, comm_)};
}

template <int D, class Kernel>
EnergyBudget ShockStage<D, Kernel>::energy() const {
  double local[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < ps_.n_owned; ++i) {
    const double m = ps_.m[i] * shell_measure(geometry_, ps_.x[i][0]);  // the shell's mass
    local[0] += 0.5 * m * ps_.v[i].squaredNorm();
    local[1] += m * ps_.e[i];
    if (const JwlEos* j = explosive_eos(eos_[ps_.mat[i]])) {
      local[3] += m * j->e0;
      if (ps_.phase[i] != static_cast<std::uint8_t>(Phase::explosive)) local[2] += m * j->e0;
    }
  }
  double g[4];
  MPI_Allreduce(local, g, 4, MPI_DOUBLE, MPI_SUM, comm_);
  return EnergyBudget{g[0], g[1], g[2], g[3]};
}

}  // namespace uwx
