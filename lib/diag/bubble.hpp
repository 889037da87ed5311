#pragma once
// Gas-bubble diagnostics (bubble.csv): volume (2D: area) and equivalent radius, centroid, mean
// rise velocity, top and bottom, and in 2D the circularity of Hysing et al. (2009):
//   circularity = perimeter of the area-equivalent circle / perimeter of the bubble,
// the bubble being the 0.5 contour of the colour field C(x) = sum_gas V_j W(x - x_j) on a grid
// (marching squares). The computation runs on rank 0 over the gas particles gathered in id order
// and its result is broadcast, so it does not depend on the rank count.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "core/particles.hpp"

namespace uwx {

struct BubbleMetrics {
  double volume = 0.0;        ///< sum of the gas volumes [m^D]
  double radius_equiv = 0.0;  ///< radius of the circle (sphere) of that area (volume) [m]
  std::array<double, 3> centroid{0, 0, 0};
  std::array<double, 3> velocity{0, 0, 0};  ///< volume-weighted mean velocity [m/s]
  double rise_velocity = 0.0;               ///< velocity along the last axis [m/s]
  double circularity = std::numeric_limits<double>::quiet_NaN();  ///< 2D only
  double top = 0.0, bottom = 0.0;  ///< extent of the gas along the last axis [m]
};

/// Length and enclosed area of the c = level contour of a nodal field f on an nx x ny grid
/// (node (i, j) at (x0 + i dx, y0 + j dx), f[i + nx j]), by marching squares with linear
/// interpolation on the cell edges; saddle cells are split by the cell-centre mean. Each segment
/// is oriented with the inside (f > level) on its left, so the shoelace sum gives the area.
inline void contour_length_area(const std::vector<double>& f, int nx, int ny, double x0, double y0,
                                double dx, double level, double* length, double* area) {
  double len = 0.0, a2 = 0.0;
  auto node = [&](int i, int j) { return f[static_cast<std::size_t>(i) + nx * j] - level; };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      // Corners counter-clockwise: (i,j), (i+1,j), (i+1,j+1), (i,j+1).
      const double v[4] = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
      const double cx[4] = {0, 1, 1, 0}, cy[4] = {0, 0, 1, 1};
      int mask = 0;
      // Not `mask |= (v[k] > 0) << k`: GCC 12 with -fsanitize=undefined reads an uninitialised
      // copy of k in that form (the checked build, scripts/sanitize, then fails).
      for (int k = 0; k < 4; ++k)
        if (v[k] > 0) mask |= 1 << k;
      if (mask == 0 || mask == 15) continue;
      // Crossing points on the four edges k: corner k -> corner k+1.
      double px[4], py[4];
      bool cut[4];
      for (int k = 0; k < 4; ++k) {
        const int l = (k + 1) % 4;
        cut[k] = (v[k] > 0) != (v[l] > 0);
        if (!cut[k]) continue;
        const double s = v[k] / (v[k] - v[l]);
        px[k] = x0 + (i + cx[k] + s * (cx[l] - cx[k])) * dx;
        py[k] = y0 + (j + cy[k] + s * (cy[l] - cy[k])) * dx;
      }
      // Walking the cell boundary counter-clockwise, an "out" edge goes from an inside corner to
      // an outside one, an "in" edge the other way. A segment runs from a crossing on an out edge
      // to one on an in edge: the inside is then on its left.
      int outs[2] = {-1, -1}, ins[2] = {-1, -1}, no = 0, ni = 0;
      for (int k = 0; k < 4; ++k) {
        if (!cut[k]) continue;
        if (v[k] > 0)
          outs[no++] = k;
        else
          ins[ni++] = k;
      }
      auto segment = [&](int e_out, int e_in) {
        const double ax = px[e_out], ay = py[e_out], bx = px[e_in], by = py[e_in];
        len += std::hypot(bx - ax, by - ay);
        a2 += ax * by - bx * ay;
      };
      if (no == 1) {
        segment(outs[0], ins[0]);
        continue;
      }
      // Saddle: with the centre inside, the segments cut off the outside corners (in edge k pairs
      // with out edge k - 1); with it outside, the inside corners (in edge k with out edge k + 1).
      const bool centre_in = v[0] + v[1] + v[2] + v[3] > 0;
      for (int s = 0; s < 2; ++s) segment(centre_in ? (ins[s] + 3) % 4 : (ins[s] + 1) % 4, ins[s]);
    }
  *length = len;
  *area = 0.5 * a2;
}

/// The metrics of the gas particles x, v, vol (in a fixed order); `w_r2(r2)` the kernel and
/// `support` its radius; the 2D grid has spacing grid_dx (0: no contour, circularity NaN).
template <int D, class Kernel>
BubbleMetrics bubble_metrics(const std::vector<Vec<D>>& x, const std::vector<Vec<D>>& v,
                             const std::vector<double>& vol, const Kernel& kernel, double grid_dx) {
  BubbleMetrics b;
  if (x.empty()) return b;
  Vec<D> xs = Vec<D>::Zero(), vs = Vec<D>::Zero();
  b.top = -std::numeric_limits<double>::infinity();
  b.bottom = std::numeric_limits<double>::infinity();
  Vec<D> lo = x[0], hi = x[0];
  for (std::size_t k = 0; k < x.size(); ++k) {
    b.volume += vol[k];
    xs += vol[k] * x[k];
    vs += vol[k] * v[k];
    b.top = std::max(b.top, x[k][D - 1]);
    b.bottom = std::min(b.bottom, x[k][D - 1]);
    lo = lo.cwiseMin(x[k]);
    hi = hi.cwiseMax(x[k]);
  }
  for (int d = 0; d < D; ++d) {
    b.centroid[d] = xs[d] / b.volume;
    b.velocity[d] = vs[d] / b.volume;
  }
  b.rise_velocity = b.velocity[D - 1];
  b.radius_equiv = D == 1   ? 0.5 * b.volume
                   : D == 2 ? std::sqrt(b.volume / std::numbers::pi)
                            : std::cbrt(3.0 * b.volume / (4.0 * std::numbers::pi));
  if (D == 2 && grid_dx > 0) {
    const double R = kernel.radius;
    const double x0 = lo[0] - R - grid_dx, y0 = lo[1] - R - grid_dx;
    const int nx = static_cast<int>(std::ceil((hi[0] - lo[0] + 2 * R) / grid_dx)) + 3;
    const int ny = static_cast<int>(std::ceil((hi[1] - lo[1] + 2 * R) / grid_dx)) + 3;
    std::vector<double> c(static_cast<std::size_t>(nx) * ny, 0.0);
    const int reach = static_cast<int>(std::ceil(R / grid_dx));
    for (std::size_t k = 0; k < x.size(); ++k) {  // scatter, in the particles' order
      const int ic = static_cast<int>(std::lround((x[k][0] - x0) / grid_dx));
      const int jc = static_cast<int>(std::lround((x[k][1] - y0) / grid_dx));
      for (int j = std::max(0, jc - reach); j <= std::min(ny - 1, jc + reach); ++j)
        for (int i = std::max(0, ic - reach); i <= std::min(nx - 1, ic + reach); ++i) {
          const double ddx = x0 + i * grid_dx - x[k][0], ddy = y0 + j * grid_dx - x[k][1];
          c[static_cast<std::size_t>(i) + nx * j] += vol[k] * kernel.w_r2(ddx * ddx + ddy * ddy);
        }
    }
    double length = 0, area = 0;
    contour_length_area(c, nx, ny, x0, y0, grid_dx, 0.5, &length, &area);
    b.circularity = length > 0 ? 2.0 * std::sqrt(std::numbers::pi * area) / length : 0.0;
  }
  return b;
}

/// A symmetry plane of the bubble: x[axis] = at (a mirror wall through it).
struct MirrorPlane {
  int axis = 0;
  double at = 0.0;
};

/// Append the mirror images of the gas particles [0, x.size()) across each plane in turn (the
/// images of earlier planes' images too: two planes give the four quarters), velocities
/// reflected: the whole bubble of which the particles are a half, a quarter or an octant.
template <int D>
void add_mirror_images(std::vector<Vec<D>>& x, std::vector<Vec<D>>& v, std::vector<double>& vol,
                       const std::vector<MirrorPlane>& planes) {
  for (const MirrorPlane& p : planes) {
    const std::size_t n = x.size();
    for (std::size_t k = 0; k < n; ++k) {
      Vec<D> xm = x[k], vm = v[k];
      xm[p.axis] = 2.0 * p.at - xm[p.axis];
      vm[p.axis] = -vm[p.axis];
      x.push_back(xm);
      v.push_back(vm);
      vol.push_back(vol[k]);
    }
  }
}

/// bubble_metrics over the owned particles of phase gas on all ranks (collective), with their
/// mirror images across `planes` (output.bubble_symmetry); `gas` picks them (every gas by
/// default).
template <int D, class Kernel>
BubbleMetrics measure_bubble(const ParticleSet<D>& ps, const Kernel& kernel, double grid_dx,
                             MPI_Comm comm, const std::vector<MirrorPlane>& planes = {},
                             BubbleGas gas = {}) {
  struct Gas {
    std::uint64_t id;
    double x[D], v[D], vol;
  };
  std::vector<Gas> mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    if (!gas(ps.phase[i], ps.mat[i])) continue;
    Gas g;
    std::memset(&g, 0, sizeof g);
    g.id = ps.id[i];
    for (int d = 0; d < D; ++d) {
      g.x[d] = ps.x[i][d];
      g.v[d] = ps.v[i][d];
    }
    g.vol = ps.vol[i];
    mine.push_back(g);
  }
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int bytes = static_cast<int>(mine.size() * sizeof(Gas));
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int k = 0; k < size && rank == 0; ++k) {
    displs[k] = total;
    total += counts[k];
  }
  std::vector<Gas> all(rank == 0 ? total / sizeof(Gas) : 0);
  MPI_Gatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE, 0,
              comm);
  BubbleMetrics b;
  if (rank == 0) {
    std::sort(all.begin(), all.end(), [](const Gas& a, const Gas& c) { return a.id < c.id; });
    std::vector<Vec<D>> x(all.size()), v(all.size());
    std::vector<double> vol(all.size());
    for (std::size_t k = 0; k < all.size(); ++k) {
      for (int d = 0; d < D; ++d) {
        x[k][d] = all[k].x[d];
        v[k][d] = all[k].v[d];
      }
      vol[k] = all[k].vol;
    }
    add_mirror_images<D>(x, v, vol, planes);
    b = bubble_metrics<D>(x, v, vol, kernel, grid_dx);
  }
  MPI_Bcast(&b, sizeof b, MPI_BYTE, 0, comm);
  return b;
}

}  // namespace uwx
