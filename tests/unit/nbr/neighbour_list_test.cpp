// A NeighbourList recorded during a cell-list traversal replays the same neighbours in the same
// order with bitwise the same dx and r^2 (so the bubble stage's force pass sees what a second
// cell-list traversal would have given it), per point, whatever order the points were recorded in
// and however many threads recorded them.
#include "nbr/neighbour_list.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "nbr/cell_list.hpp"

namespace uwx {

namespace {

struct Visit {
  std::uint32_t j;
  double dx[3];
  double r2;
  bool operator==(const Visit&) const = default;
};

template <int D>
void expect_replay_is_the_traversal(std::size_t n, double radius, std::uint64_t seed,
                                    int threads = 1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<D>> x(n);
  for (auto& p : x)
    for (int d = 0; d < D; ++d) p[d] = u(rng);
  std::vector<std::uint64_t> key(n);
  std::iota(key.begin(), key.end(), 0);
  CellList<D> cells;
  cells.build(x, key, n, Box<D>{Vec<D>::Zero(), Vec<D>::Ones()}, radius);
  const double r2max = radius * radius;
  const auto record = [](std::vector<Visit>& out) {
    return [&out](std::uint32_t j, const Vec<D>& dx, double r2) {
      Visit v{j, {0, 0, 0}, r2};
      for (int d = 0; d < D; ++d) v.dx[d] = dx[d];
      out.push_back(v);
    };
  };
  NeighbourList<D> list;
  list.reset(n, threads);
  std::vector<std::vector<Visit>> traversal(n);
  for (const std::uint32_t i : cells.sorted()) {  // the stages' order, not 0..n-1
    const int t = static_cast<int>(i % threads);  // as threads would share the points
    list.begin(i, t);
    cells.for_each_neighbour(x[i], r2max, [&](std::uint32_t j, const Vec<D>& dx, double r2) {
      list.add(t, j);
      record(traversal[i])(j, dx, r2);
    });
    list.end(i, t);
  }
  std::size_t pairs = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    std::vector<Visit> replay;
    list.for_each(i, x, record(replay));
    ASSERT_EQ(replay, traversal[i]) << "point " << i;
    ASSERT_FALSE(replay.empty());  // the point itself
    pairs += replay.size();
  }
  EXPECT_EQ(pairs, list.pairs());
  EXPECT_GT(static_cast<double>(pairs) / n, D == 3 ? 20.0 : 5.0);
}

}  // namespace

TEST(NeighbourList, ReplaysTheCellListTraversalBitwise2D) {
  expect_replay_is_the_traversal<2>(2000, 0.06, 7);
}

TEST(NeighbourList, ReplaysTheCellListTraversalBitwise3D) {
  expect_replay_is_the_traversal<3>(4000, 0.15, 11);
}

TEST(NeighbourList, ReplaysWhatSeveralThreadsRecorded) {
  expect_replay_is_the_traversal<3>(4000, 0.15, 13, 3);
}

TEST(NeighbourList, ResetForgetsTheLastEvaluation) {
  NeighbourList<3> list;
  list.reset(2);
  list.begin(0);
  list.add(0, 1);
  list.end(0);
  EXPECT_EQ(list.pairs(), 1u);
  list.reset(2);
  EXPECT_EQ(list.pairs(), 0u);
  std::vector<Vec<3>> x(2, Vec<3>::Zero());
  int calls = 0;
  list.for_each(0, x, [&](std::uint32_t, const Vec<3>&, double) { ++calls; });
  EXPECT_EQ(calls, 0);
}

}  // namespace uwx
