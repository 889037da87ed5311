#pragma once
// A kernel over n squared distances at once, for the pair loops' blocks (nbr/pair_block.hpp):
// the Gaussian's own w_r2_n / fac_r2_n (exp_n), else the kernel's w_r2 / fac_r2 in a loop the
// compiler vectorises (the square root is exact in every lane). Each value has the bits the
// kernel's one-pair function gives.
#include <cstddef>

namespace uwx {

template <class Kernel>
void kernel_w_r2_n(const Kernel& k, const double* r2, double* w, std::size_t n) {
  if constexpr (requires { k.w_r2_n(r2, w, n); })
    k.w_r2_n(r2, w, n);
  else
    for (std::size_t t = 0; t < n; ++t) w[t] = k.w_r2(r2[t]);
}

template <class Kernel>
void kernel_fac_r2_n(const Kernel& k, const double* r2, double* fac, std::size_t n) {
  if constexpr (requires { k.fac_r2_n(r2, fac, n); })
    k.fac_r2_n(r2, fac, n);
  else
    for (std::size_t t = 0; t < n; ++t) fac[t] = k.fac_r2(r2[t]);
}

}  // namespace uwx
