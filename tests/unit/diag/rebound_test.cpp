// The end of the first rebound (diag/rebound.hpp): a damped pulsation V(t) from a maximum at
// rest fires once past its second maximum, not at the noise round the minimum.
#include "diag/rebound.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace uwx {

TEST(ReboundWatch, FiresPastTheSecondMaximum) {
  // V = 1 - 0.45 (1 - cos(2 pi t)) e^(-t): a maximum at t = 0, minimum near t = 0.5, the
  // rebound maximum near t = 1 (below 1), plus a small ripple at the minimum.
  ReboundWatch w;
  double fired_at = -1, t_max = 0, v_max = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * 1e-3;
    const double v = 1.0 - 0.45 * (1.0 - std::cos(2 * std::numbers::pi * t)) * std::exp(-t) +
                     0.004 * std::sin(200 * t);
    if (t > 0.5 && t < 1.5 && v > v_max) {
      v_max = v;
      t_max = t;
    }
    if (w.feed(t, v) && fired_at < 0) fired_at = t;
  }
  ASSERT_GT(fired_at, 0.0);
  EXPECT_NEAR(w.rebound_maximum().t, t_max, 1e-12);
  EXPECT_NEAR(w.rebound_maximum().v, v_max, 1e-12);
  EXPECT_GT(fired_at, t_max);
  EXPECT_LT(fired_at, t_max + 0.2);  // 1 % of V0 below the maximum comes soon after it
  EXPECT_NEAR(w.minimum().t, 0.5, 0.05);
  EXPECT_DOUBLE_EQ(w.expected_rebound_time(), 2.0 * w.minimum().t);
  EXPECT_NEAR(w.expected_rebound_time(), t_max, 0.1);
  EXPECT_DOUBLE_EQ(w.initial_volume(), 1.0);
  EXPECT_TRUE(w.done());
}

TEST(ReboundWatch, DoesNotFireDuringTheCollapseOrAtTheMinimum) {
  ReboundWatch w;
  for (int k = 0; k <= 500; ++k) {  // down to the minimum only, with a ripple of 0.4 % V0
    const double t = k * 1e-3;
    EXPECT_FALSE(
        w.feed(t, 0.55 + 0.45 * std::cos(2 * std::numbers::pi * t) + 0.004 * std::sin(300 * t)));
  }
  EXPECT_FALSE(w.done());
  EXPECT_TRUE(std::isnan(w.expected_rebound_time()));  // not rising yet: no estimate
}

}  // namespace uwx
