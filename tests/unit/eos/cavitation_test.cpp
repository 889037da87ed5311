// The cavitation cut-off (eos/cavitation.hpp) and its key (materials.<liquid>.cavitation_pressure):
// the pressure is held at the cut-off where the EOS gives less, untouched above it; on at the
// vapour pressure of water by default in an explosion case only, written to the resolved case
// there; `off` and a number both read back.
#include "eos/cavitation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "eos/tait.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"

namespace uwx {
namespace {

TEST(Cavitation, CutsOnlyBelowTheCutOff) {
  bool cut = true;
  EXPECT_EQ(cavitation_cutoff(101325.0, 2339.0, cut), 101325.0);
  EXPECT_FALSE(cut);
  EXPECT_EQ(cavitation_cutoff(2339.0, 2339.0, cut), 2339.0);
  EXPECT_FALSE(cut);
  EXPECT_EQ(cavitation_cutoff(-4.2e5, 2339.0, cut), 2339.0);
  EXPECT_TRUE(cut);
  // Off (-inf) never cuts.
  EXPECT_EQ(cavitation_cutoff(-1e9, -INFINITY, cut), -1e9);
  EXPECT_FALSE(cut);
  // Water expanded by 1e-4 below its background of 101,325 Pa (c0 = 1500 m/s): the Tait law
  // gives 101325 - 3.214e8 * (1 - 0.9999^7) = -123,608 Pa; the cut-off holds it at 2339.
  const TaitEos water{1000.0, 1500.0, 7.0, 101325.0};
  const double p = water.pressure(999.9);
  EXPECT_NEAR(p, 101325.0 - water.p0() * (1.0 - std::pow(0.9999, 7.0)), 1e-6);
  EXPECT_LT(p, 0.0);
  EXPECT_EQ(cavitation_cutoff(p, kWaterVapourPressure20C, cut), 2339.0);
  EXPECT_TRUE(cut);
}

const char* kCase = R"(case: c
dimension: 2
domain: {lo: [0.0, 0.0], hi: [1.0, 1.0]}
particles: {spacing: 0.05}
materials:
  water: {density: 1000, sound_speed: 20, background_pressure: 101325}
  gas: {phase: gas, density: 10, eos: polytropic, pressure: 5000}
fill:
  - {material: water, lo: [0.0, 0.0], hi: [1.0, 1.0]}
physics: {gravity: [0.0, -9.81], density: summation}
time: {end: 0.01}
)";

CaseConfig read(const std::string& extra, std::string* resolved = nullptr) {
  YamlReader r = YamlReader::from_string(std::string(kCase) + extra, "case.yaml");
  const CaseConfig c = read_case(r);
  if (resolved) *resolved = c.resolved_yaml;
  return c;
}

TEST(Cavitation, OnByDefaultInAnExplosionCaseOnly) {
  std::string resolved;
  const CaseConfig plain = read("", &resolved);
  EXPECT_FALSE(std::isfinite(plain.materials[0].cavitation_pressure));
  EXPECT_EQ(resolved.find("cavitation_pressure"), std::string::npos);
  const CaseConfig explosion =
      read("charge: {mass: 0.055, centre: [0.5, 0.5], gas: gas}\n", &resolved);
  EXPECT_EQ(explosion.materials[0].cavitation_pressure, kWaterVapourPressure20C);
  EXPECT_FALSE(std::isfinite(explosion.materials[1].cavitation_pressure));  // the gas
  EXPECT_NE(resolved.find("cavitation_pressure: 2339"), std::string::npos);
}

TEST(Cavitation, AValueOrOffReadsBack) {
  const std::string explosion = "charge: {mass: 0.055, centre: [0.5, 0.5], gas: gas}\n";
  YamlReader off = YamlReader::from_string(std::string(kCase) + explosion, "case.yaml");
  off.set_override("materials.water.cavitation_pressure=off");
  EXPECT_FALSE(std::isfinite(read_case(off).materials[0].cavitation_pressure));
  YamlReader value = YamlReader::from_string(kCase, "case.yaml");
  value.set_override("materials.water.cavitation_pressure=-1.0e5");  // a tensile strength
  EXPECT_EQ(read_case(value).materials[0].cavitation_pressure, -1.0e5);
}

}  // namespace
}  // namespace uwx
