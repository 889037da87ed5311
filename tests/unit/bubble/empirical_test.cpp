// The empirical bubble and shock-wave formulas against values computed by hand, and the thesis's
// empirical column of Table 3.3 (60.2 g and 483 g of TNT at 3.5 m).
#include "bubble/empirical.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace uwx::bubble {
namespace {

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(Empirical, MaxRadiusAndPeriodCase1) {
  // W = 0.0602 kg, D = 3.5 m: W/(D+10) = 0.0602/13.5 = 4.45926e-3, cube root 0.164597,
  // Rmax = 3.38 * 0.164597 = 0.556337 m. W^(1/3) = 0.391921, 13.5^(5/6) = exp(5/6 ln 13.5)
  // = exp(2.168908) = 8.748726, T = 2.11 * 0.391921 / 8.748726 = 0.0945228 s.
  EXPECT_NEAR(max_radius(0.0602, 3.5), 0.556337, 2e-6);
  EXPECT_NEAR(first_period(0.0602, 3.5), 0.0945228, 2e-7);
  // The thesis's empirical column (Table 3.3): 0.5571 m and T/2 = 0.0473 s.
  EXPECT_LT(rel(max_radius(0.0602, 3.5), 0.5571), 0.005);
  EXPECT_LT(rel(0.5 * first_period(0.0602, 3.5), 0.0473), 0.005);
}

TEST(Empirical, MaxRadiusAndPeriodCase2) {
  // W = 0.483 kg: W/13.5 = 0.0357778, cube root 0.329512, Rmax = 3.38 * 0.329512 = 1.113750 m;
  // W^(1/3) = 0.784601, T = 2.11 * 0.784601 / 8.748726 = 0.189229 s.
  EXPECT_NEAR(max_radius(0.483, 3.5), 1.113750, 4e-6);
  EXPECT_NEAR(first_period(0.483, 3.5), 0.189229, 1e-6);
  // Thesis Table 3.3: RP 1.1280 m with a relative error 0.0127 -> empirical 1.1280/1.0127
  // = 1.11385 m; T/2 = 0.09460 s.
  EXPECT_LT(rel(max_radius(0.483, 3.5), 1.11385), 0.005);
  EXPECT_LT(rel(0.5 * first_period(0.483, 3.5), 0.09460), 0.005);
}

TEST(Empirical, ConstantsOverride) {
  BubbleConstants c;
  c.k_r = 3.5;
  c.depth_offset = 10.1;
  // 3.5 * (1 / 20.1)^(1/3) = 3.5 * 0.367791 = 1.287269.
  EXPECT_NEAR(max_radius(1.0, 10.0, c), 1.287269, 2e-6);
}

TEST(Empirical, K1FromTheThesisTransitionStates) {
  // CASE 1: R0 = 0.0446498 m, V0 = 4/3 pi R0^3 = 3.728612e-4 m^3, W/V0 = 161.4542 kg/m^3,
  // (W/V0)^1.25 = exp(1.25 ln 161.4542) = exp(6.355277) = 575.5216,
  // K1 = 80.330e6 / 575.5216 = 1.395777e5 Pa (kg/m^3)^-1.25 (x 1000^1.25: 784.90 MPa
  // (g/cm^3)^-1.25).
  const double k1_case1 = k1_from_state(0.0602, 80.330e6, 0.0446498);
  EXPECT_NEAR(k1_case1, 1.395777e5, 2.0);
  // CASE 2: R0 = 0.0892428 m, V0 = 2.977201e-3 m^3, W/V0 = 162.2329, ^1.25 = exp(6.361291)
  // = 578.9935, K1 = 80.477e6 / 578.9935 = 1.389946e5 (781.62 MPa (g/cm^3)^-1.25).
  const double k1_case2 = k1_from_state(0.483, 80.477e6, 0.0892428);
  EXPECT_NEAR(k1_case2, 1.389946e5, 2.0);
  // The two agree to 0.42 %; the default K1 (1.396e5) is case 1's, rounded.
  EXPECT_NEAR(rel(k1_case2, k1_case1), 0.00418, 0.00002);
  EXPECT_LT(rel(BubbleConstants{}.k1, k1_case1), 3e-4);
}

TEST(Empirical, K1LawAndItsInverse) {
  // 1.396e5 * 100^1.25 = 1.396e5 * 316.228 = 4.41454e7 Pa.
  EXPECT_NEAR(k1_law_pressure(1.0, 0.01), 4.41454e7, 5e2);
  for (double p : {1e5, 8.033e7, 1e9}) {
    const double v = k1_law_volume(0.0602, p);
    EXPECT_LT(rel(k1_law_pressure(0.0602, v), p), 1e-13);
  }
  // With K1 from the CASE 1 state the law gives back its pressure; the default K1 within 2e-4.
  BubbleConstants c;
  c.k1 = k1_from_state(0.0602, 80.330e6, 0.0446498);
  EXPECT_LT(rel(k1_law_pressure(0.0602, sphere_volume(0.0446498), c), 80.330e6), 1e-14);
  EXPECT_LT(rel(k1_law_pressure(0.0602, sphere_volume(0.0446498)), 80.330e6), 2e-4);
  EXPECT_NEAR(sphere_radius(sphere_volume(0.3)), 0.3, 1e-15);
}

TEST(Empirical, PressureAtRmax) {
  // Thesis eq. 2.43 for CASE 1 at Rmax = 0.5640 m: (0.0446498/0.5640)^3.75
  // = exp(3.75 ln 0.0791663) = exp(3.75 * -2.536204) = exp(-9.510767) = 7.40503e-5,
  // p = 80.330e6 * 7.40503e-5 = 5948.5 Pa.
  EXPECT_NEAR(adiabatic_pressure(80.330e6, 0.0446498, 0.5640), 5948.5, 0.5);
  EXPECT_DOUBLE_EQ(adiabatic_pressure(2e5, 0.1, 0.1), 2e5);
}

TEST(Empirical, ShockImpulseCole) {
  // I = 5.76 kPa s W^(1/3) (W^(1/3)/R)^0.89: 1 kg at 1 m, and 60.2 g at 0.2 m (hand value).
  EXPECT_NEAR(shock_impulse(1.0, 1.0), 5760.0, 1e-9);
  EXPECT_NEAR(shock_impulse(0.0602, 0.2), 4108.2, 0.05);
}

TEST(Empirical, ShockWaveCole) {
  // W = 1 kg at 1 m: the constants themselves.
  EXPECT_NEAR(peak_pressure(kColeTnt, 1.0, 1.0), 52.16e6, 1e-6);
  EXPECT_NEAR(decay_constant(kColeTnt, 1.0, 1.0), 92.5e-6, 1e-15);
  // W = 0.0602 kg at 1 m: s = W^(1/3) = 0.391921, s^1.13 = exp(1.13 ln s) = exp(-1.058465)
  // = 0.346988, Pm = 52.16 * 0.346988 = 18.099 MPa; s^-0.22 = exp(0.206073) = 1.228843,
  // theta = 92.5e-6 * 0.391921 * 1.228843 = 44.549 us.
  EXPECT_NEAR(peak_pressure(kColeTnt, 0.0602, 1.0), 18.099e6, 2e3);
  EXPECT_NEAR(decay_constant(kColeTnt, 0.0602, 1.0), 44.549e-6, 5e-9);
  // One decay constant after the front: Pm / e.
  const double th = decay_constant(kColeTnt, 0.0602, 1.0);
  EXPECT_NEAR(shock_pressure(kColeTnt, 0.0602, 1.0, th), 18.099e6 / std::numbers::e, 1e3);
}

TEST(Empirical, ShockWaveGeersHunter) {
  // W = 8 kg at 4 m: s = 2/4 = 0.5, 0.5^1.13 = 0.456916, Pm = 52.4 * 0.456916 = 23.942 MPa;
  // 0.5^-0.23 = 1.172835, theta = 84e-6 * 2 * 1.172835 = 197.036 us.
  EXPECT_NEAR(peak_pressure(kGeersHunterTnt, 8.0, 4.0), 23.942e6, 2e3);
  EXPECT_NEAR(decay_constant(kGeersHunterTnt, 8.0, 4.0), 197.036e-6, 2e-9);
}

TEST(Empirical, ShockWaveZamyshlyayevRanges) {
  const double rc = 0.1;
  EXPECT_EQ(&zamyshlyayev_law(0.8, rc), &kZamyshlyayevNear);
  EXPECT_EQ(&zamyshlyayev_law(1.3, rc), &kZamyshlyayevFar);
  EXPECT_THROW(zamyshlyayev_law(0.5, rc), std::invalid_argument);
  EXPECT_THROW(zamyshlyayev_law(30.0, rc), std::invalid_argument);
  // Near field, W = 1 kg at 0.8 m: 44.1 * 1.25^1.5 = 44.1 * 1.397542 = 61.632 MPa.
  EXPECT_NEAR(peak_pressure(zamyshlyayev_law(0.8, rc), 1.0, 0.8), 61.632e6, 2e3);
}

}  // namespace
}  // namespace uwx::bubble
