// ordered_sum gives the same bits on any number of ranks, however the entries are spread: a
// set of values with very different magnitudes (whose plain sum depends on the order) is dealt
// out round-robin and in blocks, and compared with the sum in id order on one rank.
#include "decomp/ordered_sum.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstring>

namespace uwx {

namespace {

IdValues<2> entry(std::uint64_t id) {
  // Magnitudes from 1e-8 to 1e8, both signs, all mantissa bits: rounding depends on the order of
  // the adds.
  const double a = std::sin(double(id) + 1.0) * std::pow(10.0, double(id % 17) - 8.0);
  return {id, {a, 1.0 / double(id + 1)}};
}

constexpr std::uint64_t kN = 5000;

}  // namespace

TEST(OrderedSum, SameBitsOnAnyRankCountAndSpread) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::array<double, 2> ref{};
  for (std::uint64_t id = 0; id < kN; ++id)
    for (int k = 0; k < 2; ++k) ref[k] += entry(id).v[k];

  std::vector<IdValues<2>> round_robin, blocks;
  for (std::uint64_t id = 0; id < kN; ++id) {
    if (int(id % size) == rank) round_robin.push_back(entry(kN - 1 - id));  // reversed too
    if (int(id * size / kN) == rank) blocks.push_back(entry(id));
  }
  const auto a = ordered_sum<2>(round_robin, MPI_COMM_WORLD);
  const auto b = ordered_sum<2>(blocks, MPI_COMM_WORLD);
  EXPECT_EQ(std::memcmp(a.data(), ref.data(), sizeof ref), 0);
  EXPECT_EQ(std::memcmp(b.data(), ref.data(), sizeof ref), 0);
  // The plain sum in another order differs in the last bits (so the test could fail).
  double reversed = 0;
  for (std::uint64_t id = kN; id-- > 0;) reversed += entry(id).v[0];
  EXPECT_NE(reversed, ref[0]);
}

TEST(OrderedSum, EmptyRanks) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  std::vector<IdValues<2>> mine;
  if (rank == 0) mine.push_back(entry(7));
  const auto s = ordered_sum<2>(mine, MPI_COMM_WORLD);
  EXPECT_EQ(s[0], entry(7).v[0]);
  EXPECT_EQ(s[1], entry(7).v[1]);
}

}  // namespace uwx
