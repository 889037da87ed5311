// The cell list and the 2^D-tree find exactly the brute-force neighbour sets (uniform, lattice
// on cell boundaries, clustered with coincident points, points outside the cell-list box), and
// the cell list visits neighbours in an order fixed by the keys, not by storage order.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "nbr/brute_force.hpp"
#include "nbr/cell_list.hpp"
#include "nbr/octree.hpp"

namespace uwx {

// Typed-test parameters, named so that CTest names read NeighbourSearchTest.X<uwx::nbr_dims::D2>.
namespace nbr_dims {
struct D1 {
  static constexpr int value = 1;
};
struct D2 {
  static constexpr int value = 2;
};
struct D3 {
  static constexpr int value = 3;
};
}  // namespace nbr_dims

namespace {

template <int D>
using Points = std::vector<Vec<D>>;

template <int D>
Box<D> unit_box() {
  return Box<D>{Vec<D>::Zero(), Vec<D>::Ones()};
}

template <int D>
Vec<D> uniform_point(std::mt19937_64& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  Vec<D> p;
  for (int d = 0; d < D; ++d) p[d] = u(rng);
  return p;
}

template <int D>
Points<D> uniform_points(std::size_t n, double lo, double hi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Points<D> x(n);
  for (auto& p : x) p = uniform_point<D>(rng, lo, hi);
  return x;
}

// Lattice origin + i * dx, i in [0, m)^D.
template <int D>
Points<D> lattice_points(int m, double dx, double origin) {
  Points<D> x;
  const int my = D > 1 ? m : 1, mz = D > 2 ? m : 1;
  for (int c = 0; c < mz; ++c)
    for (int b = 0; b < my; ++b)
      for (int a = 0; a < m; ++a) {
        const std::array<int, 3> i{a, b, c};
        Vec<D> p;
        for (int d = 0; d < D; ++d) p[d] = origin + i[d] * dx;
        x.push_back(p);
      }
  return x;
}

// A few dense Gaussian clumps in the unit box, outliers in [-1, 2]^D, and coincident points
// (a stack of copies bigger than any leaf, and scattered duplicate pairs).
template <int D>
Points<D> clustered_points(std::size_t per_clump, double sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  Points<D> x;
  for (int c = 0; c < 4; ++c) {
    const Vec<D> centre = uniform_point<D>(rng, 0.2, 0.8);
    for (std::size_t k = 0; k < per_clump; ++k) {
      Vec<D> p = centre;
      for (int d = 0; d < D; ++d) p[d] += g(rng);
      x.push_back(p);
    }
  }
  for (int k = 0; k < 40; ++k) x.push_back(uniform_point<D>(rng, -1.0, 2.0));
  const Vec<D> stack_in = x[3], stack_out = x[x.size() - 1];
  for (int k = 0; k < 40; ++k) x.push_back(stack_in);
  for (int k = 0; k < 12; ++k) x.push_back(stack_out);
  const std::size_t n0 = x.size();
  for (std::size_t k = 0; k < n0; k += 17) x.push_back(x[k]);
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

// The particles themselves plus random probes, some far outside the box.
template <int D>
Points<D> queries_for(const Points<D>& x, std::uint64_t seed) {
  Points<D> q = x;
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 200; ++k) q.push_back(uniform_point<D>(rng, -0.7, 1.7));
  return q;
}

// Compares the sorted neighbour sets of cell list and octree (leaf sizes 1 and 8) against brute
// force for every query, and that dx and r2 handed to the callback are xi - x_j and |dx|^2.
template <int D>
void expect_same_neighbours(const Points<D>& x, const Box<D>& box, double radius,
                            const std::string& what) {
  const std::size_t n = x.size();
  std::vector<std::uint64_t> key(n);
  std::iota(key.begin(), key.end(), 0);
  CellList<D> cells;
  cells.build(x, key, n, box, radius);
  Octree<D> tree1, tree8;
  tree1.build(x, n, 1);
  tree8.build(x, n, 8);
  const double radius2 = radius * radius;
  const Points<D> queries = queries_for(x, n);
  std::size_t mismatches = 0, bad_args = 0, total = 0;
  std::string first;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Vec<D>& xi = queries[q];
    const std::vector<std::uint32_t> ref = brute_force_neighbours(x, n, xi, radius);
    total += ref.size();
    auto collect = [&](const auto& search) {
      std::vector<std::uint32_t> got;
      search.for_each_neighbour(xi, radius2, [&](std::uint32_t j, const Vec<D>& dx, double r2) {
        got.push_back(j);
        if (!(dx == Vec<D>(xi - x[j])) || r2 != dx.squaredNorm()) ++bad_args;
      });
      std::sort(got.begin(), got.end());
      return got;
    };
    const std::vector<std::uint32_t> c = collect(cells), t1 = collect(tree1), t8 = collect(tree8);
    if (c != ref || t1 != ref || t8 != ref) {
      if (mismatches++ == 0) {
        std::ostringstream s;
        s << "query " << q << ": brute " << ref.size() << ", cells " << c.size() << ", tree(1) "
          << t1.size() << ", tree(8) " << t8.size();
        first = s.str();
      }
    }
  }
  EXPECT_EQ(mismatches, 0u) << what << ": first " << first;
  EXPECT_EQ(bad_args, 0u) << what;
  // The sets are not trivial: on average several neighbours per query.
  EXPECT_GT(static_cast<double>(total) / queries.size(), 2.0) << what;
}

template <class T>
class NeighbourSearchTest : public ::testing::Test {
 protected:
  static constexpr int D = T::value;
  // Sizes and radii giving ~15-60 neighbours per particle in the unit box.
  static constexpr std::size_t n = D == 1 ? 400 : D == 2 ? 2000 : 3000;
  static constexpr double radius = D == 1 ? 0.02 : D == 2 ? 0.1 : 0.15;
};

using Dims = ::testing::Types<nbr_dims::D1, nbr_dims::D2, nbr_dims::D3>;
TYPED_TEST_SUITE(NeighbourSearchTest, Dims);

TYPED_TEST(NeighbourSearchTest, UniformRandom) {
  constexpr int D = TestFixture::D;
  const auto x = uniform_points<D>(TestFixture::n, 0.0, 1.0, 11);
  expect_same_neighbours<D>(x, unit_box<D>(), TestFixture::radius, "uniform");
}

TYPED_TEST(NeighbourSearchTest, LatticeOnCellBoundaries) {
  constexpr int D = TestFixture::D;
  const int m = D == 1 ? 200 : D == 2 ? 40 : 14;
  // dx a power of two (exact arithmetic) and decimal spacings (rounded): the cell size is 2 dx
  // or 3 dx with the box from the first to the last lattice point, so lattice planes fall on cell
  // boundaries and many pairs lie exactly at the search radius.
  for (double dx : {0.0625, 0.1, 0.3, 1.0 / 3.0}) {
    for (int cells_per : {2, 3}) {
      for (double origin : {0.0, -0.35}) {
        const auto x = lattice_points<D>(m, dx, origin);
        Box<D> box;
        box.lo = Vec<D>::Constant(origin);
        box.hi = Vec<D>::Constant(origin + (m - 1) * dx);
        std::ostringstream what;
        what << "lattice dx " << dx << " radius " << cells_per << " dx origin " << origin;
        expect_same_neighbours<D>(x, box, cells_per * dx, what.str());
      }
    }
  }
}

TYPED_TEST(NeighbourSearchTest, ClusteredWithCoincidentPoints) {
  constexpr int D = TestFixture::D;
  const auto x = clustered_points<D>(TestFixture::n / 4, 0.5 * TestFixture::radius, 13);
  expect_same_neighbours<D>(x, unit_box<D>(), TestFixture::radius, "clustered");
  Octree<D> tree;
  tree.build(x, x.size(), 1);
  EXPECT_LE(tree.depth(), Octree<D>::kMaxDepth);
}

TYPED_TEST(NeighbourSearchTest, PointsOutsideCellListBox) {
  constexpr int D = TestFixture::D;
  // Points spread over [-0.5, 1.5]^D, the cell list told about [0, 1]^D only: the outside points
  // are clamped into the edge cells and must still be found.
  const auto x = uniform_points<D>(TestFixture::n, -0.5, 1.5, 17);
  expect_same_neighbours<D>(x, unit_box<D>(), TestFixture::radius, "outside box");
}

TYPED_TEST(NeighbourSearchTest, AllPointsCoincident) {
  constexpr int D = TestFixture::D;
  const Points<D> x(100, Vec<D>::Constant(0.25));
  expect_same_neighbours<D>(x, unit_box<D>(), TestFixture::radius, "coincident");
}

TYPED_TEST(NeighbourSearchTest, CellListOrderIndependentOfStorage) {
  constexpr int D = TestFixture::D;
  // Lattice points (on cell boundaries), random points and coincident copies; unique keys.
  Points<D> x = lattice_points<D>(D == 1 ? 60 : D == 2 ? 20 : 8, 0.05, 0.0);
  const Points<D> r = uniform_points<D>(TestFixture::n / 2, -0.2, 1.2, 23);
  x.insert(x.end(), r.begin(), r.end());
  const std::size_t distinct = x.size();
  for (std::size_t k = 0; k < 60; ++k) x.push_back(x[(7 * k) % distinct]);
  const std::size_t n = x.size();
  std::mt19937_64 rng(29);
  std::vector<std::uint64_t> ids(n);
  std::iota(ids.begin(), ids.end(), 1000);
  std::shuffle(ids.begin(), ids.end(), rng);
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = ids[i] * 32 + i % 5;  // id * 32 + image code
  // The same points in another storage order: x2[k] = x[perm[k]].
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Points<D> x2(n);
  std::vector<std::uint64_t> key2(n);
  for (std::size_t k = 0; k < n; ++k) {
    x2[k] = x[perm[k]];
    key2[k] = key[perm[k]];
  }
  const double radius = TestFixture::radius, radius2 = radius * radius;
  CellList<D> a, b;
  a.build(x, key, n, unit_box<D>(), radius);
  b.build(x2, key2, n, unit_box<D>(), radius);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint64_t> ka, kb;
    std::vector<double> ra, rb;
    a.for_each_neighbour(x[i], radius2, [&](std::uint32_t j, const Vec<D>&, double r2) {
      ka.push_back(key[j]);
      ra.push_back(r2);
    });
    b.for_each_neighbour(x[i], radius2, [&](std::uint32_t j, const Vec<D>&, double r2) {
      kb.push_back(key2[j]);
      rb.push_back(r2);
    });
    if (ka != kb || ra != rb) ++differing;
  }
  EXPECT_EQ(differing, 0u);
}

}  // namespace
}  // namespace uwx
