#pragma once
// One particle's neighbours gathered before its pair terms are summed: j, x_i - x_j and r^2 of
// each, in the traversal's order, and a kernel value per pair, so that the kernel is evaluated
// over the whole neighbourhood at once (kernel/kernel_batch.hpp: exp_n for the Gaussian, the
// vectorised square root for the others) while the terms are still summed one pair after
// another in that order: the same bits as the loop that evaluates the kernel pair by pair.
// A stage keeps one a thread (PairBlocks); the arrays grow to the largest neighbourhood.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/vec.hpp"

namespace uwx {

template <int D>
class PairBlock {
 public:
  /// Fills the block from empty: a value the traversal's callback writes through, so that its
  /// pointers stay in registers (the block's own members would be reloaded after each store).
  class Writer {
   public:
    explicit Writer(PairBlock& b) : b_(b) { load(); }
    [[gnu::always_inline]] void add(std::uint32_t j, const Vec<D>& dx, double r2) {
      if (n_ == cap_) {
        b_.grow(n_);
        load();
      }
      j_[n_] = j;
      for (int d = 0; d < D; ++d) dx_[d][n_] = dx[d];
      r2_[n_] = r2;
      ++n_;
    }
    /// Ends the filling: the block holds what was added.
    void done() { b_.n_ = n_; }

   private:
    void load() {
      j_ = b_.j_.data();
      for (int d = 0; d < D; ++d) dx_[d] = b_.dx_[d].data();
      r2_ = b_.r2_.data();
      cap_ = b_.j_.size();
    }
    PairBlock& b_;
    std::uint32_t* j_ = nullptr;
    std::array<double*, D> dx_{};
    double* r2_ = nullptr;
    std::size_t n_ = 0, cap_ = 0;
  };

  std::size_t size() const { return n_; }
  std::uint32_t j(std::size_t t) const { return j_[t]; }
  Vec<D> dx(std::size_t t) const {
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = dx_[d][t];
    return v;
  }
  /// Component d of every dx (one array an axis, for loops the compiler vectorises).
  const double* dxs(int d) const { return dx_[d].data(); }
  double r2(std::size_t t) const { return r2_[t]; }
  double kernel(std::size_t t) const { return k_[t]; }
  const std::uint32_t* js() const { return j_.data(); }
  const double* r2s() const { return r2_.data(); }
  double* kernels() { return k_.data(); }
  /// kExtra more values per pair, for a pass that evaluates other pair terms ahead, over the
  /// block (the Monaghan Pi_ij and its inputs; h_ij).
  static constexpr int kExtra = 4;
  double* extra(int k) { return e_[static_cast<std::size_t>(k)].data(); }

 private:
  void grow(std::size_t n) {
    const std::size_t m = n < 128 ? 256 : 2 * n;
    j_.resize(m);
    for (auto& a : dx_) a.resize(m);
    r2_.resize(m);
    k_.resize(m);
    for (auto& e : e_) e.resize(m);
  }
  std::size_t n_ = 0;
  std::vector<std::uint32_t> j_;
  std::array<std::vector<double>, D> dx_;
  std::vector<double> r2_, k_;
  std::array<std::vector<double>, kExtra> e_;
};

/// One PairBlock per pair-loop thread, each on cache lines of its own.
template <int D>
class PairBlocks {
 public:
  /// Thread `thread`'s block; reserve(threads) first, outside the parallel loop.
  PairBlock<D>& operator[](int thread) { return b_[static_cast<std::size_t>(thread)].block; }
  /// Room for `threads` threads.
  void reserve(int threads) {
    if (b_.size() < static_cast<std::size_t>(threads)) b_.resize(static_cast<std::size_t>(threads));
  }

 private:
  struct alignas(64) Slot {
    PairBlock<D> block;
  };
  std::vector<Slot> b_;
};

}  // namespace uwx
