// The remap of the shock stage's state at t* (bubble/radial_profile.hpp): averages over a
// particle's radial extent that conserve the shells' mass, volume and momentum, per phase.
#include "bubble/radial_profile.hpp"

#include <gtest/gtest.h>

namespace uwx::bubble {
namespace {

/// Four products shells, then four water shells, 1 cm apart.
RadialProfile four_and_four() {
  RadialProfile q;
  for (int k = 0; k < 8; ++k) {
    q.r.push_back(0.005 + 0.01 * k);
    q.gas.push_back(k < 4);
    q.mass.push_back(k < 4 ? 1.0 + k : 10.0);
    q.rho.push_back(k < 4 ? 100.0 * (k + 1) : 1000.0 + k);
    q.p.push_back(k < 4 ? 2e8 : 1e8 - 1e7 * k);
    q.e.push_back(k < 4 ? 1e6 : 1e3);
    q.v.push_back(100.0 * k);
  }
  return q;
}

TEST(RadialProfile, AveragesConserveMassVolumeAndMomentumOfOnePhase) {
  const RadialProfile q = four_and_four();
  // Shells 1 and 2 (products): density sum m / sum V, velocity sum m v / sum m, pressure by
  // volume.
  const RadialProfile::State s = q.average(0.01, 0.03, true);
  const double v1 = 2.0 / 200.0, v2 = 3.0 / 300.0;
  EXPECT_DOUBLE_EQ(s.rho, 5.0 / (v1 + v2));
  EXPECT_DOUBLE_EQ(s.v, (2.0 * 100.0 + 3.0 * 200.0) / 5.0);
  EXPECT_DOUBLE_EQ(s.p, 2e8);
  // The same window for the water holds none of its shells: its nearest one (shell 4).
  const RadialProfile::State w = q.average(0.01, 0.03, false);
  EXPECT_DOUBLE_EQ(w.rho, 1004.0);
  EXPECT_DOUBLE_EQ(w.v, 400.0);
  // A window across the contact takes only the phase asked for.
  EXPECT_DOUBLE_EQ(q.average(0.03, 0.05, true).rho, 4.0 / (4.0 / 400.0));
  EXPECT_DOUBLE_EQ(q.average(0.03, 0.05, false).rho, 1004.0);
  // Past the profile's end: its last water shell.
  EXPECT_DOUBLE_EQ(q.average(1.0, 1.1, false).v, 700.0);
}

TEST(RadialProfile, MassesAndEnergiesByPhase) {
  const RadialProfile q = four_and_four();
  EXPECT_DOUBLE_EQ(q.gas_mass(), 10.0);
  EXPECT_DOUBLE_EQ(q.total_mass(), 50.0);
  const auto g = q.energies(true);
  EXPECT_DOUBLE_EQ(g[0], 10.0 * 1e6);
  EXPECT_DOUBLE_EQ(g[1], 0.5 * (2.0 * 1e4 + 3.0 * 4e4 + 4.0 * 9e4));
}

}  // namespace
}  // namespace uwx::bubble
