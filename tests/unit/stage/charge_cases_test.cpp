// The two cases of an explosion run (stage/charge_cases.hpp): the charge's 1D spherical shock
// case reads back as a valid case with the charge's lattice mass and transition settings; the
// bubble case gains the gas sphere of the sized radius at the charge centre, with the gas at
// P(Rmax); a bubble that does not fit is refused, except across a symmetry plane.
#include "stage/charge_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "io/config_error.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {

namespace {

CaseConfig bubble_case(std::array<double, 3> centre) {
  CaseConfig c;
  c.source = "case.yaml";
  c.name = "tnt";
  c.dimension = 3;
  c.lo = {0, 0, 0};
  c.hi = {3, 7, 3};
  MaterialConfig water, gas;
  water.name = "water";
  gas.name = "gas";
  gas.phase = MaterialPhase::gas;
  gas.density = 1.0;
  c.materials = {water, gas};
  FillConfig f;
  f.material = "water";
  f.hi = c.hi;
  c.fill = {f};
  c.charge.enabled = true;
  c.charge.mass = 0.055;
  c.charge.centre = centre;
  c.charge.gas = "gas";
  c.charge.gas_index = 1;
  c.charge.line = 12;
  c.charge.transition.enabled = true;
  c.charge.transition.depth = 3.5;
  c.charge.transition.rmax = 2;
  return c;
}

}  // namespace

TEST(ChargeCases, ChargeRadius) {
  // 4/3 pi R^3 1630 = W.
  const double r = charge_radius(0.0602);
  EXPECT_NEAR(4.0 / 3.0 * std::numbers::pi * r * r * r * 1630.0, 0.0602, 1e-15);
  EXPECT_NEAR(r, 0.0206589, 1e-7);
}

TEST(ChargeCases, ShockCaseIsASphericalCaseOfTheCharge) {
  const CaseConfig c = bubble_case({1.5, 3.5, 1.5});
  const CaseConfig s = shock_case(c);
  EXPECT_EQ(s.name, "tnt_shock");
  EXPECT_EQ(s.dimension, 1);
  EXPECT_EQ(s.stage, StageKind::shock);
  EXPECT_EQ(s.geometry, Geometry::spherical);
  const double rc = charge_radius(0.055);
  EXPECT_NEAR(s.hi[0], 100 * rc, 1e-12);
  // 40 shells in the charge: dx = rc/40, the edge between two shells.
  EXPECT_NEAR(s.spacing, rc / 40, 1e-15);
  ASSERT_EQ(s.fill.size(), 2u);
  EXPECT_DOUBLE_EQ(s.fill[0].hi[0], rc);
  EXPECT_TRUE(s.transition.enabled);
  EXPECT_EQ(s.transition.depth, 3.5);
  EXPECT_EQ(s.transition.rmax, 2);
  EXPECT_EQ(s.transition.symmetry, 1.0);
  // The water is the case's (density 1000 here), the viscosity the shock stage's defaults.
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].eos, EosType::jwl);
  EXPECT_EQ(s.materials[1].eos, EosType::mie_gruneisen);
  EXPECT_EQ(s.materials[1].mie_gruneisen.rho0, c.materials[0].density);
  EXPECT_EQ(s.av_alpha, 1.0);
  EXPECT_EQ(s.av_beta, 10.0);
  EXPECT_EQ(s.av_epsilon, 0.1);
  EXPECT_EQ(s.t_end, 2.0e-3 * std::cbrt(0.055 / 0.0602));
  // The lattice mass of the 40 shells: sum 4 pi r_i^2 rho0 dx = W (1 - 1/(4 N^2)).
  double w = 0;
  for (int i = 0; i < 40; ++i) w += 4 * std::numbers::pi * std::pow((i + 0.5) * s.spacing, 2);
  EXPECT_NEAR(w * 1630 * s.spacing / 0.055, 1.0 - 1.0 / (4 * 40 * 40), 1e-12);
}

TEST(ChargeCases, BubbleCaseGainsTheSizedBubble) {
  const CaseConfig c = bubble_case({1.5, 3.5, 1.5});
  bubble::BubbleSizing s;
  s.r_max_used = 0.56;
  s.p_at_r_max = 5300.0;
  const CaseConfig b = bubble_case_with(c, s);
  ASSERT_EQ(b.fill.size(), 2u);
  EXPECT_EQ(b.fill[1].shape, FillShape::sphere);
  EXPECT_EQ(b.fill[1].material_index, 1);
  EXPECT_EQ(b.fill[1].radius, 0.56);
  EXPECT_EQ(b.fill[1].centre, c.charge.centre);
  EXPECT_TRUE(b.fill[1].rayleigh_pressure);
  // The explosion bubble's gas is at its absolute P(Rmax), not in balance with the water.
  EXPECT_EQ(b.fill[1].inner_pressure, InnerPressure::absolute);
  // The thesis's Tait gas (2.45): P0 = c0^2 rho0 / gamma = P(Rmax).
  EXPECT_NEAR(b.materials[1].sound_speed * b.materials[1].sound_speed * b.materials[1].density /
                  b.materials[1].gamma,
              5300.0, 1e-9);
  // The polytropic gas: p = P(Rmax) at rho0.
  CaseConfig cp = c;
  cp.materials[1].eos = EosType::polytropic;
  cp.materials[1].polytropic.rho0 = 1.0;
  const CaseConfig bp = bubble_case_with(cp, s);
  EXPECT_EQ(bp.materials[1].polytropic.p_ref, 5300.0);
  EXPECT_NEAR(bp.materials[1].sound_speed, std::sqrt(1.25 * 5300.0 / 1.0), 1e-9);
  EXPECT_EQ(c.fill.size(), 1u);  // the case itself is unchanged
}

TEST(ChargeCases, ABubbleThatDoesNotFitIsRefused) {
  bubble::BubbleSizing s;
  s.r_max_used = 0.56;
  try {
    bubble_case_with(bubble_case({0.5, 3.5, 1.5}), s);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("case.yaml:12: charge: the sized bubble"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("along x"), std::string::npos) << e.what();
  }
  // Centred on a face (a symmetry plane): a half or an octant of the bubble is modelled.
  EXPECT_NO_THROW(bubble_case_with(bubble_case({0.0, 3.5, 0.0}), s));
}

// The explosion case states its water once: the liquid block that holds the charge gives the
// depth (below its top), P_atm (its background pressure) and rho; g is physics.gravity's; the
// shock stage's case is made from it and checkpoints the explosion case.
TEST(ChargeCases, TheWaterOfTheCaseSizesTheBubble) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/tnt55g_ci.yaml");
  const CaseConfig c = read_case(r);
  const TransitionConfig& t = c.charge.transition;
  EXPECT_EQ(t.depth, 3.5);  // 6.9375 - 3.4375
  EXPECT_EQ(t.atmospheric_pressure, 101325.0);
  EXPECT_EQ(t.gravity, 9.81);
  EXPECT_EQ(t.water_density, 1000.0);
  EXPECT_EQ(t.water_sound_speed, 1500.0);
  const CaseConfig s = shock_case(c);
  EXPECT_EQ(s.transition.depth, 3.5);
  EXPECT_EQ(s.materials[1].density, 1000.0);
  EXPECT_EQ(s.resolved_yaml, c.resolved_yaml);
  EXPECT_NE(c.resolved_yaml.find("shells: 40"), std::string::npos);
}

}  // namespace uwx
