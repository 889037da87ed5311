// The halo on P ranks: exchange() gives each rank, with every field, the foreign particles near
// its box, and refresh() re-sends any list of fields of the registry onto the same ghosts, leaving
// the others as they were.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdint>
#include <map>
#include <tuple>

#include "decomp/halo.hpp"

namespace uwx {
namespace {

/// The fields of particle id at "generation" g (g changes what a refresh should bring).
double value(std::uint64_t id, int g, int field) {
  return 1000.0 * g + 10.0 * double(id) + field;
}

TEST(Halo, RefreshSendsTheListedFieldsOnly) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  // A 1 x 1 square cut into P vertical strips; 20 x 20 particles, each rank owning its strip.
  std::vector<Box<2>> boxes(size);
  for (int r = 0; r < size; ++r) {
    boxes[r].lo = Vec<2>(double(r) / size, 0.0);
    boxes[r].hi = Vec<2>(double(r + 1) / size, 1.0);
  }
  ParticleSet<2> ps;
  std::map<std::uint64_t, Vec<2>> all;  // every particle's position
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      const std::uint64_t id = 20 * j + i;
      const Vec<2> x((i + 0.5) / 20, (j + 0.5) / 20);
      all[id] = x;
      if (!boxes[rank].contains(x)) continue;
      const std::size_t k = ps.size();
      ps.resize(k + 1);
      ps.x[k] = x;
      ps.id[k] = id;
      ps.e[k] = value(id, 0, 1);
      ps.p[k] = value(id, 0, 2);
      ps.h[k] = value(id, 0, 3);
    }
  ps.n_owned = ps.size();
  Halo<2> halo;
  const double range = 0.12;
  halo.set_boxes(boxes, rank, range);
  halo.exchange(ps, MPI_COMM_WORLD);
  // Every foreign particle within range of the box, and only those, with its fields.
  std::size_t expected = 0;
  for (const auto& [id, x] : all)
    if (!boxes[rank].contains(x) && distance2(boxes[rank], x) < range * range) ++expected;
  ASSERT_EQ(ps.size() - ps.n_owned, expected);
  EXPECT_EQ(halo.ghost_count(), expected);
  for (std::size_t k = ps.n_owned; k < ps.size(); ++k) {
    EXPECT_EQ(ps.x[k], all.at(ps.id[k]));
    EXPECT_EQ(ps.e[k], value(ps.id[k], 0, 1));
    EXPECT_EQ(ps.p[k], value(ps.id[k], 0, 2));
  }
  // New values on the owners; a refresh of (e, h) brings those two and leaves p as it was.
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    ps.e[i] = value(ps.id[i], 1, 1);
    ps.p[i] = value(ps.id[i], 1, 2);
    ps.h[i] = value(ps.id[i], 1, 3);
  }
  constexpr auto e_and_h = std::make_tuple(
      field(&ParticleSet<2>::e,
            {"e", "J/kg", false, false, FieldOutput::never, FieldMerge::mass_mean}),
      field(&ParticleSet<2>::h, {"h", "m", false, false, FieldOutput::never, FieldMerge::set}));
  halo.refresh(ps, MPI_COMM_WORLD, e_and_h);
  for (std::size_t k = ps.n_owned; k < ps.size(); ++k) {
    EXPECT_EQ(ps.e[k], value(ps.id[k], 1, 1));
    EXPECT_EQ(ps.h[k], value(ps.id[k], 1, 3));
    EXPECT_EQ(ps.p[k], value(ps.id[k], 0, 2));
  }
  // The default list: the fields the density/EOS pass computes (p among them).
  halo.refresh(ps, MPI_COMM_WORLD);
  for (std::size_t k = ps.n_owned; k < ps.size(); ++k) EXPECT_EQ(ps.p[k], value(ps.id[k], 1, 2));
}

}  // namespace
}  // namespace uwx
