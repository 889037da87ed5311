#pragma once
// Pressure gauges: a field read at fixed points by kernel interpolation with the Shepard
// normalisation, f(x) = sum_j V_j f_j W(x - x_j, h_j) / sum_j V_j W(x - x_j, h_j) (thesis §2.2,
// eq. 2.9 normalised), from owned, halo and mirror particles in the cell list. The rank whose box
// holds a gauge reads it alone, in the cell list's fixed neighbour order, and the others add
// zeros: the same bits on any number of ranks.
#include <mpi.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/vec.hpp"
#include "nbr/cell_list.hpp"

namespace uwx {

struct GaugePoint {
  std::string name;
  std::array<double, 3> x{0, 0, 0};
};

/// What the gauges read, and the time of the state they read.
struct GaugeReading {
  double t = 0.0;
  std::vector<double> values;
};

/// The Shepard-normalised interpolation of `field` at x; `w(j, r2)` is the kernel value of
/// particle j at squared distance r2 (its own h for a variable smoothing length). Returns NaN
/// where no particle is within `radius2` (a gauge in a void).
template <int D, class WeightFn>
double interpolate_at(const CellList<D>& cells, const Vec<D>& x, double radius2,
                      const std::vector<double>& vol, const std::vector<double>& field,
                      WeightFn&& w) {
  double num = 0.0, den = 0.0;
  cells.for_each_neighbour(x, radius2, [&](std::uint32_t j, const Vec<D>&, double r2) {
    const double vw = vol[j] * w(j, r2);
    num += vw * field[j];
    den += vw;
  });
  return den > 0.0 ? num / den : std::nan("");
}

/// Read every gauge (collective): `owner(x)` the rank whose box holds x. The values, equal on
/// every rank, in the order of `gauges`.
template <int D, class OwnerFn, class WeightFn>
std::vector<double> read_gauges(const std::vector<GaugePoint>& gauges, const CellList<D>& cells,
                                double radius2, const std::vector<double>& vol,
                                const std::vector<double>& field, OwnerFn&& owner, WeightFn&& w,
                                MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::vector<double> v(gauges.size(), 0.0);
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = gauges[g].x[d];
    if (owner(x) != rank) continue;
    v[g] = interpolate_at<D>(cells, x, radius2, vol, field, w);
  }
  // One owner per gauge: a sum of one value and zeros is exact (NaN travels as it is).
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm);
  return v;
}

}  // namespace uwx
