// TransitionWatch on a synthetic set of products: the charge mass from the explosive materials
// (times the symmetry), no firing while explosive is unburnt or off the K1 law, firing within the
// tolerance with the state scaled to the whole charge, and the csv row.
#include "stage/transition_watch.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uwx {

namespace {

CaseConfig two_materials() {
  CaseConfig c;
  c.dimension = 3;
  c.stage = StageKind::shock;
  MaterialConfig tnt, water;
  tnt.name = "tnt";
  tnt.eos = EosType::jwl;
  water.name = "water";
  water.eos = EosType::mie_gruneisen;
  c.materials = {tnt, water};
  c.transition.enabled = true;
  c.transition.depth = 3.5;
  c.transition.symmetry = 8;
  return c;
}

// 10 products particles of 1 g each (material 0) and 5 water particles (material 1), on rank 0.
ParticleSet<3> products(double rho, double p, Phase phase) {
  ParticleSet<3> ps;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    ps.resize(15);
    for (std::size_t i = 0; i < 15; ++i) {
      const bool gas = i < 10;
      ps.x[i] << 0.01 * double(i), 0, 0;
      ps.m[i] = gas ? 1e-3 : 1.0;
      ps.rho[i] = gas ? rho : 1000.0;
      ps.p[i] = gas ? p : 1e5;
      ps.phase[i] = static_cast<std::uint8_t>(gas ? phase : Phase::water);
      ps.mat[i] = gas ? 0 : 1;
      ps.id[i] = i;
    }
  }
  ps.n_owned = ps.size();
  return ps;
}

}  // namespace

TEST(TransitionWatch, FiresOnTheK1LawOnceBurnt) {
  const CaseConfig cfg = two_materials();
  const double rho = 100.0;  // W/V of the whole charge: 0.08 / (8 * 1e-4) = 100
  const double law = 1.396e5 * std::pow(100.0, 1.25);  // K1 (W/V)^1.25
  TransitionWatch<3> w(cfg, products(rho, law, Phase::explosive), MPI_COMM_WORLD);
  EXPECT_DOUBLE_EQ(w.charge_mass(), 8 * 10 * 1e-3);

  EXPECT_FALSE(w.check(1e-4, products(rho, law, Phase::explosive))) << "unburnt explosive";
  EXPECT_FALSE(w.check(2e-4, products(rho, 2 * law, Phase::gas)));
  EXPECT_NEAR(w.row()[5], 1.0, 1e-12);                  // error
  EXPECT_NEAR(w.row()[1], 8 * 10 * 1e-3 / rho, 1e-15);  // V of the whole charge
  EXPECT_FALSE(w.sizing().has_value());

  EXPECT_TRUE(w.check(3e-4, products(rho, 1.004 * law, Phase::gas)));
  ASSERT_TRUE(w.sizing().has_value());
  const bubble::BubbleSizing& b = *w.sizing();
  EXPECT_EQ(b.state.t, 3e-4);
  EXPECT_NEAR(b.state.p0, 1.004 * law, 1e-6 * law);
  EXPECT_NEAR(b.r0, std::cbrt(3 * 8e-4 / (4 * M_PI)), 1e-15);
  EXPECT_NEAR(b.state.error, 0.004, 1e-9);
  EXPECT_EQ(b.state.depth, 3.5);
  EXPECT_GT(b.r_max_rp, b.r0);
  EXPECT_TRUE(w.check(4e-4, products(rho, 3 * law, Phase::gas))) << "stays fired";
}

}  // namespace uwx
