#pragma once
// The number density sigma = sum_j W(x_i - x_j) of a particle inside an infinite cubic lattice of
// spacing dx (thesis eq. 2.22 on the initial lattice). It differs from 1/dx^D by the kernel's
// lattice quadrature error (Gaussian, h = 1.2 dx, 3D: -1.5e-5; Wendland C2, h = 1.3 dx: +1 %);
// the summation-density stage gives each particle the mass rho / sigma so that its first
// density, m sigma, is the EOS density of its initial pressure exactly. With a stiff liquid a
// mass of rho dx^D instead shifts the pressure by rho c0^2 (sigma dx^D - 1) (1500 m/s water,
// Gaussian: -33 kPa).
#include <cmath>

namespace uwx {

template <int D, class Kernel>
double lattice_number_density(const Kernel& kernel, double dx) {
  const int n = static_cast<int>(std::ceil(kernel.radius / dx));
  double sigma = 0.0;
  int k[3] = {0, 0, 0};
  const int span = 2 * n + 1;
  int total = 1;
  for (int d = 0; d < D; ++d) total *= span;
  for (int idx = 0; idx < total; ++idx) {
    int rest = idx;
    double r2 = 0.0;
    for (int d = 0; d < D; ++d) {
      k[d] = rest % span - n;
      rest /= span;
      r2 += (k[d] * dx) * (k[d] * dx);
    }
    sigma += kernel.w_r2(r2);
  }
  return sigma;
}

}  // namespace uwx
