#pragma once
// The neighbours one traversal of a CellList found, kept for the later passes of the same force
// evaluation over the same positions: the summation density pass finds each particle's
// neighbours, the force pass (and the colour-gradient pass) replays them instead of scanning the
// cells again. Replay calls f(j, x_i - x_j, r^2) in the recorded order with dx and r^2 computed
// exactly as CellList::for_each_neighbour computes them (its sorted positions are copies of x),
// so a pass gives the same bits either way; what is saved is the cell scan and its filter.
// 4 bytes per pair (the index j).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

template <int D>
class NeighbourList {
 public:
  /// Forget the last evaluation's neighbours; points 0..n-1 may be recorded.
  void reset(std::size_t n) {
    j_.clear();
    begin_.assign(n, 0);
    end_.assign(n, 0);
  }
  /// Record point i's neighbours: begin(i), then add(j) for each in the traversal's order.
  void begin(std::uint32_t i) { begin_[i] = j_.size(); }
  void add(std::uint32_t j) { j_.push_back(j); }
  void end(std::uint32_t i) { end_[i] = j_.size(); }

  /// f(j, x[i] - x[j], r^2) for the recorded neighbours of i; x the positions of the traversal.
  template <class F>
  [[gnu::always_inline]] inline void for_each(std::uint32_t i, const std::vector<Vec<D>>& x,
                                              F&& f) const {
    const Vec<D>& xi = x[i];
    const std::uint32_t* j = j_.data();
    for (std::size_t t = begin_[i], e = end_[i]; t < e; ++t) {
      const Vec<D> dx = xi - x[j[t]];  // as in CellList::for_each_neighbour
      const double r2 = dx.squaredNorm();
      f(j[t], dx, r2);
    }
  }
  std::size_t pairs() const { return j_.size(); }

 private:
  std::vector<std::uint32_t> j_;
  std::vector<std::size_t> begin_, end_;
};

}  // namespace uwx
