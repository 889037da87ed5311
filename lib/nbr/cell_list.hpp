#pragma once
// Cell-linked list (the default neighbour search). Points are binned into a regular grid anchored
// at a fixed origin (the global domain, so every rank sees the same grid), counting-sorted by cell
// and, within a cell, by a key (global id * 32 + image code). Neighbours are visited in a fixed
// order — the 3^D stencil lexicographically, then by key — which makes every per-particle sum
// independent of storage order and of the domain decomposition.
//
// In 3D the query is split in two (docs/performance.md): per row of the stencil a branch-free,
// vectorised filter over the cell-sorted coordinates (one array per axis) collects the
// candidates within a slightly enlarged radius into a small buffer, then the callback runs for
// those that pass the exact test, with the dx and r2 of the plain loop. The filter only drops
// points that are certainly out of range, so the visited set, its order and the values handed to
// the callback are the plain loop's, bit for bit; what changes is that the in/out branch (about
// 1 candidate in 6 is in range in 3D, in no predictable pattern) leaves the hot loop. Stencil
// cells, rows and corners farther from xi than the radius are skipped as well. In 1D and 2D
// (rows of 3 short cells, 1 candidate in 3 in range) that does not pay and the plain loop runs.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define UWX_CELL_LIST_AVX512 1
#elif defined(__AVX2__)
#include <immintrin.h>
#define UWX_CELL_LIST_AVX2 1
#endif

#include "core/vec.hpp"

namespace uwx {

template <int D>
class CellList {
 public:
  /// Bin points x[0, n) into cells of at least `cell_size` covering `box` (points outside are
  /// clamped into the edge cells, which keeps the search exact).
  void build(const std::vector<Vec<D>>& x, const std::vector<std::uint64_t>& key, std::size_t n,
             const Box<D>& box, double cell_size) {
    lo_ = box.lo;
    std::size_t ncell = 1;
    for (int d = 0; d < D; ++d) {
      const double ext = std::max(box.hi[d] - box.lo[d], cell_size);
      // Cells slightly wider than asked, so rounding never puts a pair within the radius two
      // cells apart.
      dims_[d] = std::max<long>(1, static_cast<long>(std::floor(ext / (cell_size * (1 + 1e-9)))));
      inv_cell_[d] = dims_[d] / ext;
      width2_[d] = (ext / dims_[d]) * (ext / dims_[d]);
      ncell *= static_cast<std::size_t>(dims_[d]);
    }
    first_ = {0, 0, 0};
    bin(x, key, n, ncell);
  }

  /// Bin points x[0, n) into the window of `dims` cells from cell `first` of the grid of origin
  /// lo and inverse cell widths inv_cell (another grid's cells, e.g. a refinement level's over
  /// its particles only): every point is binned, and every query visits, as on the whole grid.
  void build_window(const std::vector<Vec<D>>& x, const std::vector<std::uint64_t>& key,
                    std::size_t n, const Vec<D>& lo, const std::array<double, 3>& inv_cell,
                    const std::array<long, 3>& first, const std::array<long, 3>& dims) {
    lo_ = lo;
    inv_cell_ = inv_cell;
    first_ = first;
    dims_ = dims;
    std::size_t ncell = 1;
    for (int d = 0; d < D; ++d) {
      width2_[d] = 1.0 / (inv_cell[d] * inv_cell[d]);
      ncell *= static_cast<std::size_t>(dims_[d]);
    }
    bin(x, key, n, ncell);
  }

 private:
  void bin(const std::vector<Vec<D>>& x, const std::vector<std::uint64_t>& key, std::size_t n,
           std::size_t ncell) {
    cell_of_.resize(n);
    start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of_[i] = cell_index(x[i]);
      ++start_[cell_of_[i] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
    sorted_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted_[fill_[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    // Within a cell: ascending key (insertion sort; cells hold a few dozen points, and after the
    // stage's periodic reordering they arrive nearly sorted, so this is about one pass).
    for (std::size_t c = 0; c < ncell; ++c) {
      auto* b = sorted_.data() + start_[c];
      auto* e = sorted_.data() + start_[c + 1];
      for (auto* p = b + 1; p < e; ++p) {
        const std::uint32_t v = *p;
        const std::uint64_t kv = key[v];
        if (!(key[*(p - 1)] > kv)) continue;  // already in place
        auto* q = p;
        while (q > b && key[*(q - 1)] > kv) {
          *q = *(q - 1);
          --q;
        }
        *q = v;
      }
    }
    xs_.resize(n);
    if constexpr (D == 3) {
      for (int d = 0; d < D; ++d) soa_[d].resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        const Vec<D>& p = x[sorted_[k]];
        xs_[k] = p;
        for (int d = 0; d < D; ++d) soa_[d][k] = p[d];
      }
    } else {
      for (std::size_t k = 0; k < n; ++k) xs_[k] = x[sorted_[k]];
    }
  }

 public:
  /// Calls f(j, dx = xi - x_j, r2) for every point j with |xi - x_j|^2 < radius2 (the point
  /// itself included), in the fixed order. radius must not exceed the cell size.
  template <class F>
  requires(D < 3) void for_each_neighbour(const Vec<D>& xi, double radius2, F&& f) const {
    std::array<long, 3> ci{0, 0, 0};
    for (int d = 0; d < D; ++d) ci[d] = coord(xi, d);
    const long ylo = D >= 2 ? std::max(0L, ci[1] - 1) : 0,
               yhi = D >= 2 ? std::min(dims_[1] - 1, ci[1] + 1) : 0;
    const long xlo = std::max(0L, ci[0] - 1), xhi = std::min(dims_[0] - 1, ci[0] + 1);
    for (long cy = ylo; cy <= yhi; ++cy) {
      // Cells along x in one row are contiguous in memory.
      const std::size_t row = static_cast<std::size_t>(cy * dims_[0]);
      const std::uint32_t kb = start_[row + xlo], ke = start_[row + xhi + 1];
      for (std::uint32_t k = kb; k < ke; ++k) {
        const Vec<D> dx = xi - xs_[k];
        const double r2 = dx.squaredNorm();
        if (r2 < radius2) f(sorted_[k], dx, r2);
      }
    }
  }

  /// The same in 3D, filtered (see the top of the file). Always inlined, so that the callback's
  /// captures and sums stay in registers.
  template <class F>
  requires(D == 3)
      [[gnu::always_inline]] inline void for_each_neighbour(const Vec<D>& xi, double radius2,
                                                            F&& f) const {
    // The cell of xi, and per axis the squared distances from xi to the lower and upper faces
    // of that cell: a neighbour cell (row of cells) farther than the radius holds no point
    // within it. The margin (in cell units) is far above the rounding of t and of the binning.
    std::array<long, 3> ci, lo, hi;
    std::array<double, 3> a_lo, a_hi;
    for (int d = 0; d < 3; ++d) {
      const double t = (xi[d] - lo_[d]) * inv_cell_[d] - first_[d];  // as in coord()
      ci[d] = std::clamp(static_cast<long>(std::floor(t)), 0L, dims_[d] - 1);
      const double u_lo = std::max(0.0, t - ci[d] - 1e-9);
      const double u_hi = std::max(0.0, ci[d] + 1 - t - 1e-9);
      a_lo[d] = u_lo * u_lo * width2_[d];
      a_hi[d] = u_hi * u_hi * width2_[d];
      lo[d] = std::max(0L, ci[d] - 1);
      hi[d] = std::min(dims_[d] - 1, ci[d] + 1);
    }
    auto face = [&](int d, long c) { return c < ci[d] ? a_lo[d] : c > ci[d] ? a_hi[d] : 0.0; };
    // The filter's bound: wide enough that no point within radius2 by the exact test is lost to
    // the rounding of another evaluation order of |dx|^2 (a few ulp); the exact test follows.
    const double lim = radius2 * (1.0 + 1e-12) + std::numeric_limits<double>::min();
    alignas(64) std::uint32_t hit[kChunk + kPad];
    for (long cz = lo[2]; cz <= hi[2]; ++cz) {
      const double az = face(2, cz);
      if (!(az < radius2)) continue;
      for (long cy = lo[1]; cy <= hi[1]; ++cy) {
        const double ayz = az + face(1, cy);
        if (!(ayz < radius2)) continue;
        // Cells along x in one row are contiguous in memory.
        const std::size_t row = static_cast<std::size_t>((cz * dims_[1] + cy) * dims_[0]);
        const long xlo = lo[0] < ci[0] && !(ayz + a_lo[0] < radius2) ? ci[0] : lo[0];
        const long xhi = hi[0] > ci[0] && !(ayz + a_hi[0] < radius2) ? ci[0] : hi[0];
        const std::uint32_t kb = start_[row + xlo], ke = start_[row + xhi + 1];
        for (std::uint32_t k0 = kb; k0 < ke; k0 += kChunk) {
          const std::uint32_t k1 = std::min<std::uint32_t>(ke, k0 + kChunk);
          const std::uint32_t m = filter(xi, k0, k1, lim, hit);
          for (std::uint32_t t = 0; t < m; ++t) {
            const std::uint32_t k = hit[t];
            const Vec<D> dx = xi - xs_[k];  // exactly as in the plain loop
            const double r2 = dx.squaredNorm();
            if (r2 < radius2) f(sorted_[k], dx, r2);
          }
        }
      }
    }
  }

  /// out[i] = the largest value[j] over the points j of the 3^D cells around point i's own, for
  /// the points of the last build: a bound on value over every point a query from x_i visits
  /// (a stage with a variable h bounds each particle's query radius with it).
  void stencil_max(const std::vector<double>& value, std::vector<double>& out) const {
    const std::size_t ncell = start_.size() - 1;
    std::vector<double> own(ncell, -std::numeric_limits<double>::infinity());
    for (std::size_t c = 0; c < ncell; ++c)
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k)
        own[c] = std::max(own[c], value[sorted_[k]]);
    std::vector<double> around(ncell);
    const long nx = dims_[0], ny = D >= 2 ? dims_[1] : 1, nz = D >= 3 ? dims_[2] : 1;
    for (long cz = 0; cz < nz; ++cz)
      for (long cy = 0; cy < ny; ++cy)
        for (long cx = 0; cx < nx; ++cx) {
          double m = -std::numeric_limits<double>::infinity();
          for (long z = std::max(0L, cz - 1); z <= std::min(nz - 1, cz + 1); ++z)
            for (long y = std::max(0L, cy - 1); y <= std::min(ny - 1, cy + 1); ++y)
              for (long x = std::max(0L, cx - 1); x <= std::min(nx - 1, cx + 1); ++x)
                m = std::max(m, own[static_cast<std::size_t>((z * ny + y) * nx + x)]);
          around[static_cast<std::size_t>((cz * ny + cy) * nx + cx)] = m;
        }
    out.resize(cell_of_.size());
    for (std::size_t i = 0; i < cell_of_.size(); ++i) out[i] = around[cell_of_[i]];
  }

  /// Point indices in cell order (the traversal order with the best locality).
  const std::vector<std::uint32_t>& sorted() const { return sorted_; }
  /// The position of sorted()[k] as binned by the last build.
  const Vec<D>& sorted_position(std::size_t k) const { return xs_[k]; }
  std::size_t num_cells() const { return start_.size() - 1; }
  const std::array<long, 3>& dims() const { return dims_; }

 private:
  static constexpr std::uint32_t kChunk = 256;  ///< candidates filtered per batch
  static constexpr std::uint32_t kPad = 16;     ///< slack for full-width vector stores

  /// Writes to hit[] the sorted positions k in [k0, k1) with |xi - x_k|^2 < lim, as evaluated
  /// here (3D), ascending; returns how many. k1 - k0 <= kChunk.
  std::uint32_t filter(const Vec<D>& xi, std::uint32_t k0, std::uint32_t k1, double lim,
                       std::uint32_t* hit) const {
    std::uint32_t m = 0, k = k0;
    const double* sx = soa_[0].data();
    const double* sy = soa_[1].data();
    const double* sz = soa_[2].data();
#if defined(UWX_CELL_LIST_AVX512)
    const __m512d cx = _mm512_set1_pd(xi[0]), cy = _mm512_set1_pd(xi[1]),
                  cz = _mm512_set1_pd(xi[2]), l = _mm512_set1_pd(lim);
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    auto batch = [&](__mmask8 valid) {
      const __m512d tx = _mm512_sub_pd(cx, _mm512_maskz_loadu_pd(valid, sx + k));
      const __m512d ty = _mm512_sub_pd(cy, _mm512_maskz_loadu_pd(valid, sy + k));
      const __m512d tz = _mm512_sub_pd(cz, _mm512_maskz_loadu_pd(valid, sz + k));
      const __m512d r2 = _mm512_fmadd_pd(tz, tz, _mm512_fmadd_pd(ty, ty, _mm512_mul_pd(tx, tx)));
      const __mmask8 in = _mm512_mask_cmp_pd_mask(valid, r2, l, _CMP_LT_OQ);
      const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
      // Compress in a register, then a plain store (a compressing store is slow on some cores).
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(hit + m),
                          _mm256_maskz_compress_epi32(in, idx));
      m += static_cast<std::uint32_t>(__builtin_popcount(in));
    };
    for (; k + 8 <= k1; k += 8) batch(0xFF);
    if (k < k1) batch(static_cast<__mmask8>((1u << (k1 - k)) - 1u));
#else
#if defined(UWX_CELL_LIST_AVX2)
    const __m256d cx = _mm256_set1_pd(xi[0]), cy = _mm256_set1_pd(xi[1]),
                  cz = _mm256_set1_pd(xi[2]), l = _mm256_set1_pd(lim);
    // The lanes of each 4-bit mask, packed 4 bits each, lowest first.
    static constexpr std::uint16_t kPack[16] = {0x0000, 0x0000, 0x0001, 0x0010, 0x0002, 0x0020,
                                                0x0021, 0x0210, 0x0003, 0x0030, 0x0031, 0x0310,
                                                0x0032, 0x0320, 0x0321, 0x3210};
    for (; k + 4 <= k1; k += 4) {
      const __m256d tx = _mm256_sub_pd(cx, _mm256_loadu_pd(sx + k));
      const __m256d ty = _mm256_sub_pd(cy, _mm256_loadu_pd(sy + k));
      const __m256d tz = _mm256_sub_pd(cz, _mm256_loadu_pd(sz + k));
      const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(tx, tx), _mm256_mul_pd(ty, ty)),
                                       _mm256_mul_pd(tz, tz));
      const unsigned in =
          static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(r2, l, _CMP_LT_OQ)));
      const unsigned p = kPack[in];
      const __m128i idx =
          _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)),
                        _mm_setr_epi32(static_cast<int>(p & 15), static_cast<int>((p >> 4) & 15),
                                       static_cast<int>((p >> 8) & 15), static_cast<int>(p >> 12)));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(hit + m), idx);
      m += static_cast<std::uint32_t>(__builtin_popcount(in));
    }
#endif
    for (; k < k1; ++k) {  // branch-free scalar filter (the tail, or no SIMD)
      const double tx = xi[0] - sx[k], ty = xi[1] - sy[k], tz = xi[2] - sz[k];
      hit[m] = k;
      m += tx * tx + ty * ty + tz * tz < lim ? 1u : 0u;
    }
#endif
    return m;
  }

  long coord(const Vec<D>& x, int d) const {
    const long c = static_cast<long>(std::floor((x[d] - lo_[d]) * inv_cell_[d])) - first_[d];
    return std::clamp(c, 0L, dims_[d] - 1);
  }
  std::uint32_t cell_index(const Vec<D>& x) const {
    long idx = 0;
    for (int d = D - 1; d >= 0; --d) idx = idx * dims_[d] + coord(x, d);
    return static_cast<std::uint32_t>(idx);
  }

  Vec<D> lo_ = Vec<D>::Zero();
  std::array<long, 3> dims_{1, 1, 1};
  std::array<long, 3> first_{0, 0, 0};  ///< the window's first cell in its grid
  std::array<double, 3> inv_cell_{1, 1, 1};
  std::array<double, 3> width2_{1, 1, 1};  ///< squared cell widths
  std::vector<std::uint32_t> cell_of_, start_, sorted_, fill_;
  std::vector<Vec<D>> xs_;                  ///< positions in sorted order
  std::array<std::vector<double>, 3> soa_;  ///< the same, one array per axis (3D filter only)
};

}  // namespace uwx
