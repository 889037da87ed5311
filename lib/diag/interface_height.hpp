#pragma once
// Height of a nearly horizontal liquid-gas interface, column by column: the domain's horizontal
// extent (axes 0 .. D-2) is cut into `columns` equal columns per axis; in each, the height (along
// the last axis, against gravity) is the midpoint between the highest liquid particle and the
// lowest gas particle. A column that lacks either phase has no height (NaN) and is counted.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/particles.hpp"

namespace uwx {

struct InterfaceProfile {
  std::vector<double> height;  ///< per column, index i0 + columns i1 + ... (NaN: no height)
  int missing = 0;             ///< columns without a liquid or a gas particle
  double mean = 0.0, rms = 0.0, min = 0.0, max = 0.0;  ///< over the columns with a height
  double spread() const { return max - min; }
};

/// Collective over `comm`, the owned particles only; lo, hi: the horizontal extent (the last
/// component is ignored). Phase::gas is the gas, every other phase the liquid.
template <int D>
InterfaceProfile interface_height(const ParticleSet<D>& ps, const Vec<D>& lo, const Vec<D>& hi,
                                  int columns, MPI_Comm comm) {
  static_assert(D >= 2, "an interface height needs a horizontal axis");
  std::size_t n = 1;
  for (int d = 0; d + 1 < D; ++d) n *= static_cast<std::size_t>(columns);
  const double inf = std::numeric_limits<double>::infinity();
  // Local: the negated top of the liquid (so that both reduce with MIN), the bottom of the gas.
  std::vector<double> local(2 * n, inf), global(2 * n);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    std::size_t k = 0, stride = 1;
    for (int d = 0; d + 1 < D; ++d) {
      const double s = (ps.x[i][d] - lo[d]) / (hi[d] - lo[d]);
      const int c = std::clamp(static_cast<int>(std::floor(s * columns)), 0, columns - 1);
      k += stride * static_cast<std::size_t>(c);
      stride *= static_cast<std::size_t>(columns);
    }
    const double y = ps.x[i][D - 1];
    if (ps.phase[i] == static_cast<std::uint8_t>(Phase::gas))
      local[2 * k + 1] = std::min(local[2 * k + 1], y);
    else
      local[2 * k] = std::min(local[2 * k], -y);
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(2 * n), MPI_DOUBLE, MPI_MIN, comm);
  InterfaceProfile out;
  out.height.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.min = inf;
  out.max = -inf;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (global[2 * k] == inf || global[2 * k + 1] == inf) {
      ++out.missing;
      continue;
    }
    const double y = 0.5 * (global[2 * k + 1] - global[2 * k]);
    out.height[k] = y;
    out.min = std::min(out.min, y);
    out.max = std::max(out.max, y);
    sum += y;
    sum2 += y * y;
  }
  const double m = static_cast<double>(n) - out.missing;
  if (m > 0) {
    out.mean = sum / m;
    out.rms = std::sqrt(std::max(0.0, sum2 / m - out.mean * out.mean));  // about the mean
  } else {
    out.min = out.max = std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

}  // namespace uwx
