#pragma once
// Fixed-size vectors for D = 1, 2, 3 (Eigen), and the small box type used by walls and cell lists.
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace uwx {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

/// Axis-aligned box [lo, hi] in D dimensions.
template <int D>
struct Box {
  Vec<D> lo = Vec<D>::Zero();
  Vec<D> hi = Vec<D>::Zero();

  Vec<D> extent() const { return hi - lo; }
  bool contains(const Vec<D>& x) const {
    for (int d = 0; d < D; ++d)
      if (!(x[d] >= lo[d] && x[d] <= hi[d])) return false;
    return true;
  }
};

/// a . b summed as Eigen's dot() sums it, (a0 b0 + a1 b1) + a2 b2, over plain numbers: the same
/// bits in a loop the compiler can vectorise (it does not over Eigen's fixed-size vectors)
/// (the first D components of a and b used).
template <int D>
inline double dot(double a0, double a1, double a2, double b0, double b1, double b2) {
  if constexpr (D == 1) return a0 * b0;
  if constexpr (D == 2) return a0 * b0 + a1 * b1;
  if constexpr (D == 3) return (a0 * b0 + a1 * b1) + a2 * b2;
}

/// A D-vector from up to three components (extra ones ignored).
template <int D>
Vec<D> make_vec(const std::array<double, 3>& a) {
  Vec<D> v;
  for (int d = 0; d < D; ++d) v[d] = a[d];
  return v;
}

}  // namespace uwx
