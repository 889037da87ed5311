#pragma once
// The benchmarks' state hash: the owned particles' x, v, rho and p in particle-id order, gathered
// from every rank, so that two builds or two rank counts can be checked for bitwise-equal results.
#include <mpi.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "core/particles.hpp"

namespace bench {

// The state of the owned particles in id order: x, v, rho, p (2D + 2 doubles per particle).
template <int D>
std::vector<double> state_by_id(const uwx::ParticleSet<D>& ps) {
  std::vector<std::size_t> order(ps.n_owned);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  std::vector<double> s;
  s.reserve(order.size() * (2 * D + 2));
  for (const std::size_t i : order) {
    for (int d = 0; d < D; ++d) s.push_back(ps.x[i][d]);
    for (int d = 0; d < D; ++d) s.push_back(ps.v[i][d]);
    s.push_back(ps.rho[i]);
    s.push_back(ps.p[i]);
  }
  return s;
}

// The whole state in id order on rank 0 (empty elsewhere): each rank's owned particles with
// their ids, gathered and sorted, so that the hash is that of the run on any rank count.
template <int D>
std::vector<double> global_state_by_id(const uwx::ParticleSet<D>& ps, MPI_Comm comm) {
  constexpr int width = 2 * D + 2;
  const std::vector<double> local = state_by_id(ps);
  std::vector<std::uint64_t> ids(ps.id.begin(), ps.id.begin() + ps.n_owned);
  std::sort(ids.begin(), ids.end());
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(ids.size());
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  const int total = rank == 0 ? offsets[size - 1] + counts[size - 1] : 0;
  std::vector<std::uint64_t> all_ids(total);
  MPI_Gatherv(ids.data(), n, MPI_UINT64_T, all_ids.data(), counts.data(), offsets.data(),
              MPI_UINT64_T, 0, comm);
  std::vector<int> dcounts(size), doffsets(size);
  for (int r = 0; r < size; ++r) dcounts[r] = counts[r] * width, doffsets[r] = offsets[r] * width;
  std::vector<double> all(static_cast<std::size_t>(total) * width);
  MPI_Gatherv(local.data(), n * width, MPI_DOUBLE, all.data(), dcounts.data(), doffsets.data(),
              MPI_DOUBLE, 0, comm);
  if (rank != 0) return {};
  std::vector<std::size_t> order(static_cast<std::size_t>(total));
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return all_ids[a] < all_ids[b]; });
  std::vector<double> s;
  s.reserve(all.size());
  for (const std::size_t k : order)
    s.insert(s.end(), all.begin() + static_cast<std::ptrdiff_t>(k * width),
             all.begin() + static_cast<std::ptrdiff_t>((k + 1) * width));
  return s;
}

// FNV-1a over the bytes of that state.
inline std::uint64_t state_hash(const std::vector<double>& s) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  for (std::size_t k = 0; k < s.size() * sizeof(double); ++k) h = (h ^ b[k]) * 1099511628211ULL;
  return h;
}

}  // namespace bench
