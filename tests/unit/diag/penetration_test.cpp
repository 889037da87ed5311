// Penetration count: gas particles more than `margin` on the liquid side of phi = 0, liquid
// particles more than `margin` on the gas side; particles within the margin are not counted.
#include "diag/penetration.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

namespace uwx {

namespace {

void add(ParticleSet<2>& ps, const Vec<2>& x, Phase phase) {
  const std::size_t i = ps.size();
  ps.resize(i + 1);
  ps.x[i] = x;
  ps.phase[i] = static_cast<std::uint8_t>(phase);
  ps.n_owned = ps.size();
}

}  // namespace

TEST(Penetration, FlatInterfaceCountsBeyondTheMargin) {
  const double y0 = 0.5, dx = 0.01;
  ParticleSet<2> ps;
  add(ps, Vec<2>(0.1, y0 - 0.5 * dx), Phase::water);  // in place
  add(ps, Vec<2>(0.1, y0 + 0.5 * dx), Phase::gas);    // in place
  add(ps, Vec<2>(0.2, y0 - 0.5 * dx), Phase::gas);    // within the margin
  add(ps, Vec<2>(0.3, y0 + 0.9 * dx), Phase::water);  // within the margin
  add(ps, Vec<2>(0.4, y0 - 1.5 * dx), Phase::gas);    // in the liquid
  add(ps, Vec<2>(0.5, y0 - 9.0 * dx), Phase::gas);    // in the liquid
  add(ps, Vec<2>(0.6, y0 + 1.1 * dx), Phase::water);  // in the gas
  const auto phi = [y0](const Vec<2>& x) { return x[1] - y0; };
  const Penetration p = count_penetration(ps, phi, dx, MPI_COMM_WORLD);
  EXPECT_EQ(p.gas_in_liquid, 2u);
  EXPECT_EQ(p.liquid_in_gas, 1u);
  EXPECT_EQ(p.total(), 3u);
}

TEST(Penetration, BubbleCountsOutsideRPlusMarginAndInsideRMinusMargin) {
  const Vec<2> c(0.5, 0.5);
  const double R = 0.25, dx = 0.02;
  ParticleSet<2> ps;
  add(ps, c + Vec<2>(0.0, R - 0.5 * dx), Phase::gas);     // in place
  add(ps, c + Vec<2>(R + 0.5 * dx, 0.0), Phase::gas);     // within the margin
  add(ps, c + Vec<2>(-R - 1.5 * dx, 0.0), Phase::gas);    // in the liquid
  add(ps, c + Vec<2>(0.0, -R + 0.5 * dx), Phase::water);  // within the margin
  add(ps, c, Phase::water);                               // in the gas
  add(ps, c + Vec<2>(0.1, 0.1), Phase::water);            // in the gas: r = 0.14 < R - dx
  const auto phi = [&](const Vec<2>& x) { return R - (x - c).norm(); };
  const Penetration p = count_penetration(ps, phi, dx, MPI_COMM_WORLD);
  EXPECT_EQ(p.gas_in_liquid, 1u);
  EXPECT_EQ(p.liquid_in_gas, 2u);
}

TEST(Penetration, NoParticlesCountNothing) {
  ParticleSet<2> ps;
  const Penetration p = count_penetration(
      ps, [](const Vec<2>& x) { return x[1]; }, 0.01, MPI_COMM_WORLD);
  EXPECT_EQ(p.total(), 0u);
}

}  // namespace uwx
