#pragma once
// Interface sharpness force between particles of different phases (thesis eq. 2.33; after
// Colagrossi & Landrini 2003 and Grenier et al. 2009): a repulsion along the pressure-force
// direction with |p| in place of p, scaled by a small coefficient (0.08 in the thesis).
// Returned is the pair's contribution to m_i dv_i/dt (m_i = rho_i V_i); grad_i W_ij = fac x_ij.
#include <cmath>

#include "core/vec.hpp"

namespace uwx {

template <int D>
inline Vec<D> interface_sharpness_force(double coeff, double abs_pi_vi2, double abs_pj_vj2,
                                        double fac, const Vec<D>& xij) {
  return -coeff * (abs_pi_vi2 + abs_pj_vj2) * fac * xij;  // thesis eq. 2.33
}

}  // namespace uwx
