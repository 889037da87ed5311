// Rising bubble, Hysing et al. (2009) test case 1, at the coarse resolution of
// inputs/hysing_case1.yaml (dx = 1/40, 3200 particles, ~22,800 steps): the centroid height at
// t = 3 within 5 % and the largest rise velocity within 10 % of the MooNMD reference
// (Hysing et al. 2009, MooNMD level 4: y_c(3) = 1.0818, v_max = 0.2417 at t = 0.92,
// circularity min 0.9013 at t = 1.90). The finer runs are in docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>

#include "diag/bubble.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

TEST(Hysing, Case1CoarseRiseAgreesWithTheReference) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/hysing_case1.yaml");
  const CaseConfig cfg = read_case(r);
  ASSERT_EQ(cfg.spacing, 0.025);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  const GaussianKernel<2> colour(2.0 * cfg.spacing);  // as in bubble.csv
  double v_max = 0, t_v_max = 0, c_min = 1, t_c_min = 0, next = 0.01;
  BubbleMetrics b;
  while (stage.time() < cfg.t_end * (1 - 1e-12)) {
    stage.step();
    if (stage.time() < next * (1 - 1e-9)) continue;
    while (next <= stage.time() * (1 + 1e-9)) next += 0.01;
    b = measure_bubble(stage.particles(), colour, 0.5 * cfg.spacing, MPI_COMM_WORLD);
    if (b.rise_velocity > v_max) v_max = b.rise_velocity, t_v_max = stage.time();
    if (b.circularity < c_min) c_min = b.circularity, t_c_min = stage.time();
  }
  const double y3 = b.centroid[1];
  std::printf(
      "Hysing case 1, dx = %g: %ld steps; y_c(%.3f) = %.4f (ref 1.0818, %+.2f %%), v_max = %.4f "
      "at t = %.2f (ref 0.2417 at 0.92, %+.2f %%), circularity min %.4f at t = %.2f (ref 0.9013 "
      "at 1.90)\n",
      cfg.spacing, stage.steps(), stage.time(), y3, 100 * (y3 / 1.0818 - 1), v_max, t_v_max,
      100 * (v_max / 0.2417 - 1), c_min, t_c_min);
  EXPECT_NEAR(y3, 1.0818, 0.05 * 1.0818);
  EXPECT_NEAR(v_max, 0.2417, 0.10 * 0.2417);
  // Regression bounds at the measured values (dx = 0.025, 22,835 steps: y_c(3) = 1.0849,
  // v_max = 0.2449 at t = 0.85): a change of 0.1 % in either is seen.
  EXPECT_NEAR(y3, 1.0849, 0.001 * 1.0849);
  EXPECT_NEAR(v_max, 0.2449, 0.001 * 0.2449);
}

}  // namespace uwx
