#include "core/particles.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "decomp/particle_pack.hpp"

namespace uwx {

TEST(ParticleSet, PermuteOwnedKeepsGhosts) {
  ParticleSet<2> ps;
  ps.resize(4);
  for (std::size_t i = 0; i < 4; ++i) {
    ps.id[i] = i;
    ps.x[i] = Vec<2>(double(i), 0.0);
  }
  ps.n_owned = 3;
  ps.permute_owned(std::vector<std::size_t>{2, 0, 1});
  EXPECT_EQ(ps.id[0], 2u);
  EXPECT_EQ(ps.id[1], 0u);
  EXPECT_EQ(ps.id[2], 1u);
  EXPECT_EQ(ps.id[3], 3u);
  EXPECT_DOUBLE_EQ(ps.x[0][0], 2.0);
  ps.clear_ghosts();
  EXPECT_EQ(ps.size(), 3u);
}

/// Particle k of a set of n with every field distinct from every other particle's.
template <int D>
void fill_distinct(ParticleSet<D>& ps, std::size_t n) {
  ps.resize(n);
  ps.n_owned = n;
  for (std::size_t k = 0; k < n; ++k) {
    ParticleSet<D>::for_each_field([&](const auto& d) {
      using T = typename std::remove_cvref_t<decltype(d)>::Value;
      auto& a = ps.*d.member;
      if constexpr (std::is_same_v<T, Vec<D>>)
        a[k] = Vec<D>::Constant(0.25 + double(k));
      else
        a[k] = static_cast<T>(k + 1);
    });
  }
}

TEST(ParticleRegistry, NamesAreUniqueAndEveryFieldIsHandled) {
  std::set<std::string> names;
  ParticleSet<3>::for_each_field([&](const auto& d) {
    EXPECT_TRUE(names.insert(d.info.name).second) << d.info.name;
    EXPECT_NE(std::string(d.info.unit), "");
  });
  EXPECT_EQ(names.size(), ParticleSet<3>::field_count);
  // The fields the density/EOS pass computes, which ghosts take again.
  std::vector<std::string> refreshed;
  for_each_desc(kRefreshedFields<3>, [&](const auto& d) { refreshed.push_back(d.info.name); });
  EXPECT_EQ(refreshed, (std::vector<std::string>{"pressure", "density", "volume", "sound_speed"}));
}

TEST(ParticleRegistry, ResizeCopyAndPermuteTouchEveryField) {
  ParticleSet<2> ps;
  fill_distinct(ps, 3);
  const PackedParticle<2> first = pack(ps, 0), last = pack(ps, 2);
  ps.copy(2, 0);
  EXPECT_EQ(pack(ps, 0), last);
  ps.permute_owned(std::vector<std::size_t>{2, 1, 0});
  EXPECT_EQ(pack(ps, 0), last);
  ps.resize(5);
  ParticleSet<2> zero;
  zero.resize(1);
  EXPECT_EQ(pack(ps, 4), pack(zero, 0));  // new entries zeroed in every field
  EXPECT_NE(first, last);
}

TEST(ParticleRegistry, PackUnpackRoundTripsEveryField) {
  ParticleSet<3> a, b;
  fill_distinct(a, 4);
  b.resize(2);
  unpack(pack(a, 3), b, 1);
  EXPECT_EQ(pack(b, 1), pack(a, 3));
  EXPECT_EQ(packed_value(pack(a, 3), &ParticleSet<3>::id), 4u);
  EXPECT_EQ(packed_value(pack(a, 2), &ParticleSet<3>::x), Vec<3>::Constant(2.25));
  EXPECT_EQ(sizeof(PackedParticle<3>), 2 * 24 + 7 * 8 + 2 * 1 + 2 * 8 + 4);  // no padding
  // A subset of the fields only moves those.
  ParticleSet<3> c;
  c.resize(1);
  std::vector<std::byte> bytes;
  pack_particles(a, std::vector<std::size_t>{2}, kRefreshedFields<3>, bytes);
  EXPECT_EQ(bytes.size(), 4 * sizeof(double));
  unpack_fields(bytes.data(), c, 0, kRefreshedFields<3>);
  EXPECT_EQ(c.p[0], 3.0);
  EXPECT_EQ(c.c[0], 3.0);
  EXPECT_EQ(c.m[0], 0.0);
  EXPECT_EQ(c.id[0], 0u);
}

}  // namespace uwx
