// The shock-to-bubble hand-over (thesis §2.6): the K1-law criterion, the detector and the bubble
// sizing from the thesis's CASE 1 transition state (Table 3.3: 60.2 g TNT at 3.5 m,
// P0 = 80.330 MPa, R0 = 4.46498 cm).
#include "bubble/transition.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uwx::bubble {

namespace {

constexpr double kW = 0.0602, kDepth = 3.5, kP0 = 80.330e6, kR0 = 0.0446498;

TransitionState case1() {
  TransitionState s;
  s.t = 0.83e-3;
  s.p0 = kP0;
  s.volume = 4.0 / 3.0 * M_PI * kR0 * kR0 * kR0;
  s.w = kW;
  s.depth = kDepth;
  s.error = k1_law_error(kW, s.volume, kP0);
  return s;
}

}  // namespace

TEST(Transition, K1LawError) {
  const double v = 1e-3;
  const double law = k1_law_pressure(kW, v);
  EXPECT_NEAR(k1_law_error(kW, v, law), 0.0, 1e-15);
  EXPECT_NEAR(k1_law_error(kW, v, 2 * law), 1.0, 1e-14);
  EXPECT_NEAR(k1_law_error(kW, v, 0.5 * law), 0.5, 1e-14);
  // The thesis's CASE 1 state is on the law with the default K1 (which it defines) to 0.02 %.
  EXPECT_LT(case1().error, 5e-4);
}

TEST(Transition, DetectorFiresOnceBelowTolerance) {
  const double v = 1e-3, law = k1_law_pressure(kW, v);
  TransitionDetector det(kW, 0.005);
  EXPECT_FALSE(det.update(v, 1.10 * law));
  EXPECT_NEAR(det.last_error(), 0.10, 1e-12);
  EXPECT_FALSE(det.update(v, 1.006 * law));
  EXPECT_TRUE(det.update(v, 1.004 * law));
  EXPECT_TRUE(det.update(v, 1.5 * law)) << "stays fired";
  EXPECT_TRUE(det.fired());
}

TEST(Transition, SizesTheCase1Bubble) {
  RpParams water;  // rho 1000, P_atm 101325, g 9.81, no viscosity or surface tension
  const BubbleSizing b = size_bubble(case1(), water, RmaxChoice::mean);
  EXPECT_NEAR(b.r0, kR0, 1e-12);
  EXPECT_NEAR(b.p_ref, 101325.0 + 1000.0 * 9.81 * 3.5, 1e-9);
  // Rayleigh-Plesset from the thesis state: 0.5640 m (thesis Table 3.3), here within 0.5 %.
  EXPECT_NEAR(b.r_max_rp, 0.5640, 0.005 * 0.5640);
  // Empirical: 3.38 (0.0602 / 13.5)^(1/3) = 0.55634 m; thesis 0.5571 m (K_R = 3.384).
  EXPECT_NEAR(b.r_max_empirical, 3.38 * std::cbrt(kW / 13.5), 1e-12);
  // The two agree within 3 %, the agreement the hand-over needs (the thesis: 1.2 %).
  EXPECT_LT(std::abs(b.r_max_rp - b.r_max_empirical) / b.r_max_empirical, 0.03);
  EXPECT_DOUBLE_EQ(b.r_max_used, 0.5 * (b.r_max_rp + b.r_max_empirical));
  // Thesis eq. 2.43 at the radius used.
  EXPECT_NEAR(b.p_at_r_max, kP0 * std::pow(kR0 / b.r_max_used, 3.75), 1e-9 * b.p_at_r_max);
  EXPECT_GT(b.p_at_r_max, 5000.0);
  EXPECT_LT(b.p_at_r_max, 7000.0);
  // Half periods: RP 0.0463 s (the thesis read 0.04565 s), empirical 2.11 W^(1/3)/13.5^(5/6)/2.
  EXPECT_NEAR(b.half_period_rp, 0.04565, 0.02 * 0.04565);
  EXPECT_NEAR(b.half_period_empirical, 0.5 * 2.11 * std::cbrt(kW) / std::pow(13.5, 5.0 / 6.0),
              1e-15);

  EXPECT_DOUBLE_EQ(size_bubble(case1(), water, RmaxChoice::rayleigh_plesset).r_max_used,
                   b.r_max_rp);
  EXPECT_DOUBLE_EQ(size_bubble(case1(), water, RmaxChoice::empirical).r_max_used,
                   b.r_max_empirical);
  EXPECT_DOUBLE_EQ(size_bubble(case1(), water, RmaxChoice::keller_miksis).r_max_used, b.r_max_km);
}

TEST(Transition, KellerMiksisSizingIsTheCompressibleSolution) {
  RpParams water;
  water.c = 1450.0;
  const BubbleSizing b = size_bubble(case1(), water, RmaxChoice::keller_miksis);
  RpParams km = water;
  km.p0 = kP0;
  km.r0 = kR0;
  km.depth = kDepth;
  km.keller_miksis = true;
  const RpResult ref = solve_rayleigh_plesset(km);
  // (R0 passes through the volume: equal to round-off)
  EXPECT_NEAR(b.r_max_km, ref.r_max, 1e-12 * ref.r_max);
  EXPECT_NEAR(b.half_period_km, ref.t_r_max, 1e-12 * ref.t_r_max);
  EXPECT_DOUBLE_EQ(b.r_max_used, b.r_max_km);
  EXPECT_DOUBLE_EQ(b.time_to_r_max(), b.half_period_km);
  EXPECT_DOUBLE_EQ(b.sound_speed, 1450.0);
  // The liquid radiates part of the energy: below the incompressible value (2.44), and a stiffer
  // liquid comes closer to it.
  EXPECT_LT(b.r_max_km, 0.97 * b.r_max_rp);
  water.c = 1e5;
  const BubbleSizing stiff = size_bubble(case1(), water, RmaxChoice::keller_miksis);
  EXPECT_NEAR(stiff.r_max_km / stiff.r_max_rp, 1.0, 2e-3);
  // The other choices' times to Rmax.
  EXPECT_DOUBLE_EQ(size_bubble(case1(), water, RmaxChoice::mean).time_to_r_max(),
                   0.5 * (stiff.half_period_rp + stiff.half_period_empirical));
  EXPECT_DOUBLE_EQ(size_bubble(case1(), water, RmaxChoice::empirical).time_to_r_max(),
                   stiff.half_period_empirical);
}

TEST(Transition, JsonHoldsEveryKey) {
  const std::string j = transition_json(size_bubble(case1(), RpParams{}, RmaxChoice::mean));
  for (const char* key :
       {"t_star", "P0", "R0", "Rmax_RP", "Rmax_KM", "Rmax_empirical", "Rmax_used", "Rmax_choice",
        "P_Rmax", "half_period_RP", "half_period_KM", "half_period_empirical", "sound_speed"})
    EXPECT_NE(j.find(std::string("\"") + key + "\":"), std::string::npos) << key;
  EXPECT_EQ(j.front(), '{');
  EXPECT_NE(j.find("\"Rmax_choice\": \"mean\""), std::string::npos);
  EXPECT_EQ(j.find("nan"), std::string::npos);
}

TEST(Transition, RejectsAnEmptyState) {
  TransitionState s = case1();
  s.volume = 0;
  EXPECT_THROW(size_bubble(s, RpParams{}, RmaxChoice::mean), std::invalid_argument);
}

}  // namespace uwx::bubble
