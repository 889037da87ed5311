#pragma once
// Sums over particles that give the same bits on any number of ranks (docs/architecture.md
// "Parallel decomposition", bitwise rank-count independence): every rank's (id, values) are
// gathered on every rank and added in global-id order. Meant for small sets (the explosive's
// products for the transition criterion, a bubble's gas particles), where the gather costs less
// than a step; a per-particle sum over the whole domain wants an exact (integer) accumulator
// instead.
#include <mpi.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace uwx {

template <int K>
struct IdValues {
  std::uint64_t id;
  std::array<double, K> v;
};

/// Every rank's entries, gathered on every rank and sorted by increasing id (collective). Ids
/// must be unique over the ranks.
template <int K>
std::vector<IdValues<K>> gather_by_id(std::vector<IdValues<K>> mine, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<IdValues<K>> all;
  if (size == 1) {
    all.swap(mine);
  } else {
    const int bytes = static_cast<int>(mine.size() * sizeof(IdValues<K>));
    std::vector<int> counts(size), displs(size);
    MPI_Allgather(&bytes, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
    int total = 0;
    for (int r = 0; r < size; ++r) {
      displs[r] = total;
      total += counts[r];
    }
    all.resize(static_cast<std::size_t>(total) / sizeof(IdValues<K>));
    MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), counts.data(), displs.data(), MPI_BYTE,
                   comm);
  }
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  return all;
}

/// The sums of K values over the entries of every rank, in increasing id (collective; the
/// result is the same on every rank). Ids must be unique over the ranks.
template <int K>
std::array<double, K> ordered_sum(std::vector<IdValues<K>> mine, MPI_Comm comm) {
  std::array<double, K> s{};
  for (const auto& e : gather_by_id<K>(std::move(mine), comm))
    for (int k = 0; k < K; ++k) s[k] += e.v[k];
  return s;
}

}  // namespace uwx
