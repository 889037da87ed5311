// Jet diagnostics: on a lattice sphere of gas in liquid the poles are the sphere's on the axis
// (to the lattice), one gas segment as long as the diameter and the poles' velocities those of
// the particles; a liquid column through the sphere (a pierced, toroidal bubble) leaves no gas on
// the axis, two gas spheres give two segments; a quarter with its two symmetry planes gives the
// whole sphere's figures; the liquid's density about the bubble is that of the liquid, and the
// Kelvin impulse of a translating sphere its added mass rho V / 2 times its velocity.
#include "diag/jet.hpp"

#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "kernel/wendland.hpp"

namespace uwx {

namespace {

using K = WendlandC2Kernel<3>;
constexpr double kDx = 0.02, kR = 0.2, kYc = 0.5;

/// A lattice block [lo, hi)^3 in x and z (y from 0 to 1) of spacing kDx, gas where `is_gas`; the
/// gas moves along y at v = -10 y, the liquid is at rest.
template <class GasFn>
AxisParticles<3> lattice(double lo, double hi, GasFn&& is_gas) {
  AxisParticles<3> p;
  const int n = static_cast<int>(std::lround((hi - lo) / kDx));
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < 50; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec<3> x(lo + (i + 0.5) * kDx, (j + 0.5) * kDx, lo + (k + 0.5) * kDx);
        const bool gas = is_gas(x);
        p.x.push_back(x);
        p.v.push_back(gas ? Vec<3>(0.0, -10.0 * x[1], 0.0) : Vec<3>::Zero());
        p.vol.push_back(kDx * kDx * kDx);
        p.h.push_back(1.3 * kDx);
        p.gas.push_back(gas);
        p.rho.push_back(gas ? 10.0 : 998.0);
      }
  return p;
}

bool in_sphere(const Vec<3>& x, double yc) {
  return x[0] * x[0] + (x[1] - yc) * (x[1] - yc) + x[2] * x[2] < kR * kR;
}

}  // namespace

TEST(Jet, PolesOfASphere) {
  const AxisParticles<3> p = lattice(-0.3, 0.3, [](const Vec<3>& x) { return in_sphere(x, kYc); });
  const JetMetrics m = jet_metrics<3, K>(p, 1, Vec<3>::Zero(), 0.25 * kDx);
  EXPECT_EQ(m.segments, 1);
  EXPECT_NEAR(m.pole_lo, kYc - kR, 0.5 * kDx);
  EXPECT_NEAR(m.pole_hi, kYc + kR, 0.5 * kDx);
  EXPECT_NEAR(m.gas_on_axis, 2 * kR, kDx);
  // At the wall the velocity is the mean of the gas's and the liquid's (at rest): about half.
  EXPECT_LT(m.v_hi, 0.0);
  EXPECT_GT(m.v_hi, -10.0 * (kYc + kR));
  EXPECT_NEAR(m.v_hi / m.v_lo, (kYc + kR) / (kYc - kR), 0.25 * (kYc + kR) / (kYc - kR));
}

TEST(Jet, TheLiquidAboutTheBubbleAndTheKelvinImpulse) {
  AxisParticles<3> p = lattice(-0.3, 0.3, [](const Vec<3>& x) { return in_sphere(x, kYc); });
  // Liquid far along the axis (beyond the gas's reach) at another density does not count.
  for (std::size_t k = 0; k < p.x.size(); ++k)
    if (p.x[k][1] > 0.9) p.rho[k] = 1200.0;
  const JetMetrics m = jet_metrics<3, K>(p, 1, Vec<3>::Zero(), 0.25 * kDx);
  EXPECT_NEAR(m.rho_liquid, 998.0, 1e-9);
  // A sphere of 0.1 m^3 at 2 m/s in water: added mass 49.9 kg, impulse 99.8 N s.
  EXPECT_NEAR(kelvin_impulse_sphere(998.0, 0.1, 2.0), 99.8, 1e-12);
  EXPECT_NEAR(kelvin_impulse_sphere(998.0, 0.1, -2.0), -99.8, 1e-12);
}

TEST(Jet, APiercedBubbleHasNoGasOnTheAxis) {
  const AxisParticles<3> p = lattice(-0.3, 0.3, [](const Vec<3>& x) {
    return in_sphere(x, kYc) && x[0] * x[0] + x[2] * x[2] > 0.08 * 0.08;
  });
  const JetMetrics m = jet_metrics<3, K>(p, 1, Vec<3>::Zero(), 0.25 * kDx);
  EXPECT_EQ(m.segments, 0);
  EXPECT_EQ(m.gas_on_axis, 0.0);
  EXPECT_TRUE(std::isnan(m.pole_lo));
}

TEST(Jet, TwoBubblesAreTwoSegments) {
  const AxisParticles<3> p = lattice(-0.12, 0.12, [](const Vec<3>& x) {
    const double r2 = x[0] * x[0] + x[2] * x[2];
    return r2 < 0.1 * 0.1 && (std::abs(x[1] - 0.25) < 0.11 || std::abs(x[1] - 0.75) < 0.11);
  });
  // Gas particles at y = 0.15 ... 0.35 and 0.65 ... 0.85: the edges half a spacing beyond. The
  // axis sampled at its default step (a fifth of the gas's h).
  const JetMetrics m = jet_metrics<3, K>(p, 1, Vec<3>::Zero());
  EXPECT_EQ(m.segments, 2);
  EXPECT_NEAR(m.pole_lo, 0.14, 0.25 * kDx);
  EXPECT_NEAR(m.pole_hi, 0.86, 0.25 * kDx);
  EXPECT_NEAR(m.gas_on_axis, 0.44, 0.5 * kDx);
}

TEST(Jet, AQuarterGivesTheWhole) {
  // The quarter x, z > 0 of the sphere's lattice as a ParticleSet, with the planes x = 0, z = 0.
  const AxisParticles<3> whole =
      lattice(-0.3, 0.3, [](const Vec<3>& x) { return in_sphere(x, kYc); });
  ParticleSet<3> ps;
  for (std::size_t k = 0; k < whole.x.size(); ++k) {
    if (whole.x[k][0] < 0 || whole.x[k][2] < 0) continue;
    ps.x.push_back(whole.x[k]);
    ps.v.push_back(whole.v[k]);
    ps.vol.push_back(whole.vol[k]);
    ps.h.push_back(whole.h[k]);
    ps.rho.push_back(whole.rho[k]);
    ps.phase.push_back(static_cast<std::uint8_t>(whole.gas[k] ? Phase::gas : Phase::water));
    ps.mat.push_back(0);
    ps.id.push_back(ps.id.size());
  }
  ps.n_owned = ps.x.size();
  const std::vector<MirrorPlane> planes{{0, 0.0}, {2, 0.0}};
  Vec<3> through;
  ASSERT_EQ(symmetry_axis<3>(planes, &through), 1);
  const JetMetrics q = measure_jet<3, K>(ps, planes, 1, through, 0.25 * kDx, MPI_COMM_WORLD);
  const JetMetrics m = jet_metrics<3, K>(whole, 1, Vec<3>::Zero(), 0.25 * kDx);
  EXPECT_EQ(q.segments, 1);
  EXPECT_NEAR(q.pole_lo, m.pole_lo, 1e-12);
  EXPECT_NEAR(q.pole_hi, m.pole_hi, 1e-12);
  EXPECT_NEAR(q.v_hi, m.v_hi, 1e-12);
  EXPECT_NEAR(q.rho_liquid, m.rho_liquid, 1e-9);
}

TEST(Jet, TheAxisOfThePlanes) {
  Vec<3> through;
  EXPECT_EQ(symmetry_axis<3>({{0, 1.5}, {2, 1.5}}, &through), 1);
  EXPECT_EQ(through[0], 1.5);
  EXPECT_EQ(through[2], 1.5);
  EXPECT_EQ(symmetry_axis<3>({{0, 1.5}}, &through), -1);
  EXPECT_EQ(symmetry_axis<3>({{0, 0.0}, {0, 1.0}}, &through), -1);
  Vec<2> through2;
  EXPECT_EQ(symmetry_axis<2>({{0, 0.0}}, &through2), 1);
}

}  // namespace uwx
