// analyse_shock on synthetic gauge records: an ideal exponential shock (peak, arrival, θ), a
// ramped front, ambient pressure, NaN samples and a record too short for the decay.
#include "diag/shock_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace uwx {

namespace {

// Ambient p_a, then a linear rise over `rise` from t0 to Pm, then Pm exp(-(t - t0 - rise)/theta).
void record(double t0, double rise, double pm, double theta, double pa, double t_end, double dt,
            std::vector<double>& t, std::vector<double>& p) {
  for (double s = 0; s <= t_end; s += dt) {
    t.push_back(s);
    double q = 0;
    if (s >= t0 && s < t0 + rise) q = pm * (s - t0) / rise;
    if (s >= t0 + rise) q = pm * std::exp(-(s - t0 - rise) / theta);
    p.push_back(pa + q);
  }
}

}  // namespace

TEST(ShockSignal, ExponentialShock) {
  std::vector<double> t, p;
  record(100e-6, 2e-6, 20e6, 50e-6, 1e5, 600e-6, 0.25e-6, t, p);
  const ShockSignal s = analyse_shock(t, p, 1e5);
  EXPECT_NEAR(s.peak, 20e6, 1e-6 * 20e6);
  EXPECT_NEAR(s.t_peak, 102e-6, 0.26e-6);
  EXPECT_NEAR(s.t_arrival, 101e-6, 0.01e-6);  // half-way up the linear ramp
  EXPECT_NEAR(s.theta, 50e-6, 0.05e-6);       // linear interpolation between samples
}

TEST(ShockSignal, AmbientNotSubtractedShiftsTheLevels) {
  std::vector<double> t, p;
  record(10e-6, 1e-6, 1e6, 20e-6, 1e5, 200e-6, 0.1e-6, t, p);
  const ShockSignal with = analyse_shock(t, p, 1e5), without = analyse_shock(t, p);
  EXPECT_NEAR(with.peak, 1e6, 1.0);
  EXPECT_NEAR(without.peak, 1.1e6, 1.0);
  EXPECT_GT(without.theta, with.theta);  // the ambient tail delays the fall to Pm/e
}

TEST(ShockSignal, SkipsNaNAndReportsAShortRecord) {
  std::vector<double> t, p;
  record(50e-6, 1e-6, 5e6, 40e-6, 0, 70e-6, 0.5e-6, t, p);   // ends 19 us after the peak
  for (std::size_t k = 0; k < 40; ++k) p[k] = std::nan("");  // a gauge in air at first
  const ShockSignal s = analyse_shock(t, p);
  EXPECT_NEAR(s.peak, 5e6, 1.0);
  EXPECT_TRUE(std::isnan(s.theta));
  EXPECT_FALSE(std::isnan(s.t_arrival));
  const ShockSignal none = analyse_shock({0, 1}, {std::nan(""), std::nan("")});
  EXPECT_TRUE(std::isnan(none.peak));
}

}  // namespace uwx

namespace uwx {

TEST(ShockSignal, PositiveImpulseOfAnExponentialShock) {
  // Ramp 2 us to 20 MPa, then exp decay theta = 50 us; over the whole pulse to 5 theta after the
  // peak: the ramp's Pm rise/2 plus Pm theta (1 - e^-5).
  std::vector<double> t, p;
  record(100e-6, 2e-6, 20e6, 50e-6, 1e5, 600e-6, 0.25e-6, t, p);
  const double expected = 20e6 * 1e-6 + 20e6 * 50e-6 * (1.0 - std::exp(-5.0));
  EXPECT_NEAR(positive_impulse(t, p, 90e-6, 352e-6, 1e5), expected, 1e-4 * expected);
  // A window inside a sample interval is interpolated: the first 10 us of the decay.
  EXPECT_NEAR(positive_impulse(t, p, 102.1e-6, 112.1e-6, 1e5),
              20e6 * 50e-6 * (std::exp(-0.1e-6 / 50e-6) - std::exp(-10.1e-6 / 50e-6)), 2e-3);
  // Below ambient counts as zero; a record ending before t_to gives NaN.
  EXPECT_DOUBLE_EQ(positive_impulse(t, p, 0.0, 99e-6, 1e5), 0.0);
  EXPECT_TRUE(std::isnan(positive_impulse(t, p, 100e-6, 700e-6, 1e5)));
}

}  // namespace uwx
