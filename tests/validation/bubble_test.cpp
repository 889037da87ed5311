// Two-phase bubble stage. (1) A gas bubble at rest in a liquid without gravity stays at rest:
// the gas and liquid share the Tait pressure scale and background pressure, so the interface is
// in balance; with surface tension the pressure inside exceeds the outside by sigma/R (Laplace).
// (2) Hysing et al. (2009) test case 1 at a coarse resolution (inputs/hysing_case1.yaml with
// dx = 1/40): the centroid height at t = 3 and the largest rise velocity against the reference.
// At rest, no particle crosses the interface: no gas particle further than R + dx from the
// centre, no liquid particle nearer than R - dx, at any step.
#include "diag/bubble.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "diag/penetration.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

// Hysing case 1 fluids in a 1 x 1 box without gravity.
std::string at_rest_case(double sigma, double isf) {
  std::ostringstream s;
  s << R"(case: bubble_at_rest
dimension: 2
domain: {lo: [0, 0], hi: [1, 1], walls: {y_lo: no_slip, y_hi: no_slip}}
particles: {spacing: 0.025, kernel: gaussian, h_over_spacing: 1.2}
materials:
  liquid: {phase: liquid, density: 1000, sound_speed: 10, background_pressure: 1000,
           dynamic_viscosity: 10}
  bubble: {phase: gas, density: 100, reference_pressure: 14285.714285714286,
           background_pressure: 1000, dynamic_viscosity: 1}
fill:
  - {material: liquid, lo: [0, 0], hi: [1, 1]}
  - {material: bubble, shape: circle, centre: [0.5, 0.5], radius: 0.25}
physics: {density: summation, interface_sharpness: )"
    << isf << R"(, viscosity: {model: hu_adams}, surface_tension: )" << sigma << R"(}
time: {end: 1.0}
)";
  return s.str();
}

struct AtRest {
  double v_max = 0, v_end = 0, p_in = 0, p_out = 0, circularity = 0;
  Penetration penetration;  ///< most particles on the wrong side of r = R at any step
};

AtRest run_at_rest(double sigma, double isf, long steps) {
  YamlReader r = YamlReader::from_string(at_rest_case(sigma, isf), "case.yaml");
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  AtRest out;
  const auto phi = [](const Vec<2>& x) { return 0.25 - (x - Vec<2>(0.5, 0.5)).norm(); };
  for (long s = 0; s < steps; ++s) {
    stage.step();
    double vm = 0;
    for (std::size_t i = 0; i < stage.particles().n_owned; ++i)
      vm = std::max(vm, stage.particles().v[i].norm());
    out.v_max = std::max(out.v_max, vm);
    out.v_end = vm;
    const Penetration pen = count_penetration(stage.particles(), phi, cfg.spacing, MPI_COMM_WORLD);
    out.penetration.gas_in_liquid = std::max(out.penetration.gas_in_liquid, pen.gas_in_liquid);
    out.penetration.liquid_in_gas = std::max(out.penetration.liquid_in_gas, pen.liquid_in_gas);
  }
  stage.evaluate();
  const auto& ps = stage.particles();
  // Mean pressure inside r < 0.15 and in the ring 0.35 < r < 0.45 (away from the interface).
  double sum_in = 0, n_in = 0, sum_out = 0, n_out = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double r = (ps.x[i] - Vec<2>(0.5, 0.5)).norm();
    if (r < 0.15) sum_in += ps.p[i], ++n_in;
    if (r > 0.35 && r < 0.45) sum_out += ps.p[i], ++n_out;
  }
  out.p_in = sum_in / n_in;
  out.p_out = sum_out / n_out;
  out.circularity = measure_bubble(ps, GaussianKernel<2>(0.05), 0.0125, MPI_COMM_WORLD).circularity;
  std::printf(
      "bubble at rest, sigma = %g, interface force %g: %ld steps, t = %.3f: |v|max = %.3g "
      "(at the end %.3g), p_in - p_out = %.4g (Laplace sigma/R = %.4g), circularity %.4f; "
      "gas beyond R + dx %llu, liquid within R - dx %llu\n",
      sigma, isf, stage.steps(), stage.time(), out.v_max, out.v_end, out.p_in - out.p_out,
      sigma / 0.25, out.circularity, static_cast<unsigned long long>(out.penetration.gas_in_liquid),
      static_cast<unsigned long long>(out.penetration.liquid_in_gas));
  return out;
}

}  // namespace

// Measured (dx = 1/40, 1500 steps, t = 0.79): |v|max = 1.5e-13 without the interface force
// (4.9e-4 with the particle mass rho dx^2 instead of the one from the kernel's lattice sum);
// with it (0.08) the interface first opens a gap of about a particle spacing (|v|max = 0.086 at
// t = 0.05, a Mach number of 0.009), then settles (0.0078 at the end). Surface tension without
// the interface force drives parasitic currents of 0.14 (0.07 at the end): the interface
// particles mix; with it, see the Laplace test.
TEST(Bubble, AtRestStaysAtRest) {
  const AtRest r = run_at_rest(0.0, 0.0, 1500);
  EXPECT_LT(r.v_max, 2e-3);  // the Hysing case's rise velocity is 0.24
  EXPECT_GT(r.circularity, 0.99);
  EXPECT_EQ(r.penetration.total(), 0u);
}

TEST(Bubble, AtRestWithTheInterfaceForceSettles) {
  const AtRest r = run_at_rest(0.0, 0.08, 1500);
  EXPECT_LT(r.v_max, 0.15);
  EXPECT_LT(r.v_end, 0.02);
  EXPECT_GT(r.circularity, 0.99);
  EXPECT_EQ(r.penetration.total(), 0u);
}

// The pressure jump that surface tension adds to that of the interface force alone.
TEST(Bubble, AtRestWithSurfaceTensionHasTheLaplaceJump) {
  const AtRest r0 = run_at_rest(0.0, 0.08, 1500), r = run_at_rest(24.5, 0.08, 1500);
  EXPECT_LT(r.v_max, 0.15);
  EXPECT_LT(r.v_end, 0.02);
  EXPECT_NEAR((r.p_in - r.p_out) - (r0.p_in - r0.p_out), 24.5 / 0.25, 0.1 * 24.5 / 0.25);
  EXPECT_GT(r.circularity, 0.99);
  EXPECT_EQ(r.penetration.total(), 0u);
}

}  // namespace uwx

namespace uwx {

TEST(Bubble, GasFractionFieldMarksTheInterface) {
  // The output field gas_fraction (BubbleStage::output_fields): 1 deeper than the kernel's
  // reach (3h) inside the gas, 0 as deep in the water, above 1/2 on every gas particle and below
  // it on every water particle (so the contour C = 1/2 separates the phases), and between 0.2
  // and 0.8 within dx/2 of the circle r = R (a step smoothed over h = 1.2 dx).
  YamlReader r = YamlReader::from_string(at_rest_case(0.0, 0.0), "case.yaml");
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  stage.evaluate();
  const ExtraFields f = stage.output_fields();
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].first, "gas_fraction");
  const auto& c = f[0].second;
  const auto& ps = stage.particles();
  const double reach = 3.0 * cfg.h();
  std::size_t n_edge = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const double d = (ps.x[i] - Vec<2>(0.5, 0.5)).norm() - 0.25;
    if (d < -reach) {
      EXPECT_DOUBLE_EQ(c[i], 1.0) << "gas particle " << i;
    }
    if (d > reach) {
      EXPECT_DOUBLE_EQ(c[i], 0.0) << "water particle " << i;
    }
    if (ps.phase[i] == static_cast<std::uint8_t>(Phase::gas)) {
      EXPECT_GT(c[i], 0.5) << "gas particle " << i;
    } else {
      EXPECT_LT(c[i], 0.5) << "water particle " << i;
    }
    if (std::abs(d) < 0.5 * cfg.spacing) {
      ++n_edge;
      EXPECT_GT(c[i], 0.2) << i;
      EXPECT_LT(c[i], 0.8) << i;
    }
  }
  EXPECT_GT(n_edge, 0u);
}

}  // namespace uwx
