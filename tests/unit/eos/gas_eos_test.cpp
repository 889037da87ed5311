// The bubble-stage gas laws against values worked out by hand: the polytropic gas
// p = P_ref (rho/rho0)^kappa (thesis eq. 2.43 in density form) and the thesis's Tait form of the
// gas (eq. 2.45), P_Rmax [(rho/rho0)^gamma - 1] + p_b, and how the two relate.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

#include "eos/eos_table.hpp"

namespace uwx {
namespace {

TEST(PolytropicGasEos, HandValues) {
  const PolytropicGasEos g{1.0, 5968.0, 1.25};
  EXPECT_DOUBLE_EQ(g.pressure(1.0), 5968.0);
  // 2^1.25 = 2.378414230005442: p = 14194.376 Pa, c = sqrt(1.25 p / 2) = 94.18856 m/s
  EXPECT_NEAR(g.pressure(2.0), 14194.376124672, 1e-6);
  EXPECT_NEAR(g.sound_speed(2.0), 94.188561290, 1e-8);
  // c(rho0) = sqrt(1.25 * 5968) = sqrt(7460)
  EXPECT_NEAR(g.sound_speed(1.0), std::sqrt(7460.0), 1e-12);
  // A sphere compressed to half its radius: rho/rho0 = 8, p = P_ref 2^3.75 = 13.45434 P_ref
  EXPECT_NEAR(g.pressure(8.0) / 5968.0, 13.454342644059, 1e-10);
}

TEST(PolytropicGasEos, DensityInvertsPressure) {
  const PolytropicGasEos g{1.2, 1.0e5, 1.4};
  for (double rho : {0.3, 1.2, 5.0, 100.0})
    EXPECT_NEAR(g.density(g.pressure(rho)), rho, 1e-12 * rho);
}

TEST(PolytropicGasEos, SoundSpeedIsTheDerivative) {
  const PolytropicGasEos g{1.0, 5968.0, 1.25};
  for (double rho : {0.5, 1.0, 3.0, 2000.0}) {
    const double d = 1e-6 * rho;
    const double c2 = (g.pressure(rho + d) - g.pressure(rho - d)) / (2 * d);
    EXPECT_NEAR(g.sound_speed(rho), std::sqrt(c2), 1e-7 * std::sqrt(c2));
  }
}

TEST(ThesisGasEos, HandValues) {
  // Eq. 2.45: p = P_Rmax [(rho/rho0)^gamma - 1], TaitEos with P0 = P_Rmax: c0 = sqrt(gamma
  // P0/rho0).
  const double p_rmax = 5968.0, gamma = 1.25;
  const TaitEos t{1.0, std::sqrt(gamma * p_rmax / 1.0), gamma, 0.0};
  EXPECT_NEAR(t.p0(), p_rmax, 1e-9);
  EXPECT_NEAR(t.pressure(1.0), 0.0, 1e-9);  // zero at Rmax: the bubble starts as a void
  EXPECT_NEAR(t.pressure(2.0), 8226.376124672, 1e-6);
  EXPECT_NEAR(t.sound_speed(2.0), 94.188561290, 1e-8);  // the same dp/drho as the polytropic law
}

TEST(ThesisGasEos, WithBackgroundPRmaxIsThePolytropicLaw) {
  const double p_rmax = 5968.0, kappa = 1.25;
  const Eos tait = TaitEos{1.0, std::sqrt(kappa * p_rmax), kappa, p_rmax};
  const Eos poly = PolytropicGasEos{1.0, p_rmax, kappa};
  for (double rho : {0.5, 1.0, 2.0, 8.0, 1000.0}) {
    EXPECT_NEAR(evaluate_eos(tait, rho, 0.0).p, evaluate_eos(poly, rho, 0.0).p,
                1e-12 * evaluate_eos(poly, rho, 0.0).p);
    EXPECT_NEAR(evaluate_eos(tait, rho, 0.0).c, evaluate_eos(poly, rho, 0.0).c,
                1e-12 * evaluate_eos(poly, rho, 0.0).c);
  }
  EXPECT_DOUBLE_EQ(reference_state_pressure(tait), p_rmax);
  EXPECT_DOUBLE_EQ(reference_state_pressure(poly), p_rmax);
  EXPECT_NEAR(density_at(poly, 2.0 * p_rmax), std::pow(2.0, 1.0 / kappa), 1e-12);
  EXPECT_NEAR(density_at(tait, 2.0 * p_rmax), std::pow(2.0, 1.0 / kappa), 1e-12);
}

TEST(ModifiedTaitWater, CarriesTheAmbientPressure) {
  // Eq. 2.42 with the CASE 1 ambient P_ref = P_atm + rho g D = 101325 + 1000 * 9.81 * 3.5.
  const double p_ref = 101325.0 + 1000.0 * 9.81 * 3.5;
  EXPECT_NEAR(p_ref, 135660.0, 1e-9);
  const Eos water = TaitEos{1000.0, 1500.0, 7.0, p_ref};
  EXPECT_DOUBLE_EQ(reference_state_pressure(water), p_ref);
  // rho = 1001: P0 = 1500^2 * 1000 / 7 = 3.2142857e8, (1.001^7 - 1) = 7.021035e-3
  EXPECT_NEAR(evaluate_eos(water, 1001.0, 0.0).p,
              3.2142857142857e8 * (std::pow(1.001, 7) - 1) + p_ref, 1e-4);
  EXPECT_NEAR(evaluate_eos(water, 1001.0, 0.0).p - p_ref, 2.256761e6, 1.0);
}

TEST(EosTable, PolytropicGasIgnoresTheInternalEnergy) {
  const Eos e = PolytropicGasEos{1.0, 5968.0, 1.25};
  const EosState s = evaluate_eos(e, 2.0, 1e6);
  EXPECT_NEAR(s.p, 14194.376124672, 1e-6);
  EXPECT_NEAR(s.c, 94.188561290, 1e-8);
}

TEST(BarotropicEnergy, TheDerivativeIsPOverRhoSquared) {
  // e(rho) = int p/rho^2 drho (bubble_energy.csv): de/drho = p/rho^2 by central differences,
  // for the 1500 m/s water with its background, the soft far-field layer and the gas.
  const Eos water = TaitEos{1000.0, 1500.0, 7.0, 135660.0};
  const Eos layer = TaitEos{1000.0, 10.0, 7.0, 135660.0};
  const Eos gas = PolytropicGasEos{10.0, 5946.2, 1.25};
  for (const auto& [eos, rhos] : {std::pair{water, std::array{999.0, 1000.0, 1003.0}},
                                  std::pair{layer, std::array{990.0, 1000.0, 1010.0}},
                                  std::pair{gas, std::array{1.0, 10.0, 12000.0}}}) {
    for (double rho : rhos) {
      const double d = 1e-5 * rho;
      const double slope =
          (barotropic_energy(eos, rho + d) - barotropic_energy(eos, rho - d)) / (2 * d);
      const double p = evaluate_eos(eos, rho, 0.0).p;
      EXPECT_NEAR(slope, p / (rho * rho), 1e-6 * std::abs(p / (rho * rho)));
    }
  }
  // The liquid's is 0 at rho0, and a layer at p_b expanded by 1 % has given up p_b dV.
  EXPECT_EQ(barotropic_energy(water, 1000.0), 0.0);
  EXPECT_NEAR(barotropic_energy(layer, 990.0), -135660.0 * (1.0 / 990.0 - 1.0 / 1000.0),
              0.01 * 135660.0 * (1.0 / 990.0 - 1.0 / 1000.0));
  // The gas's is p/((kappa - 1) rho): 5946.2 / (0.25 * 10) J/kg at rho0.
  EXPECT_NEAR(barotropic_energy(gas, 10.0), 2378.48, 1e-9);
}

}  // namespace
}  // namespace uwx
