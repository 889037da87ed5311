#pragma once
// Renormalised Gaussian kernel with compact support 3h (Morris 1996; thesis eq. 2.19).
//   W(r, h) = alpha_D [exp(-q^2) - exp(-9)],  q = r/h <= 3.
// alpha_D makes the integral over the support exactly 1:
//   1D: 1 / (h   [sqrt(pi) erf(3) - 6 e^-9])
//   2D: 1 / (h^2 pi [1 - 10 e^-9])                   (the thesis's form)
//   3D: 1 / (h^3 [pi^1.5 erf(3) - 42 pi e^-9])
// (derivation: integrate (e^-q^2 - e^-9) over the 3-ball of dimension D; docs/theory.md).
#include <cmath>
#include <cstddef>
#include <numbers>

#include "kernel/vector_exp.hpp"

namespace uwx {

template <int D>
struct GaussianKernel {
  static constexpr double support = 3.0;  ///< compact support radius in units of h
  static constexpr const char* name = "gaussian";
  static constexpr double e9 = 1.2340980408667956e-04;  ///< e^-9, W's shift to zero at 3h

  double h = 1.0, inv_h2 = 1.0, alpha = 1.0, radius = 3.0, radius2 = 9.0;

  explicit GaussianKernel(double h_) { set_h(h_); }

  static double unit_norm() {
    const double pi = std::numbers::pi, em9 = std::exp(-9.0);
    if constexpr (D == 1) return 1.0 / (std::sqrt(pi) * std::erf(3.0) - 6.0 * em9);
    if constexpr (D == 2) return 1.0 / (pi * (1.0 - 10.0 * em9));
    if constexpr (D == 3) return 1.0 / (std::pow(pi, 1.5) * std::erf(3.0) - 42.0 * pi * em9);
  }

  void set_h(double h_) {
    h = h_;
    inv_h2 = 1.0 / (h * h);
    double hd = h;
    for (int d = 1; d < D; ++d) hd *= h;
    alpha = unit_norm() / hd;
    radius = support * h;
    radius2 = radius * radius;
  }

  /// W(r) for r >= 0 (zero outside the support).
  double w(double r) const {
    if (r >= radius) return 0.0;
    return alpha * (std::exp(-r * r * inv_h2) - std::exp(-9.0));
  }
  /// W from the squared distance (what the pair loop has at hand).
  double w_r2(double r2) const {
    if (r2 >= radius2) return 0.0;
    return alpha * (std::exp(-r2 * inv_h2) - e9);
  }
  /// (dW/dr)/r, so that grad_i W_ij = fac * (x_i - x_j).
  double fac_r2(double r2) const {
    if (r2 >= radius2) return 0.0;
    return -2.0 * alpha * inv_h2 * std::exp(-r2 * inv_h2);
  }
  double fac(double r) const { return fac_r2(r * r); }
  /// w_r2 and fac_r2 of n squared distances, the same bits, the exps several at a time.
  void w_r2_n(const double* r2, double* w, std::size_t n) const {
    for (std::size_t t = 0; t < n; ++t) w[t] = -r2[t] * inv_h2;
    exp_n(w, w, n);
    for (std::size_t t = 0; t < n; ++t) w[t] = r2[t] >= radius2 ? 0.0 : alpha * (w[t] - e9);
  }
  void fac_r2_n(const double* r2, double* fac, std::size_t n) const {
    for (std::size_t t = 0; t < n; ++t) fac[t] = -r2[t] * inv_h2;
    exp_n(fac, fac, n);
    for (std::size_t t = 0; t < n; ++t)
      fac[t] = r2[t] >= radius2 ? 0.0 : -2.0 * alpha * inv_h2 * fac[t];
  }
  /// dW/dr.
  double dw(double r) const { return fac(r) * r; }
};

}  // namespace uwx
