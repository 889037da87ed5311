#pragma once
// Ghost-particle halo: each rank receives, as ghosts, copies of the foreign particles within
// `range` of its box (docs/architecture.md "Parallel decomposition"). exchange() appends them, with
// every field of the registry, after the owned particles and remembers what went where; refresh()
// re-sends any list of fields (by default those the density/EOS pass computes) in the same order.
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

  /// Append the halo ghosts, with every field, to `ps` (which must hold no ghosts yet).
  void exchange(ParticleSet<D>& ps, MPI_Comm comm) {
    send_.assign(peers_.size(), {});
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      for (std::size_t k = 0; k < peers_.size(); ++k)
        if (distance2(boxes_[peers_[k]], ps.x[i]) < range2_)
          send_[k].push_back(static_cast<std::uint32_t>(i));
    first_ghost_ = ps.size();
    ghost_count_ = receive(ps, comm, kAllFields<D>, 100, true);
  }

  /// Re-send `fields` (a tuple of registry rows; by default those the density/EOS pass
  /// computes) of the particles sent by exchange(), onto the same ghosts.
  template <class Fields = decltype(kRefreshedFields<D>)>
  void refresh(ParticleSet<D>& ps, MPI_Comm comm,
               const Fields& fields = kRefreshedFields<D>) const {
    receive(ps, comm, fields, 200, false);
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
  /// Send `fields` of the particles in send_ to the peers; write what arrives onto the ghosts
  /// from first_ghost_ on (appending them when `append`). Returns the number received.
  template <class Fields>
  std::size_t receive(ParticleSet<D>& ps, MPI_Comm comm, const Fields& fields, int tag,
                      bool append) const {
    constexpr std::size_t stride = packed_bytes<Fields>();
    std::vector<std::vector<std::byte>> out(peers_.size());
    for (std::size_t k = 0; k < peers_.size(); ++k) pack_particles(ps, send_[k], fields, out[k]);
    const auto in = uwx::exchange(peers_, out, comm, tag);
    std::size_t total = 0;
    for (const auto& v : in) total += v.size() / stride;
    if (append) ps.resize(first_ghost_ + total);
    std::size_t g = first_ghost_;
    for (const auto& v : in)
      for (std::size_t at = 0; at < v.size(); at += stride)
        unpack_fields(v.data() + at, ps, g++, fields);
    return total;
  }

  std::vector<Box<D>> boxes_;
  int rank_ = 0;
  double range2_ = 0;
  std::vector<int> peers_;
  std::vector<std::vector<std::uint32_t>> send_;
  std::size_t first_ghost_ = 0, ghost_count_ = 0;
};

}  // namespace uwx
