#pragma once
// The distance of a place to the gas-liquid interface, for `refinement.interface` (docs/theory.md
// "Adaptive resolution"): for a liquid particle the distance to the nearest gas particle, for a
// gas particle the distance to the nearest "wall" liquid particle, one with a gas particle within
// its kernel support. Both point sets are gathered from every rank at each refinement pass (all
// the gas, and the wall liquid, a surface), so that the distance is exact and a particle's
// refinement does not depend on which rank holds what.
//
// The nearest point comes from a k-d tree. Its answer does not depend on the tree's shape, so not
// on the order in which the ranks' points arrive: a subtree is skipped only when the squared
// distance to its splitting plane is no less than the best found, and a point beyond the plane is
// at least that far in floating point as well (rounding is monotone), so the result is the least
// of the same per-point sums, bit for bit, on any number of ranks.
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "adapt/particle_id.hpp"
#include "core/particles.hpp"
#include "core/vec.hpp"

namespace uwx::adapt {

/// Nearest-point queries over a fixed set of points.
template <int D>
class NearestPoint {
 public:
  explicit NearestPoint(std::vector<Vec<D>> p = {})
      : p_(std::move(p)), axis_(p_.size()), split_(p_.size()) {
    build(0, p_.size());
  }

  bool empty() const { return p_.empty(); }
  std::size_t size() const { return p_.size(); }

  /// The least squared distance from x to a point, or cap2 where none is nearer.
  double distance2(const Vec<D>& x, double cap2) const {
    double best = cap2;
    search(0, p_.size(), x, best);
    return best;
  }

 private:
  static constexpr std::size_t kLeaf = 8;

  static double dist2(const Vec<D>& a, const Vec<D>& b) {
    double s = 0.0;
    for (int d = 0; d < D; ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
    return s;
  }

  // [lo, hi) split at its middle along its widest axis: [lo, mid) <= split_[mid] <= [mid, hi)
  // (the value is kept: building [mid, hi) moves the points in it).
  void build(std::size_t lo, std::size_t hi) {
    if (hi - lo <= kLeaf) return;
    Vec<D> a = p_[lo], b = p_[lo];
    for (std::size_t i = lo; i < hi; ++i)
      for (int d = 0; d < D; ++d) {
        a[d] = std::min(a[d], p_[i][d]);
        b[d] = std::max(b[d], p_[i][d]);
      }
    int axis = 0;
    for (int d = 1; d < D; ++d)
      if (b[d] - a[d] > b[axis] - a[axis]) axis = d;
    const std::size_t mid = lo + (hi - lo) / 2;
    std::nth_element(p_.begin() + lo, p_.begin() + mid, p_.begin() + hi,
                     [axis](const Vec<D>& u, const Vec<D>& v) { return u[axis] < v[axis]; });
    axis_[mid] = axis;
    split_[mid] = p_[mid][axis];
    build(lo, mid);
    build(mid, hi);
  }

  void search(std::size_t lo, std::size_t hi, const Vec<D>& x, double& best) const {
    if (hi - lo <= kLeaf) {
      for (std::size_t i = lo; i < hi; ++i) best = std::min(best, dist2(x, p_[i]));
      return;
    }
    const std::size_t mid = lo + (hi - lo) / 2;
    const int axis = axis_[mid];
    const double off = x[axis] - split_[mid];
    if (off < 0.0) {
      search(lo, mid, x, best);
      if (off * off < best) search(mid, hi, x, best);
    } else {
      search(mid, hi, x, best);
      if (off * off < best) search(lo, mid, x, best);
    }
  }

  std::vector<Vec<D>> p_;
  std::vector<int> axis_;
  std::vector<double> split_;
};

/// Every rank's values, in rank order (collective): the bytes of a contiguous array of
/// fixed-size values (ids, positions), as decomp/ordered_sum.hpp sends its entries.
template <class T>
std::vector<T> gather_all(const std::vector<T>& mine, MPI_Comm comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const int bytes = static_cast<int>(mine.size() * sizeof(T));
  std::vector<int> count(ranks), offset(ranks, 0);
  MPI_Allgather(&bytes, 1, MPI_INT, count.data(), 1, MPI_INT, comm);
  for (int r = 1; r < ranks; ++r) offset[r] = offset[r - 1] + count[r - 1];
  std::vector<T> all((offset.back() + count.back()) / sizeof(T));
  MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), count.data(), offset.data(), MPI_BYTE,
                 comm);
  return all;
}

/// The distance to the gas-liquid interface of the particles' current positions (collective).
template <int D>
class InterfaceDistance {
 public:
  InterfaceDistance() = default;
  /// From the owned particles of ps: support0 the kernel support of a level-0 particle (a
  /// particle of level L has support0 / 2^L), distances beyond `cap` reported as infinite.
  InterfaceDistance(const ParticleSet<D>& ps, double support0, double cap, MPI_Comm comm)
      : cap2_(cap * cap) {
    const auto gas = static_cast<std::uint8_t>(Phase::gas);
    std::vector<Vec<D>> mine;
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (ps.phase[i] == gas) mine.push_back(ps.x[i]);
    gas_ = NearestPoint<D>(gather_all(mine, comm));
    mine.clear();
    for (std::size_t i = 0; i < ps.n_owned; ++i) {
      if (ps.phase[i] == gas) continue;
      const double k = std::ldexp(support0, -level_of(ps.id[i]));
      if (gas_.distance2(ps.x[i], k * k) < k * k) mine.push_back(ps.x[i]);
    }
    wall_ = NearestPoint<D>(gather_all(mine, comm));
  }

  /// The distance from x, a particle of phase `phase`, to the interface [m]; infinite beyond
  /// the cap or without one.
  double operator()(const Vec<D>& x, std::uint8_t phase) const {
    const NearestPoint<D>& other = phase == static_cast<std::uint8_t>(Phase::gas) ? wall_ : gas_;
    const double d2 = other.distance2(x, cap2_);
    return d2 < cap2_ ? std::sqrt(d2) : std::numeric_limits<double>::infinity();
  }

  std::size_t gas_points() const { return gas_.size(); }
  std::size_t wall_points() const { return wall_.size(); }

 private:
  double cap2_ = 0.0;
  NearestPoint<D> gas_, wall_;
};

}  // namespace uwx::adapt
