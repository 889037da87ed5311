#pragma once
// Migration: owned particles whose position lies in another rank's box are sent there.
// The counts go through one MPI_Alltoall of integers; the particles only to the ranks that get
// some, point to point. Used after every step (to neighbours) and after a rebalance (anywhere).
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/particles.hpp"
#include "decomp/particle_pack.hpp"

namespace uwx {

/// `owner(x)` gives the rank of the box holding x (-1 outside the domain). `ps` must hold no
/// ghosts. Returns the number of particles this rank sent.
template <int D, class Owner>
std::size_t migrate(ParticleSet<D>& ps, const Owner& owner, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  constexpr std::size_t stride = sizeof(PackedParticle<D>);
  std::vector<std::vector<std::size_t>> leave(size);
  std::vector<std::size_t> keep;
  keep.reserve(ps.n_owned);
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const int o = owner(ps.x[i]);
    if (o == rank || o < 0) {
      keep.push_back(i);  // outside the domain: kept, the stage's state check reports it
    } else {
      leave[o].push_back(i);
    }
  }
  std::vector<std::vector<std::byte>> out(size);
  std::vector<long long> scount(size), rcount(size);
  for (int r = 0; r < size; ++r) {
    pack_particles(ps, leave[r], kAllFields<D>, out[r]);
    scount[r] = static_cast<long long>(leave[r].size());
  }
  MPI_Alltoall(scount.data(), 1, MPI_LONG_LONG, rcount.data(), 1, MPI_LONG_LONG, comm);
  std::vector<std::vector<std::byte>> in(size);
  std::vector<MPI_Request> req;
  for (int r = 0; r < size; ++r) {
    if (rcount[r] > 0) {
      in[r].resize(rcount[r] * stride);
      req.emplace_back();
      MPI_Irecv(in[r].data(), static_cast<int>(rcount[r] * stride), MPI_BYTE, r, 300, comm,
                &req.back());
    }
    if (scount[r] > 0) {
      req.emplace_back();
      MPI_Isend(out[r].data(), static_cast<int>(scount[r] * stride), MPI_BYTE, r, 300, comm,
                &req.back());
    }
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  const std::size_t sent = ps.n_owned - keep.size();
  if (sent > 0) ps.permute_owned(keep);  // kept particles first, in their order
  std::size_t n = keep.size();
  std::size_t received = 0;
  for (const auto& v : in) received += v.size() / stride;
  ps.resize(n + received);
  for (const auto& v : in)
    for (std::size_t at = 0; at < v.size(); at += stride)
      unpack_fields(v.data() + at, ps, n++, kAllFields<D>);
  ps.n_owned = n;
  return sent;
}

}  // namespace uwx
