// Equations of state of the shock stage: JWL (thesis 2.37) and Mie-Grueneisen (2.38-2.39)
// against values worked out by hand, their limits, and the sound speed against finite
// differences of c^2 = dp/drho|_e + p/rho^2 dp/de|_rho.
#include <gtest/gtest.h>

#include <cmath>

#include "eos/eos_table.hpp"

namespace uwx {
namespace {

/// c^2 from central differences of p(rho, e).
template <class E>
double fd_c2(const E& eos, double rho, double e) {
  const double dr = 1e-6 * rho, de = 1e-6 * std::max(std::abs(e), 1e3);
  const double dpdr = (eos.pressure(rho + dr, e) - eos.pressure(rho - dr, e)) / (2 * dr);
  const double dpde = (eos.pressure(rho, e + de) - eos.pressure(rho, e - de)) / (2 * de);
  return dpdr + eos.pressure(rho, e) / (rho * rho) * dpde;
}

TEST(JwlEos, HandValuesForTnt) {
  const JwlEos tnt;  // defaults: the TNT set of docs/theory.md
  // eta = 1, e = 0: A (1 - 0.3/4.15) e^-4.15 + B (1 - 0.3/0.95) e^-0.95
  //   = 3.712e11 * 0.927711 * 0.0157608 + 3.231e9 * 0.684211 * 0.386741 = 6.28370e9 Pa
  EXPECT_NEAR(tnt.pressure(1630.0, 0.0), 6.28370e9, 1e4);
  // + w rho e0 = 0.3 * 1630 * 4.29e6 = 2.09781e9 Pa (the constant-volume explosion state)
  EXPECT_NEAR(tnt.pressure(1630.0, 4.29e6), 6.28370e9 + 2.09781e9, 1e4);
  EXPECT_DOUBLE_EQ(tnt.dp_de(2000.0, 1e6), 0.3 * 2000.0);
}

TEST(JwlEos, ExpandedLimitIsIdealGas) {
  const JwlEos tnt;
  // eta = 0.01: exp(-415) and exp(-95) vanish; p = w rho e, c^2 = w (1 + w) e.
  const double rho = 16.3, e = 1e6;
  EXPECT_NEAR(tnt.pressure(rho, e), 0.3 * rho * e, 1e-6 * 0.3 * rho * e);
  EXPECT_NEAR(tnt.sound_speed(rho, e), std::sqrt(0.3 * 1.3 * e), 1e-6 * std::sqrt(0.39 * e));
}

TEST(JwlEos, SoundSpeedMatchesFiniteDifferences) {
  const JwlEos tnt;
  for (double rho : {200.0, 800.0, 1630.0, 2228.0, 2600.0})
    for (double e : {1e5, 1e6, 4.29e6, 8e6}) {
      const double c2 = fd_c2(tnt, rho, e);
      ASSERT_GT(c2, 0.0);
      EXPECT_NEAR(tnt.sound_speed(rho, e), std::sqrt(c2), 1e-5 * std::sqrt(c2))
          << "rho " << rho << " e " << e;
    }
}

TEST(JwlEos, ChapmanJouguetStateOfTnt) {
  // On the products Hugoniot from the unreacted state (rho0, p = 0, e = 0),
  //   e = e0 + p (1/rho0 - 1/rho)/2, and JWL is linear in e, so p(rho) is explicit; the CJ
  // point is where the Rayleigh-line speed D^2 = p/(rho0^2 (1/rho0 - 1/rho)) is least.
  const JwlEos j;
  double d_min = 1e30, p_cj = 0, rho_cj = 0;
  for (double rho = 1700.0; rho < 3500.0; rho += 0.05) {
    const double dv = 1.0 / j.rho0 - 1.0 / rho;
    const double p = j.pressure(rho, j.e0) / (1.0 - 0.5 * j.omega * rho * dv);
    const double d = std::sqrt(p / (j.rho0 * j.rho0 * dv));
    if (d < d_min) {
      d_min = d;
      p_cj = p;
      rho_cj = rho;
    }
  }
  // tnt_cj_and_water_interface_computed.csv: D = 6929 m/s, P = 21.0 GPa, rho = 2228 kg/m^3.
  EXPECT_NEAR(d_min, 6930.0, 0.005 * 6930.0);
  EXPECT_NEAR(p_cj, 21.0e9, 0.01 * 21.0e9);
  EXPECT_NEAR(rho_cj, 2228.0, 0.01 * 2228.0);
}

TEST(MieGruneisenEos, HandValuesBothBranches) {
  const MieGruneisenEos w;  // AWG default: C 1500, S1 1.75, g0 0.28
  // mu = 0.1: 1000 * 1500^2 * 0.1 * (1 + 0.86 * 0.1) / (1 - 0.75 * 0.1)^2 = 2.85581e8 Pa
  EXPECT_NEAR(w.pressure(1100.0, 0.0), 2.85581e8, 1e3);
  EXPECT_NEAR(w.pressure(1100.0, 1e5), 2.85581e8 + 0.28 * 1000 * 1e5, 1e3);
  // mu = -0.1 (expansion): rho0 C^2 mu + g0 rho0 e = -2.25e8 + 2.8e7 e/1e5
  EXPECT_NEAR(w.pressure(900.0, 0.0), -2.25e8, 1e-3);
  EXPECT_NEAR(w.pressure(900.0, 1e5), -2.25e8 + 2.8e7, 1e-3);
  // At rest: p = 0 and c = C.
  EXPECT_DOUBLE_EQ(w.pressure(1000.0, 0.0), 0.0);
  EXPECT_NEAR(w.sound_speed(1000.0, 0.0), 1500.0, 1e-9);
}

TEST(MieGruneisenEos, FullParameterSetAndContinuityAtZero) {
  // The LS-DYNA style set with every term: S2, S3 and a non-zero.
  const MieGruneisenEos w{1000.0, 1480.0, 2.56, -1.986, 0.2268, 0.4934, 1.3937};
  // mu = 0.2, e = 0: S = 1 - 1.56*0.2 + 1.986*0.04/1.2 - 0.2268*0.008/1.44 = 0.752940;
  //   numerator 1000*1480^2*0.2*(1 + 0.7533*0.2 - 0.69685*0.04) = 4.91870e8;  p = 8.67620e8.
  EXPECT_NEAR(w.pressure(1200.0, 0.0), 8.67620e8, 2e3);
  // Continuous value and slope across mu = 0 (both branches give rho0 C^2 + a E per rho0).
  const double e = 2e5, d = 1e-7;
  EXPECT_NEAR(w.pressure(1000.0 * (1 + d), e), w.pressure(1000.0 * (1 - d), e),
              1e-3 * w.pressure(1000.0, e) + 1e3);
  EXPECT_NEAR(w.dp_drho(1000.0 * (1 + d), e), w.dp_drho(1000.0 * (1 - d), e),
              1e-4 * w.dp_drho(1000.0, e));
}

TEST(MieGruneisenEos, SoundSpeedMatchesFiniteDifferences) {
  const MieGruneisenEos awg;
  const MieGruneisenEos full{1000.0, 1480.0, 2.56, -1.986, 0.2268, 0.4934, 1.3937};
  const PolynomialWaterEos poly;
  for (double rho : {950.0, 990.0, 1010.0, 1200.0, 1500.0, 1800.0})
    for (double e : {0.0, 1e4, 1e6}) {
      for (const MieGruneisenEos* w : {&awg, &full}) {
        const double c2 = fd_c2(*w, rho, e);
        EXPECT_NEAR(w->sound_speed(rho, e), std::sqrt(c2), 1e-5 * std::sqrt(c2))
            << "rho " << rho << " e " << e;
      }
      const double c2 = fd_c2(poly, rho, e);
      EXPECT_NEAR(poly.sound_speed(rho, e), std::sqrt(c2), 1e-5 * std::sqrt(c2))
          << "polynomial rho " << rho << " e " << e;
    }
}

TEST(PolynomialWaterEos, HandValues) {
  const PolynomialWaterEos w;
  // mu = 0.1, e = 1e3: 2.19e8 + 9.224e7 + 8.767e6 + (0.4934 + 0.13937) * 1e6 = 3.2063977e8 Pa
  EXPECT_NEAR(w.pressure(1100.0, 1e3), 3.2063977e8, 1.0);
  // mu = -0.1: A1 mu + B0 rho0 e
  EXPECT_NEAR(w.pressure(900.0, 1e3), -2.19e8 + 0.4934e6, 1e-3);
  EXPECT_NEAR(w.sound_speed(1000.0, 0.0), std::sqrt(2.19e9 / 1000.0), 1e-9);
}

TEST(EosTable, VisitGivesTheMaterialsValues) {
  const TaitEos tait{1000.0, 50.0, 7.0, 0.0};
  const Eos table[3] = {tait, JwlEos{}, MieGruneisenEos{}};
  EXPECT_DOUBLE_EQ(evaluate_eos(table[0], 1010.0, 5.0).p, tait.pressure(1010.0));
  EXPECT_DOUBLE_EQ(evaluate_eos(table[1], 1630.0, 4.29e6).p, JwlEos{}.pressure(1630.0, 4.29e6));
  EXPECT_DOUBLE_EQ(evaluate_eos(table[2], 1100.0, 0.0).c,
                   MieGruneisenEos{}.sound_speed(1100.0, 0.0));
  EXPECT_EQ(reference_density(table[1]), 1630.0);
}

}  // namespace
}  // namespace uwx
