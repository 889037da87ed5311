#pragma once
// The neighbours one traversal of a CellList found, kept for the later passes of the same force
// evaluation over the same positions: the summation density pass finds each particle's
// neighbours, the force pass (and the colour-gradient pass) replays them instead of scanning the
// cells again. Replay calls f(j, x_i - x_j, r^2) in the recorded order with dx and r^2 computed
// exactly as CellList::for_each_neighbour computes them (its sorted positions are copies of x),
// so a pass gives the same bits either way; what is saved is the cell scan and its filter.
// 4 bytes per pair (the index j); on several threads each thread records into a buffer of its own.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

template <int D>
class NeighbourList {
 public:
  /// Forget the last evaluation's neighbours; points 0..n-1 may be recorded, by up to `threads`
  /// threads at once (each into a buffer of its own).
  void reset(std::size_t n, int threads = 1) {
    if (j_.size() < static_cast<std::size_t>(threads)) j_.resize(static_cast<std::size_t>(threads));
    for (auto& b : j_) b.j.clear();
    begin_.assign(n, 0);
    end_.assign(n, 0);
    part_.assign(n, 0);
  }
  /// Record point i's neighbours on thread t: begin(i, t), then add(t, j) for each in the
  /// traversal's order (or add_n for several), then end(i, t).
  void begin(std::uint32_t i, int t = 0) {
    part_[i] = static_cast<std::uint16_t>(t);
    begin_[i] = j_[t].j.size();
  }
  void add(int t, std::uint32_t j) { j_[t].j.push_back(j); }
  void add_n(int t, const std::uint32_t* j, std::size_t n) {
    j_[t].j.insert(j_[t].j.end(), j, j + n);
  }
  void end(std::uint32_t i, int t = 0) { end_[i] = j_[t].j.size(); }

  /// f(j, x[i] - x[j], r^2) for the recorded neighbours of i; x the positions of the traversal.
  template <class F>
  [[gnu::always_inline]] inline void for_each(std::uint32_t i, const std::vector<Vec<D>>& x,
                                              F&& f) const {
    const Vec<D>& xi = x[i];
    const std::uint32_t* j = j_[part_[i]].j.data();
    for (std::size_t t = begin_[i], e = end_[i]; t < e; ++t) {
      const Vec<D> dx = xi - x[j[t]];  // as in CellList::for_each_neighbour
      const double r2 = dx.squaredNorm();
      f(j[t], dx, r2);
    }
  }
  std::size_t pairs() const {
    std::size_t p = 0;
    for (const auto& b : j_) p += b.j.size();
    return p;
  }

 private:
  /// One thread's recorded neighbours, on a cache line of its own: the threads push to their
  /// buffers all the time, and two vectors' ends on one line would bounce it between the cores.
  struct alignas(64) Buffer {
    std::vector<std::uint32_t> j;
  };
  std::vector<Buffer> j_;  ///< per recording thread
  std::vector<std::size_t> begin_, end_;
  std::vector<std::uint16_t> part_;  ///< the thread that recorded each point
};

}  // namespace uwx
