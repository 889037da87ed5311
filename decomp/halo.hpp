#pragma once
// Ghost-particle halo: each rank receives, as ghosts, copies of the foreign particles within
// `range` of its box (DESIGN.md §5). exchange() appends them after the owned particles and
// remembers what went where; refresh() re-sends the fields computed afterwards (density,
// volume, pressure, sound speed) in the same order.
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/particles.hpp"
#include "decomp/exchange.hpp"
#include "decomp/particle_pack.hpp"

namespace uwx {

/// Squared distance from x to the closed box b (0 inside).
template <int D>
double distance2(const Box<D>& b, const Vec<D>& x) {
  double s = 0;
  for (int d = 0; d < D; ++d) {
    const double e = x[d] < b.lo[d] ? b.lo[d] - x[d] : x[d] > b.hi[d] ? x[d] - b.hi[d] : 0.0;
    s += e * e;
  }
  return s;
}

template <int D>
class Halo {
 public:
  /// `boxes[r]` is rank r's box; `range` the largest interaction distance plus the drift of
  /// particles since they were last migrated (so ownership and boxes may disagree by that much).
  void set_boxes(const std::vector<Box<D>>& boxes, int rank, double range) {
    boxes_ = boxes;
    rank_ = rank;
    range2_ = range * range;
    peers_.clear();
    for (int r = 0; r < static_cast<int>(boxes.size()); ++r) {
      if (r == rank) continue;
      // Boxes closer than `range` exchange ghosts (symmetric, so both sides list each other).
      double s = 0;
      for (int d = 0; d < D; ++d) {
        const double gap =
            std::max({0.0, boxes[r].lo[d] - boxes[rank].hi[d], boxes[rank].lo[d] - boxes[r].hi[d]});
        s += gap * gap;
      }
      if (s < range2_) peers_.push_back(r);
    }
  }

  const std::vector<int>& peers() const { return peers_; }

  /// Append the halo ghosts to `ps` (which must hold no ghosts yet).
  void exchange(ParticleSet<D>& ps, MPI_Comm comm) {
    send_.assign(peers_.size(), {});
    std::vector<std::vector<PackedParticle<D>>> out(peers_.size());
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      for (std::size_t k = 0; k < peers_.size(); ++k)
        if (distance2(boxes_[peers_[k]], ps.x[i]) < range2_) {
          send_[k].push_back(static_cast<std::uint32_t>(i));
          out[k].push_back(pack(ps, i));
        }
    const auto in = uwx::exchange(peers_, out, comm, 100);
    first_ghost_ = ps.size();
    std::size_t total = 0;
    for (const auto& v : in) total += v.size();
    ps.resize(first_ghost_ + total);
    std::size_t k = first_ghost_;
    for (const auto& v : in)
      for (const auto& q : v) unpack(q, ps, k++);
    ghost_count_ = total;
  }

  /// Re-send density, volume, pressure and sound speed of the particles sent by exchange().
  void refresh(ParticleSet<D>& ps, MPI_Comm comm) const {
    std::vector<std::vector<PackedRefresh>> out(peers_.size());
    for (std::size_t k = 0; k < peers_.size(); ++k)
      for (const std::uint32_t i : send_[k])
        out[k].push_back({ps.rho[i], ps.vol[i], ps.p[i], ps.c[i]});
    const auto in = uwx::exchange(peers_, out, comm, 200);
    std::size_t g = first_ghost_;
    for (const auto& v : in)
      for (const auto& q : v) {
        ps.rho[g] = q.rho;
        ps.vol[g] = q.vol;
        ps.p[g] = q.p;
        ps.c[g] = q.c;
        ++g;
      }
  }

  /// Re-send one per-particle field (an array over ps, e.g. interface normals) of the particles
  /// sent by exchange(); `f` must cover the halo ghosts.
  template <class T>
  void refresh_field(std::vector<T>& f, MPI_Comm comm) const {
    std::vector<std::vector<T>> out(peers_.size());
    for (std::size_t k = 0; k < peers_.size(); ++k)
      for (const std::uint32_t i : send_[k]) out[k].push_back(f[i]);
    const auto in = uwx::exchange(peers_, out, comm, 300);
    std::size_t g = first_ghost_;
    for (const auto& v : in)
      for (const auto& q : v) f[g++] = q;
  }

  std::size_t ghost_count() const { return ghost_count_; }

 private:
  std::vector<Box<D>> boxes_;
  int rank_ = 0;
  double range2_ = 0;
  std::vector<int> peers_;
  std::vector<std::vector<std::uint32_t>> send_;
  std::size_t first_ghost_ = 0, ghost_count_ = 0;
};

}  // namespace uwx
