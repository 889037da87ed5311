// A tank of water at rest under gravity must stay at rest: after thousands of steps the largest
// speed stays a small fraction of sqrt(g H) and the pressure follows rho0 g (H - y).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

struct HydroResult {
  double v_max = 0, p_err_rms = 0, p_err_max_interior = 0, gauge_err_max = 0;
  long steps = 0;
};

HydroResult run_tank(const std::string& density_model, long steps,
                     const std::vector<std::string>& overrides = {}) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/hydrostatic_2d.yaml");
  r.set_override("physics.density=" + density_model);
  for (const std::string& o : overrides) r.set_override(o);
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  for (long s = 0; s < steps; ++s) stage.step();
  stage.evaluate();
  const auto& ps = stage.particles();
  const double rho0 = cfg.materials[0].density, g = 9.81, H = 1.0, dx = cfg.spacing;
  HydroResult out;
  out.steps = stage.steps();
  double sum2 = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    out.v_max = std::max(out.v_max, ps.v[i].norm());
    const double p_ref = rho0 * g * (H - ps.x[i][1]) + cfg.materials[0].background_pressure;
    const double err = (ps.p[i] - p_ref) / (rho0 * g * H);
    sum2 += err * err;
    // Interior: away from the free surface (kernel truncation) by one support radius.
    if (ps.x[i][1] < H - cfg.support_radius() - dx)
      out.p_err_max_interior = std::max(out.p_err_max_interior, std::abs(err));
  }
  out.p_err_rms = std::sqrt(sum2 / ps.n_owned);
  // The gauges of the case file (in the middle, by a side wall, by the floor) against
  // rho0 g (H - y), in units of rho0 g H.
  std::vector<GaugePoint> points;
  for (const GaugeConfig& gc : cfg.gauges) points.push_back({gc.name, gc.x});
  const GaugeReading gr = stage.read_pressure(points);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const double err =
        (gr.values[k] - cfg.materials[0].background_pressure - rho0 * g * (H - points[k].x[1])) /
        (rho0 * g * H);
    out.gauge_err_max = std::max(out.gauge_err_max, std::abs(err));
    std::printf("  gauge %s at y = %.2f m: %.1f Pa (error %.2g of rho g H)\n",
                points[k].name.c_str(), points[k].x[1], gr.values[k], err);
  }
  std::printf(
      "hydrostatic (%s): %ld steps, t = %.3f s, |v|max = %.4g m/s (%.3g sqrt(gH)), "
      "pressure error rms %.3g, interior max %.3g (of rho g H)\n",
      density_model.c_str(), out.steps, stage.time(), out.v_max, out.v_max / std::sqrt(g * H),
      out.p_err_rms, out.p_err_max_interior);
  return out;
}

}  // namespace

TEST(Hydrostatic, ContinuityTankStaysAtRest) {
  const HydroResult r = run_tank("continuity", 3000);
  // Measured (dx = 0.025 m, 3000 steps): |v|max = 1.9e-4 sqrt(gH), rms 0.9%, interior max 2.9%.
  EXPECT_LT(r.v_max / std::sqrt(9.81 * 1.0), 2e-3);  // < 0.2% of the gravity-wave speed
  EXPECT_LT(r.p_err_rms, 0.015);                     // < 1.5% of rho g H
  EXPECT_LT(r.p_err_max_interior, 0.05);
  EXPECT_LT(r.gauge_err_max, 0.02);  // the gauges: kernel-interpolated, Shepard-normalised
}

// A constant ambient pressure in the water EOS (the modified Tait form, thesis eq. 2.42, with
// P_atm) pushes the free surface outward unless the momentum equation subtracts it (docs/theory.md
// "Background pressure in the momentum equation"): with physics.momentum_reference_pressure
// equal to it the tank stays at rest as without.
TEST(Hydrostatic, AmbientPressureNeedsTheMomentumReference) {
  const std::string ambient = "materials.water.background_pressure=101325";
  const HydroResult with_ref =
      run_tank("continuity", 3000, {ambient, "physics.momentum_reference_pressure=101325"});
  EXPECT_LT(with_ref.v_max / std::sqrt(9.81 * 1.0), 2e-3);
  EXPECT_LT(with_ref.p_err_rms, 0.015);
  EXPECT_LT(with_ref.p_err_max_interior, 0.05);
  // Without it the surface particles are blown off (measured: |v|max 5 m/s by t = 0.3 s).
  const HydroResult without = run_tank("continuity", 600, {ambient});
  EXPECT_GT(without.v_max, 0.1);
}

}  // namespace uwx
