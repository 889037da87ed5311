#pragma once
// Neighbour search among particles of different smoothing lengths (the bubble stage with
// refinement): the pair (i, j) interacts within K h_ij, h_ij = (h_i + h_j)/2 (Monaghan 1992).
//
// The particles are put in bands of h, band b holding h in (h_top/2^(b+1), h_top/2^b], and each
// band has its own grid, of cells as wide as the band's largest support and anchored at the
// global box, so that a fine particle scans fine cells and a coarse one reaches across several
// fine cells. Only occupied cells are stored (sorted by their linear index, found by binary
// search per row of cells), so a small refined region in a large domain costs memory for its
// particles only. Neighbours are visited band by band, then cell by cell in lexicographic
// order (z, y, x), then by key: a fixed order that does not depend on the storage order nor on
// the decomposition, as long as h_top and each band's largest h are the same on every rank
// (global maxima).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/vec.hpp"
#include "nbr/cell_list.hpp"

namespace uwx {

template <int D>
class LevelCells {
 public:
  static constexpr int kBands = 12;

  /// The band of h for the largest h h_top.
  static int band_of(double h, double h_top) {
    const int b = static_cast<int>(std::floor(std::log2(h_top / h)));
    return std::clamp(b, 0, kBands - 1);
  }

  /// Bin points [0, n) with smoothing lengths h; band_h[b] is band b's largest h over all ranks
  /// (0: empty) and K the kernel's support in units of h.
  void build(const std::vector<Vec<D>>& x, const std::vector<std::uint64_t>& key,
             const std::vector<double>& h, std::size_t n, const Box<D>& box, double K,
             const std::array<double, kBands>& band_h) {
    K_ = K;
    lo_ = box.lo;
    double h_top = 0.0;
    for (double b : band_h) h_top = std::max(h_top, b);
    std::array<std::vector<std::uint32_t>, kBands> members;
    for (std::size_t i = 0; i < n; ++i)
      members[band_of(h[i], h_top)].push_back(static_cast<std::uint32_t>(i));
    bands_.clear();
    for (int b = 0; b < kBands; ++b) {
      if (!(band_h[b] > 0)) continue;
      Band& g = bands_.emplace_back();
      g.h_max = band_h[b];
      const double cell = K * band_h[b];
      for (int d = 0; d < D; ++d) {
        const double ext = std::max(box.hi[d] - box.lo[d], cell);
        g.dims[d] =
            std::clamp<long>(static_cast<long>(std::floor(ext / (cell * (1 + 1e-9)))), 1, kMaxDim);
        g.inv_cell[d] = g.dims[d] / ext;
      }
      std::vector<std::pair<std::uint64_t, std::uint64_t>> order;  // (cell, key) per member
      order.reserve(members[b].size());
      std::vector<std::uint32_t>& mem = members[b];
      for (const std::uint32_t i : mem) order.emplace_back(g.cell_index(x[i], lo_), key[i]);
      std::vector<std::uint32_t> perm(mem.size());
      for (std::uint32_t k = 0; k < perm.size(); ++k) perm[k] = k;
      std::sort(perm.begin(), perm.end(),
                [&](std::uint32_t a, std::uint32_t c) { return order[a] < order[c]; });
      g.idx.resize(mem.size());
      g.xs.resize(mem.size());
      g.hs.resize(mem.size());
      g.cells.clear();
      g.start.clear();
      for (std::size_t k = 0; k < perm.size(); ++k) {
        const std::uint64_t c = order[perm[k]].first;
        if (g.cells.empty() || g.cells.back() != c) {
          g.cells.push_back(c);
          g.start.push_back(static_cast<std::uint32_t>(k));
        }
        g.idx[k] = mem[perm[k]];
        g.xs[k] = x[mem[perm[k]]];
        g.hs[k] = h[mem[perm[k]]];
      }
      g.start.push_back(static_cast<std::uint32_t>(perm.size()));
      g.lo = Vec<D>::Constant(std::numeric_limits<double>::infinity());
      g.hi = -g.lo;
      for (const Vec<D>& p : g.xs) {
        g.lo = g.lo.cwiseMin(p);
        g.hi = g.hi.cwiseMax(p);
      }
      // The band's own cell list for the queries of its own h: the band grid's cells (anchored
      // at the global box, so the visiting order is every rank's) over the band's bounding box.
      if (!mem.empty()) {
        std::vector<Vec<D>> bx(mem.size());
        std::vector<std::uint64_t> bkey(mem.size());
        for (std::size_t k = 0; k < mem.size(); ++k) {
          bx[k] = x[mem[k]];
          bkey[k] = key[mem[k]];
        }
        g.members = mem;
        std::array<long, 3> first{0, 0, 0}, dims{1, 1, 1};
        for (int d = 0; d < D; ++d) {
          first[d] = g.coord(g.lo[d], lo_[d], d);
          dims[d] = g.coord(g.hi[d], lo_[d], d) - first[d] + 1;
        }
        g.same.build_window(bx, bkey, mem.size(), lo_, g.inv_cell, first, dims);
        g.one_h = std::all_of(g.hs.begin(), g.hs.end(), [&](double v) { return v == g.h_max; });
      }
    }
  }

  /// Calls f(j, x_i - x_j, r^2) for every point j with r^2 < (K h_ij)^2 (the point itself
  /// included), in the fixed order; hi the smoothing length of the querying point. With
  /// slack > 0 also those of another h within K h_i + slack max(h_i, h_j) (the summation
  /// density's reach to the lattice sites of another level, adapt/level_lattice.hpp).
  template <class F>
  void for_each_neighbour(const Vec<D>& xi, double hi, F&& f, double slack = 0.0) const {
    for (const Band& g : bands_) {
      const double reach =
          slack > 0 && g.h_max != hi
              ? std::max(0.5 * K_ * (hi + g.h_max), K_ * hi + slack * std::max(hi, g.h_max))
              : 0.5 * K_ * (hi + g.h_max);
      if (g.one_h && g.h_max == hi) {  // one h: the uniform cell list's fast query
        const double r = K_ * hi;
        g.same.for_each_neighbour(xi, r * r, [&](std::uint32_t k, const Vec<D>& dx, double r2) {
          f(g.members[k], dx, r2);
        });
        continue;
      }
      bool apart = false;  // the band's points all farther than reach along an axis
      for (int d = 0; d < D; ++d)
        apart = apart || xi[d] + reach < g.lo[d] || xi[d] - reach > g.hi[d];
      if (apart) continue;
      std::array<long, 3> lo{0, 0, 0}, hi_c{0, 0, 0};
      for (int d = 0; d < D; ++d) {
        lo[d] = g.coord(xi[d] - reach, lo_[d], d);
        hi_c[d] = g.coord(xi[d] + reach, lo_[d], d);
      }
      for (long cz = lo[2]; cz <= hi_c[2]; ++cz)
        for (long cy = lo[1]; cy <= hi_c[1]; ++cy) {
          const std::uint64_t row = static_cast<std::uint64_t>((cz * g.dims[1] + cy) * g.dims[0]);
          const std::uint64_t first = row + static_cast<std::uint64_t>(lo[0]);
          const std::uint64_t last = row + static_cast<std::uint64_t>(hi_c[0]);
          auto c = std::lower_bound(g.cells.begin(), g.cells.end(), first);
          for (; c != g.cells.end() && *c <= last; ++c) {
            const std::size_t ci = static_cast<std::size_t>(c - g.cells.begin());
            for (std::uint32_t k = g.start[ci], e = g.start[ci + 1]; k < e; ++k) {
              const Vec<D> dx = xi - g.xs[k];
              const double r2 = dx.squaredNorm();
              const double hj = g.hs[k];
              const double s = slack > 0 && hj != hi ? std::max(0.5 * K_ * (hi + hj),
                                                                K_ * hi + slack * std::max(hi, hj))
                                                     : 0.5 * K_ * (hi + hj);
              if (r2 < s * s) f(g.idx[k], dx, r2);
            }
          }
        }
    }
  }

  std::size_t bands() const { return bands_.size(); }

 private:
  static constexpr long kMaxDim = 1L << 20;  ///< cells per axis (the linear index fits 64 bits)

  struct Band {
    double h_max = 0.0;
    std::array<long, 3> dims{1, 1, 1};
    std::array<double, 3> inv_cell{1, 1, 1};
    std::vector<std::uint64_t> cells;    ///< occupied cells' linear indices, ascending
    std::vector<std::uint32_t> start;    ///< cells[c]'s points are [start[c], start[c + 1])
    std::vector<std::uint32_t> idx;      ///< point indices in (cell, key) order
    std::vector<Vec<D>> xs;              ///< their positions
    std::vector<double> hs;              ///< and smoothing lengths
    Vec<D> lo, hi;                       ///< the bounding box of xs
    std::vector<std::uint32_t> members;  ///< point indices in the order `same` was built from
    CellList<D> same;                    ///< the points of the band, for queries of h = h_max
    bool one_h = false;                  ///< every point of the band has h = h_max

    long coord(double x, double lo, int d) const {
      const long c = static_cast<long>(std::floor((x - lo) * inv_cell[d]));
      return std::clamp(c, 0L, dims[d] - 1);
    }
    std::uint64_t cell_index(const Vec<D>& x, const Vec<D>& lo) const {
      std::uint64_t idx = 0;
      for (int d = D - 1; d >= 0; --d)
        idx = idx * static_cast<std::uint64_t>(dims[d]) +
              static_cast<std::uint64_t>(coord(x[d], lo[d], d));
      return idx;
    }
  };

  double K_ = 0.0;
  Vec<D> lo_ = Vec<D>::Zero();
  std::vector<Band> bands_;
};

}  // namespace uwx
