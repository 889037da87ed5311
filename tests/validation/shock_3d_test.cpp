// 3D free-field shock of a spherical TNT charge (docs/validation.md "Spherical charge 3D"):
// inputs/shock_3d_sphere.yaml, the thesis's CASE 1 (60.2 g, 0.5 m cube, 30^3 particles, run as the
// octant with mirror symmetry planes: 15^3 = 3375 particles), to 150 us.
// At the gauges on the diagonal at R = 6, 8 and 10 charge radii:
//  - the decay constant theta at 8 R0 against Cole's 92.5 us W^(1/3) (W^(1/3)/R)^-0.22 within
//    35 % (+14 % measured; -29 % to +14 % over the resolution study);
//  - the peak falls off as R^-n between 6 and 10 R0 with 0.9 < n < 1.7 (1.32 measured; a
//    spherical acoustic wave gives 1, Cole 1.13, a cylindrical one 0.5).
// The peak pressure itself is not checked here: at this resolution (one TNT particle per octant,
// support 3h = 3 R0) it is 0.26 of Cole's and converges slowly (docs/validation.md); the same
// charge's peak and impulse are checked against Cole in 1D spherical symmetry, where the shock
// is resolved (validation.shock_1d_spherical_test).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "bubble/empirical.hpp"
#include "diag/shock_signal.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/shock_stage.hpp"

namespace uwx {

TEST(ShockSphere3D, DecayAgainstCole) {
  YamlReader r =
      YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/shock_3d_sphere.yaml");
  r.set_override("time.end=150.0e-6");
  const CaseConfig cfg = read_case(r);
  ShockStage<3, GaussianKernel<3>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  // The charge's lattice mass: the TNT particles of the octant, times 8.
  double w = 0.0;
  const auto& ps = stage.particles();
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (ps.mat[i] == 0) w += 8.0 * ps.m[i];
  MPI_Allreduce(MPI_IN_PLACE, &w, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  // The sphere fill (R0 = 2.07 cm) holds the one site (dx/2, dx/2, dx/2) of the octant.
  EXPECT_NEAR(w, 8.0 * 1630.0 * std::pow(cfg.spacing, 3), 1e-12);
  const double r0 = std::cbrt(3.0 * w / (4.0 * M_PI * 1630.0));
  std::vector<GaugePoint> gauges;
  for (const GaugeConfig& g : cfg.gauges) gauges.push_back({g.name, g.x});
  std::vector<double> t;
  std::vector<std::vector<double>> p(gauges.size());
  while (stage.time() < cfg.t_end) {
    stage.step();
    const GaugeReading g = stage.read_pressure(gauges);
    t.push_back(g.t);
    for (std::size_t k = 0; k < gauges.size(); ++k) p[k].push_back(g.values[k]);
  }
  std::vector<ShockSignal> s;
  std::vector<double> rad;
  for (std::size_t k = 0; k < gauges.size(); ++k) {
    s.push_back(analyse_shock(t, p[k]));
    rad.push_back(std::sqrt(3.0) * gauges[k].x[0]);
    std::printf(
        "%s: R = %.3f m = %.1f R0 (W = %.1f g): Pm %.2f MPa (Cole %.2f), theta %.1f us "
        "(Cole %.1f), arrival %.1f us\n",
        gauges[k].name.c_str(), rad[k], rad[k] / r0, w * 1e3, s[k].peak / 1e6,
        bubble::peak_pressure(bubble::kColeTnt, w, rad[k]) / 1e6, s[k].theta * 1e6,
        bubble::decay_constant(bubble::kColeTnt, w, rad[k]) * 1e6, s[k].t_arrival * 1e6);
  }
  ASSERT_EQ(gauges[1].name, "r8");
  const double theta_ratio = s[1].theta / bubble::decay_constant(bubble::kColeTnt, w, rad[1]);
  EXPECT_NEAR(theta_ratio, 1.0, 0.35) << "theta(8 R0) / Cole";
  const double n = std::log(s[0].peak / s[2].peak) / std::log(rad[2] / rad[0]);  // Pm ~ R^-n
  EXPECT_GT(n, 0.9);
  EXPECT_LT(n, 1.7);
}

}  // namespace uwx
