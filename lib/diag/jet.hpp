#pragma once
// The bubble on its axis of symmetry (jet.csv): where the gas fraction
//   f(s) = sum_gas V_j W(x(s) - x_j, h_j) / sum_all V_j W(x(s) - x_j, h_j)
// (the Shepard-normalised colour function, thesis eq. 2.9) crosses 1/2 along the axis x(s), the
// poles of the bubble and their axial velocities (the Shepard interpolation of v at the pole).
// The jet is the liquid that runs along the axis through the bubble: the far pole moving
// towards the near one (Blake & Gibson 1987); it has pierced the bubble when the axis holds no
// gas or two gas segments. The axis is where the symmetry planes of output.bubble_symmetry meet
// (two planes in 3D, one in 2D); the particles within a kernel support of it are gathered in id
// order with their mirror images, so the result does not depend on the rank count.
// The Kelvin impulse of the bubble, I = rho ∮_S phi n dS (Benjamin & Ellis 1966; Blake 1988),
// is taken as that of a sphere of the bubble's volume V translating at its centroid's velocity
// U, I = rho V U / 2 (the added mass rho V / 2 times U). It leaves out the part of the flow that
// a wall's or surface's image makes at the bubble (of order rho V u_image): most of the impulse
// early in the collapse, a few per cent by R ~ 0.3 Rmax, where the image model has built up
// nearly all of it (uwx-rp --wall-distance); so it is the impulse at the collapse.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/particles.hpp"
#include "decomp/ordered_sum.hpp"
#include "diag/bubble.hpp"

namespace uwx {

struct JetMetrics {
  double pole_lo = std::numeric_limits<double>::quiet_NaN();  ///< lowest f = 1/2 crossing [m]
  double pole_hi = std::numeric_limits<double>::quiet_NaN();  ///< highest f = 1/2 crossing [m]
  double v_lo = std::numeric_limits<double>::quiet_NaN();     ///< axial velocity at pole_lo [m/s]
  double v_hi = std::numeric_limits<double>::quiet_NaN();     ///< axial velocity at pole_hi [m/s]
  double gas_on_axis = 0.0;  ///< total length of the axis with f > 1/2 [m]
  int segments = 0;          ///< gas segments on the axis: 1 until the jet pierces the bubble
  /// Volume-weighted mean density of the liquid within a kernel support of the axis, over the
  /// gas's extent along it (the liquid about the bubble) [kg/m^3].
  double rho_liquid = std::numeric_limits<double>::quiet_NaN();
};

/// The Kelvin impulse of a sphere of volume V translating at U in a liquid of density rho:
/// its added mass rho V / 2 times U (Benjamin & Ellis 1966; Blake 1988).
inline double kelvin_impulse_sphere(double rho, double volume, double u) {
  return 0.5 * rho * volume * u;
}

/// Particles near the axis: positions, velocities, volumes, smoothing lengths, densities and
/// whether gas.
template <int D>
struct AxisParticles {
  std::vector<Vec<D>> x, v;
  std::vector<double> vol, h, rho;
  std::vector<std::uint8_t> gas;
};

/// The jet metrics of the particles `p` (their mirror images included) on the axis along
/// coordinate `axis` through `through` (its other coordinates), sampled every `ds` (0: a fifth
/// of the smallest h of the gas, a quarter of its spacing at h = 1.3 dx). Kernel is the SPH
/// kernel type, evaluated at each particle's own h.
template <int D, class Kernel>
JetMetrics jet_metrics(const AxisParticles<D>& p, int axis, const Vec<D>& through,
                       double ds = 0.0) {
  JetMetrics m;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, h_min = lo;
  for (std::size_t k = 0; k < p.x.size(); ++k)
    if (p.gas[k]) {
      lo = std::min(lo, p.x[k][axis] - Kernel::support * p.h[k]);
      hi = std::max(hi, p.x[k][axis] + Kernel::support * p.h[k]);
      h_min = std::min(h_min, p.h[k]);
    }
  if (!(lo < hi)) return m;
  if (!(ds > 0.0)) ds = 0.2 * h_min;
  if (p.rho.size() == p.x.size()) {
    double v = 0.0, vr = 0.0;
    for (std::size_t k = 0; k < p.x.size(); ++k)
      if (!p.gas[k] && p.x[k][axis] >= lo && p.x[k][axis] <= hi) {
        v += p.vol[k];
        vr += p.vol[k] * p.rho[k];
      }
    if (v > 0.0) m.rho_liquid = vr / v;
  }
  std::vector<Kernel> w;
  w.reserve(p.x.size());
  for (const double h : p.h) w.emplace_back(h);
  // Sample k at lo + k ds: the gas fraction there and, on request, the axial velocity.
  const auto sample = [&](double s, double* velocity) {
    Vec<D> at = through;
    at[axis] = s;
    double gas = 0.0, all = 0.0, mv = 0.0;
    for (std::size_t k = 0; k < p.x.size(); ++k) {
      const double vw = p.vol[k] * w[k].w_r2((p.x[k] - at).squaredNorm());
      all += vw;
      if (p.gas[k]) gas += vw;
      mv += vw * p.v[k][axis];
    }
    if (velocity) *velocity = all > 0 ? mv / all : std::numeric_limits<double>::quiet_NaN();
    return all > 0 ? gas / all : 0.0;
  };
  const long n = static_cast<long>(std::ceil((hi - lo) / ds)) + 1;
  double prev = sample(lo, nullptr), start = lo;
  for (long k = 1; k <= n; ++k) {
    const double s = lo + static_cast<double>(k) * ds;
    const double f = sample(s, nullptr);
    if ((prev > 0.5) != (f > 0.5)) {
      const double cross = s - ds + ds * (0.5 - prev) / (f - prev);  // linear between samples
      if (f > 0.5) {
        start = cross;
        if (m.segments == 0) m.pole_lo = cross;
        ++m.segments;
      } else {
        m.gas_on_axis += cross - start;
        m.pole_hi = cross;
      }
    }
    prev = f;
  }
  if (m.segments > 0) {
    (void)sample(m.pole_lo, &m.v_lo);
    (void)sample(m.pole_hi, &m.v_hi);
  }
  return m;
}

/// The axis where the planes meet: the coordinate none of them is normal to (-1: the planes do
/// not make an axis, i.e. not D - 1 planes on distinct coordinates), and a point on it.
template <int D>
int symmetry_axis(const std::vector<MirrorPlane>& planes, Vec<D>* through) {
  if (static_cast<int>(planes.size()) != D - 1) return -1;
  *through = Vec<D>::Zero();
  std::vector<bool> normal(D, false);
  for (const MirrorPlane& q : planes) {
    if (normal[q.axis]) return -1;
    normal[q.axis] = true;
    (*through)[q.axis] = q.at;
  }
  for (int d = 0; d < D; ++d)
    if (!normal[d]) return d;
  return -1;
}

/// jet_metrics over the owned particles of all ranks within a kernel support of the axis,
/// gathered in id order and mirrored across `planes` (collective; the same on every rank), the
/// axis sampled every `ds` (0: from the gas's smallest h). `gas` picks the bubble's particles;
/// every other particle counts as liquid.
template <int D, class Kernel>
JetMetrics measure_jet(const ParticleSet<D>& ps, const std::vector<MirrorPlane>& planes, int axis,
                       const Vec<D>& through, double ds, MPI_Comm comm, BubbleGas gas = {}) {
  constexpr int K = 2 * D + 4;  // x, v, volume, h, gas, density
  std::vector<IdValues<K>> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    double r2 = 0.0;
    for (int d = 0; d < D; ++d)
      if (d != axis) r2 += (ps.x[i][d] - through[d]) * (ps.x[i][d] - through[d]);
    const double reach = Kernel::support * ps.h[i];
    if (r2 >= reach * reach) continue;
    IdValues<K> n{};
    n.id = ps.id[i];
    for (int d = 0; d < D; ++d) {
      n.v[d] = ps.x[i][d];
      n.v[D + d] = ps.v[i][d];
    }
    n.v[2 * D] = ps.vol[i];
    n.v[2 * D + 1] = ps.h[i];
    n.v[2 * D + 2] = gas(ps.phase[i], ps.mat[i]) ? 1.0 : 0.0;
    n.v[2 * D + 3] = ps.rho[i];
    mine.push_back(n);
  }
  AxisParticles<D> p;
  for (const IdValues<K>& n : gather_by_id<K>(std::move(mine), comm)) {
    Vec<D> x, v;
    for (int d = 0; d < D; ++d) {
      x[d] = n.v[d];
      v[d] = n.v[D + d];
    }
    p.x.push_back(x);
    p.v.push_back(v);
    p.vol.push_back(n.v[2 * D]);
    p.h.push_back(n.v[2 * D + 1]);
    p.gas.push_back(n.v[2 * D + 2] == 1.0);
    p.rho.push_back(n.v[2 * D + 3]);
  }
  // The images (of the images too: the whole neighbourhood); each plane appends a copy of all
  // particles so far in their order, so h, the density and the phase repeat as they stand.
  add_mirror_images<D>(p.x, p.v, p.vol, planes);
  for (std::size_t q = 0; q < planes.size(); ++q) {
    const std::vector<double> h = p.h, rho = p.rho;
    const std::vector<std::uint8_t> gas_flag = p.gas;
    p.h.insert(p.h.end(), h.begin(), h.end());
    p.rho.insert(p.rho.end(), rho.begin(), rho.end());
    p.gas.insert(p.gas.end(), gas_flag.begin(), gas_flag.end());
  }
  return jet_metrics<D, Kernel>(p, axis, through, ds);
}

}  // namespace uwx
