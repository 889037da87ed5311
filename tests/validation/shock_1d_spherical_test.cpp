// Spherical 60.2 g TNT charge in free-field water as a 1D spherical run (domain.geometry:
// spherical; docs/validation.md "Spherical charge, 1D spherical").
//  - Peak pressure at 8, 10 and 12 charge radii against Cole's law Pm = 52.16 MPa
//    (W^(1/3)/R)^1.13 for the lattice mass W of the charge, within 12 %: the resolution study
//    (docs/validation.md) gives +1.7, -3.6, -7.6 % at this dx = 0.5 mm and +9.8, +4.9, +1.5 % at
//    0.125 mm, and Cole's fit itself is quoted to a few per cent; a shock wrong by a factor
//    of two fails. The decay constant theta at 10 R0 within 25 % of Cole's
//    92.5 us W^(1/3) (W^(1/3)/R)^-0.22: -21 % here and -20 % at every dx of the study (a
//    systematic difference of the peak-to-Pm/e time, documented, not a resolution error); the
//    impulse to 5 theta within 6 % of Cole's 5.76 kPa s W^(1/3) (W^(1/3)/R)^0.89 (-2.8 % here,
//    -1.4 % at 0.125 mm).
//  - Energy: the shells' kinetic + internal + unreleased chemical energy is conserved to 1e-3 of
//    the charge's chemical energy (the conservative curved form of shock_stage_impl.hpp).
//  - The transition criterion of the thesis (§2.6, the K1 law to 0.5 %) fires on CASE 1 once the
//    charge has burnt, with P0 on the K1 law by construction and P at Rmax from (2.43).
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
#include "stage/transition_watch.hpp"

namespace uwx {

namespace {

CaseConfig spherical_case(const std::string& file, const std::vector<std::string>& overrides) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/" + file);
  for (const std::string& o : overrides) r.set_override(o);
  return read_case(r);
}

/// The charge's mass: the TNT shells 4 pi r^2 m (m = rho0 dx, the line mass).
double charge_mass(const ParticleSet<1>& ps) {
  double w = 0.0;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (ps.mat[i] == 0) w += ps.m[i] * shell_measure(Geometry::spherical, ps.x[i][0]);
  MPI_Allreduce(MPI_IN_PLACE, &w, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return w;
}

}  // namespace

TEST(ShockSphere1D, PeakPressureDecayAndEnergyAgainstCole) {
  const CaseConfig cfg =
      spherical_case("shock_1d_spherical.yaml", {"particles.spacing=5.0e-4", "time.end=270.0e-6"});
  ShockStage<1, GaussianKernel<1>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  const double w = charge_mass(stage.particles());
  EXPECT_NEAR(w, 0.0602, 0.03 * 0.0602);  // the lattice charge (58.8 g at this dx)
  const double r0 = std::cbrt(3.0 * w / (4.0 * M_PI * 1630.0));
  std::vector<GaugePoint> gauges;
  for (const GaugeConfig& g : cfg.gauges) gauges.push_back({g.name, g.x});
  std::vector<double> t;
  std::vector<std::vector<double>> p(gauges.size());
  const EnergyBudget e0 = stage.energy();
  double drift = 0.0;
  while (stage.time() < cfg.t_end) {
    stage.step();
    const GaugeReading g = stage.read_pressure(gauges);
    t.push_back(g.t);
    for (std::size_t k = 0; k < gauges.size(); ++k) p[k].push_back(g.values[k]);
    drift = std::max(drift, std::abs(stage.energy().total() - e0.total()) / e0.chemical_total);
  }
  std::printf("W = %.2f g, R0 = %.4f m, max energy drift %.2e\n", w * 1e3, r0, drift);
  EXPECT_LT(drift, 1e-3);
  for (std::size_t k = 1; k <= 3; ++k) {  // r8, r10, r12
    const ShockSignal s = analyse_shock(t, p[k]);
    const double r = gauges[k].x[0];
    const double cole = bubble::peak_pressure(bubble::kColeTnt, w, r);
    const double theta = bubble::decay_constant(bubble::kColeTnt, w, r);
    std::printf("%s: R = %.1f R0: Pm %.1f MPa (Cole %.1f, %+.1f %%), theta %.1f us (Cole %.1f)\n",
                gauges[k].name.c_str(), r / r0, s.peak / 1e6, cole / 1e6, 100 * (s.peak / cole - 1),
                s.theta * 1e6, theta * 1e6);
    EXPECT_NEAR(s.peak / cole, 1.0, 0.12) << gauges[k].name;
    // Regression bounds at the measured peaks (8, 10, 12 R0: 139.5, 102.8, 80.2 MPa): 0.5 %.
    const double measured[3] = {139.5e6, 102.8e6, 80.2e6};
    EXPECT_NEAR(s.peak, measured[k - 1], 0.005 * measured[k - 1]) << gauges[k].name;
    if (gauges[k].name == "r10") {
      EXPECT_NEAR(s.theta / theta, 1.0, 0.25) << "theta(10 R0)";
      const double imp = positive_impulse(t, p[k], s.t_arrival - 20e-6, s.t_arrival + 5 * theta);
      const double cole_imp = bubble::shock_impulse(w, r);
      std::printf("  impulse to 5 theta: %.0f Pa s (Cole %.0f, %+.1f %%)\n", imp, cole_imp,
                  100 * (imp / cole_imp - 1));
      EXPECT_NEAR(imp / cole_imp, 1.0, 0.06) << "impulse(10 R0)";
      EXPECT_NEAR(imp, 3825.0, 0.005 * 3825.0) << "impulse(10 R0), measured";
    }
  }
}

TEST(ShockSphere1D, TransitionCriterionFiresOnCase1) {
  const CaseConfig cfg =
      spherical_case("transition_case1_spherical.yaml", {"particles.spacing=1.0e-3"});
  ShockStage<1, GaussianKernel<1>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  TransitionWatch<1> watch(cfg, stage.particles(), MPI_COMM_WORLD);
  EXPECT_NEAR(watch.charge_mass(), charge_mass(stage.particles()), 1e-15);
  bool fired = false;
  while (!fired && stage.time() < 1e-3) {
    stage.step();
    fired = watch.check(stage.time(), stage.particles());
  }
  ASSERT_TRUE(fired) << "no transition by 1 ms";
  const bubble::BubbleSizing& s = *watch.sizing();
  std::printf(
      "t* = %.2f us, P0 = %.1f MPa, R0 = %.2f cm, Rmax Rayleigh-Plesset %.4f m (%+.1f %%), "
      "Keller-Miksis %.4f m (%+.1f %%), empirical %.4f m\n",
      s.state.t * 1e6, s.state.p0 / 1e6, s.r0 * 1e2, s.r_max_rp,
      100 * (s.r_max_rp / s.r_max_empirical - 1), s.r_max_km,
      100 * (s.r_max_km / s.r_max_empirical - 1), s.r_max_empirical);
  // The bubble sized from the transition state agrees with the empirical Rmax within 3 %, as the
  // hand-over needs -- with Keller-Miksis, the default (-1.2 % at this dx; docs/validation.md). The
  // thesis's incompressible (2.44) gives +9.4 % here and is not held to it.
  EXPECT_EQ(s.choice, bubble::RmaxChoice::keller_miksis);
  EXPECT_NEAR(s.r_max_km / s.r_max_empirical, 1.0, 0.03);
  // On the K1 law by construction (thesis §2.6), and P at Rmax from (2.43).
  const double law = bubble::k1_law_pressure(watch.charge_mass(), s.state.volume);
  EXPECT_LT(std::abs(s.state.p0 / law - 1.0), cfg.transition.tolerance);
  EXPECT_NEAR(s.p_at_r_max, s.state.p0 * std::pow(s.r0 / s.r_max_used, 3.75), 1e-9 * s.p_at_r_max);
  // The products' volume is the burnt charge expanded (R0 > charge radius).
  EXPECT_GT(s.r0, 1.2 * std::cbrt(3.0 * watch.charge_mass() / (4.0 * M_PI * 1630.0)));
}

}  // namespace uwx
