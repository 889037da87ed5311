#pragma once
// Variable smoothing length with the symmetric h_ij = (h_i + h_j)/2 (docs/theory.md "Shock-stage
// equations"; Monaghan 1992): W_ij = W(r_ij, h_ij) and grad_i W_ij = fac(r_ij, h_ij) x_ij, which is
// antisymmetric in i, j, so the pair sums conserve momentum and energy. From the kernel at h = 1:
//   W(r, h) = W1(r/h)/h^D,   fac(r, h) = (dW/dr)/r = fac1(r/h)/h^(D+2).
// The smoothing length follows the density, h_i = h0 (rho0/rho_i)^(1/D) = kappa (m_i/rho_i)^(1/D)
// with kappa = h0/dx (a lattice particle has m_i/rho0 = dx^D).
#include <cmath>
#include <cstddef>

#include "kernel/kernel_batch.hpp"

namespace uwx {

template <int D, class Kernel>
struct SymmetricKernel {
  Kernel unit{1.0};

  static double hd(double h) {
    if constexpr (D == 1) return h;
    if constexpr (D == 2) return h * h;
    if constexpr (D == 3) return h * h * h;
  }
  /// W(r, h_ij) from r^2.
  double w(double r2, double hij) const { return unit.w_r2(r2 / (hij * hij)) / hd(hij); }
  /// fac(r, h_ij) from r^2, so that grad_i W_ij = fac x_ij.
  double fac(double r2, double hij) const {
    return unit.fac_r2(r2 / (hij * hij)) / (hd(hij) * hij * hij);
  }
  /// w and fac of n pairs at once (kernel/kernel_batch.hpp), the same bits; q2: n scratch.
  void w_n(const double* r2, const double* hij, double* q2, double* w, std::size_t n) const {
    for (std::size_t t = 0; t < n; ++t) q2[t] = r2[t] / (hij[t] * hij[t]);
    kernel_w_r2_n(unit, q2, w, n);
    for (std::size_t t = 0; t < n; ++t) w[t] = w[t] / hd(hij[t]);
  }
  void fac_n(const double* r2, const double* hij, double* q2, double* fac, std::size_t n) const {
    for (std::size_t t = 0; t < n; ++t) q2[t] = r2[t] / (hij[t] * hij[t]);
    kernel_fac_r2_n(unit, q2, fac, n);
    for (std::size_t t = 0; t < n; ++t) fac[t] = fac[t] / (hd(hij[t]) * hij[t] * hij[t]);
  }
};

/// h = kappa (m/rho)^(1/D).
template <int D>
inline double smoothing_length(double kappa, double m, double rho) {
  const double v = m / rho;
  if constexpr (D == 1) return kappa * v;
  if constexpr (D == 2) return kappa * std::sqrt(v);
  if constexpr (D == 3) return kappa * std::cbrt(v);
}

}  // namespace uwx
