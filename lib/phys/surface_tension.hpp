#pragma once
// Continuum surface force in the SPH form of Adami, Hu & Adams (2010), "A new surface-tension
// formulation for multi-phase SPH using a reproducing divergence approximation", J. Comput. Phys.
// 229, 5011-5021. The colour C is 1 in the gas and 0 in the liquid (one colour for both phases,
// so the normals of all particles point into the gas and n_ij = n_i - n_j for every pair).
//   colour gradient  grad C_i = 1/V_i sum_j (V_i^2 + V_j^2) Ctilde_ij grad_i W_ij     (eq. 9)
//                    Ctilde_ij = (rho_j C_i + rho_i C_j)/(rho_i + rho_j) - C_i (difference form:
//                    exactly zero between particles of one phase)
//   normal           n_i = grad C_i / |grad C_i|, used where |grad C_i| > eps/h        (eq. 13)
//   curvature        kappa_i = -div n_i = D sum_j phi_ij (n_i - n_j) . grad_i W_ij V_j
//                              / sum_j phi_ij |x_ij| |grad_i W_ij| V_j                (eq. 14)
//                    (the sign for grad_i W_ij = fac x_ij, x_ij = x_i - x_j)
//   force            m_i dv_i/dt = V_i sigma kappa_i grad C_i                          (eq. 16)
// phi_ij = 1 where both normals are defined. kappa > 0 for a convex gas bubble (C = 1 inside).
#include <cmath>

#include "core/vec.hpp"

namespace uwx {

/// Pair term of the colour gradient (times V_i): (V_i^2 + V_j^2) Ctilde_ij grad_i W_ij.
template <int D>
inline Vec<D> colour_gradient_term(double ci, double cj, double rho_i, double rho_j, double vi2_vj2,
                                   double fac, const Vec<D>& xij) {
  const double ct = (rho_j * ci + rho_i * cj) / (rho_i + rho_j) - ci;  // Adami et al. 2010 eq. 9
  return (vi2_vj2 * ct * fac) * xij;
}

/// Numerator and denominator pair terms of the reproducing-divergence curvature (Adami et al.
/// 2010 eq. 14); num and den are summed over j, kappa_i = D num/den.
template <int D>
inline void curvature_terms(const Vec<D>& ni, const Vec<D>& nj, double vj, double fac, double r2,
                            const Vec<D>& xij, double& num, double& den) {
  num += (ni - nj).dot(xij) * fac * vj;
  den += std::abs(fac) * r2 * vj;  // |x_ij| |grad W_ij| = |fac| r^2
}

}  // namespace uwx
