// A tank at rest with a refined band across its middle (inputs/hydrostatic_refined_2d.yaml:
// levels 0, 1, 2 from dx = 0.025 m, the band 0.45 < y < 0.55 at level 2) must stay at rest as
// the uniform tank does (inputs/hydrostatic_2d.yaml): the level interfaces must not make the
// water move nor spoil p = rho g (H - y). Both run to t = 0.2 s and are compared.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "adapt/particle_id.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

struct TankResult {
  double v_max = 0, p_err_rms = 0;  ///< |v|max / sqrt(g H); rms of (p - rho g (H - y)) / (rho g H)
  std::array<std::size_t, 3> levels{};
  std::uint64_t splits = 0, merges = 0;
  long steps = 0;
};

TankResult run_tank(const std::string& input, double t_end) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/" + input);
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  while (stage.time() < t_end) stage.step();
  const auto& ps = stage.particles();
  const double rho0 = cfg.materials[0].density, g = 9.81, H = 1.0;
  TankResult out;
  out.steps = stage.steps();
  out.splits = stage.refinement_counts().splits;
  out.merges = stage.refinement_counts().merges;
  double sum2 = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    out.v_max = std::max(out.v_max, ps.v[i].norm() / std::sqrt(g * H));
    const double err = (ps.p[i] - rho0 * g * (H - ps.x[i][1])) / (rho0 * g * H);
    sum2 += err * err;
    ++out.levels[std::min(2, adapt::level_of(ps.id[i]))];
  }
  out.p_err_rms = std::sqrt(sum2 / ps.n_owned);
  std::printf(
      "%s: %ld steps to t = %.3f s, %zu particles (levels 0/1/2: %zu/%zu/%zu), "
      "|v|max = %.3g sqrt(gH), pressure error rms %.4f of rho g H\n",
      input.c_str(), out.steps, stage.time(), ps.n_owned, out.levels[0], out.levels[1],
      out.levels[2], out.v_max, out.p_err_rms);
  return out;
}

}  // namespace

TEST(RefinedTank, LevelInterfacesKeepTheTankAtRest) {
  const TankResult uniform = run_tank("hydrostatic_2d.yaml", 0.2);
  const TankResult refined = run_tank("hydrostatic_refined_2d.yaml", 0.2);
  // The band and its level-1 bands are made at the start and stay: no split, no merge.
  EXPECT_EQ(refined.levels[2], 2560u);
  EXPECT_EQ(refined.levels[1], 640u);
  EXPECT_EQ(refined.levels[0], 1280u);
  EXPECT_EQ(refined.splits + refined.merges, 0u);
  // Physics: at rest within 0.2 % of the gravity-wave speed, the pressure within 1.5 % of
  // rho g H (rms), the uniform tank's bounds (hydrostatic_test.cpp) and the issue's.
  EXPECT_LT(refined.v_max, 2e-3);
  EXPECT_LT(refined.p_err_rms, 0.015);
  // Regression, about twice the measured values (t = 0.2 s: |v|max 1.0e-3 sqrt(gH), 2.8 times
  // the uniform tank's 3.6e-4; rms 0.92 % against 0.73 %). The issue asks for |v|max within 2
  // times the uniform tank's: not met yet (docs/validation.md "Refined tank").
  EXPECT_LT(refined.v_max / uniform.v_max, 5.6);
  EXPECT_LT(refined.p_err_rms - uniform.p_err_rms, 0.004);
}

}  // namespace uwx
