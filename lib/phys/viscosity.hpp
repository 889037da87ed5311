#pragma once
// Viscous pair terms.
#include <cstddef>

#include "core/vec.hpp"

namespace uwx {

/// Hu & Adams (2006) inter-particle viscosity (thesis eq. 2.29), contribution to m_i dv_i/dt:
///   2 eta_i eta_j/(eta_i + eta_j) (V_i^2 + V_j^2) (x_ij . grad W_ij)/(r^2 + (eps h)^2) v_ij
template <int D>
inline Vec<D> hu_adams_viscous_force(double eta_i, double eta_j, double vi2, double vj2, double fac,
                                     double r2, double eps2h2, const Vec<D>& vij) {
  const double eta = eta_i + eta_j > 0 ? 2.0 * eta_i * eta_j / (eta_i + eta_j) : 0.0;
  return eta * (vi2 + vj2) * (fac * r2 / (r2 + eps2h2)) * vij;
}

/// Monaghan (1992) artificial viscosity Pi_ij of an approaching pair (x_ij . v_ij = vx < 0).
inline double monaghan_pi_approaching(double vx, double r2, double h, double eps2h2, double cbar,
                                      double rhobar, double alpha, double beta) {
  const double phi = h * vx / (r2 + eps2h2);
  return (-alpha * cbar * phi + beta * phi * phi) / rhobar;
}

/// Monaghan (1992) artificial viscosity Pi_ij (thesis eqs. 2.27-2.28); zero for receding pairs.
///   phi = h u_ij.x_ij/(r^2 + (eps h)^2),  Pi = (-alpha cbar phi + beta phi^2)/rhobar
inline double monaghan_pi(double vx, double r2, double h, double eps2h2, double cbar, double rhobar,
                          double alpha, double beta) {
  if (vx >= 0.0) return 0.0;
  return monaghan_pi_approaching(vx, r2, h, eps2h2, cbar, rhobar, alpha, beta);
}

/// monaghan_pi over n pairs, computed for every pair and then selected: a loop the compiler
/// vectorises. The same bits as monaghan_pi pair by pair.
inline void monaghan_pi_n(const double* vx, const double* r2, double h, double eps2h2,
                          const double* cbar, const double* rhobar, double alpha, double beta,
                          double* pi, std::size_t n) {
  for (std::size_t t = 0; t < n; ++t) {
    const double p =
        monaghan_pi_approaching(vx[t], r2[t], h, eps2h2, cbar[t], rhobar[t], alpha, beta);
    pi[t] = vx[t] >= 0.0 ? 0.0 : p;
  }
}

}  // namespace uwx
