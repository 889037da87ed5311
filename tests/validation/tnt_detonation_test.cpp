// 1D detonation of TNT (docs/validation.md "TNT slab 1D" and "TNT-water tube 1D"):
//  - the pressure front of the programmed burn in inputs/tnt_slab_1d.yaml travels at D = 6930
//    m/s (a line fitted to the peak position over the middle of the slab, within 2%) and carries
//    the Chapman-Jouguet pressure 21.0 GPa (peak within 10%);
//  - in inputs/tnt_water_1d.yaml the water at the interface, just after the wave arrives, takes
//    the impedance-matching pressure 14.6 GPa of a planar CJ wave (within 15%);
//  - kinetic + internal + unreleased chemical energy is conserved (energy.csv's total).
// Run at 2000 particles in the slab (dx = 50 um) so that it takes seconds; the resolution
// study is in docs/validation.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "diag/pressure_peak.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/shock_stage.hpp"

namespace uwx {

namespace {

constexpr double kPcj = 21.0e9, kD = 6930.0, kInterface = 14.6e9;

CaseConfig load(const std::string& input, const std::vector<std::string>& sets) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/" + input);
  for (const auto& s : sets) r.set_override(s);
  return read_case(r);
}

struct Samples {
  std::vector<double> t, x, p;  ///< pressure peak position and value
  double max_drift = 0.0;       ///< max |total - total(0)| / chemical energy of the charge
  double released = 0.0;        ///< chemical energy released at the end / in the charge
};

/// Step the case to its end; every `every` seconds sample the pressure peak over material
/// `mat` (-1: all) and the energy budget.
Samples run(const CaseConfig& cfg, double every, int mat) {
  ShockStage<1, GaussianKernel<1>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  Samples s;
  double next = 0.0;
  while (stage.time() < cfg.t_end * (1 - 1e-12)) {
    stage.step();
    if (stage.time() < next) continue;
    next += every;
    const PressurePeak<1> pk = measure_pressure_peak(stage.particles(), MPI_COMM_WORLD, mat);
    s.t.push_back(stage.time());
    s.x.push_back(pk.x[0]);
    s.p.push_back(pk.p);
    const EnergyBudget e = stage.energy();
    s.max_drift = std::max(s.max_drift, std::abs(e.total() - e.chemical_total) / e.chemical_total);
    s.released = e.chemical_released / e.chemical_total;
  }
  return s;
}

/// Least-squares slope of x(t) over the samples with lo <= x <= hi; also the mean and max of p
/// there.
struct Fit {
  double speed = 0, p_mean = 0, p_max = 0;
  int n = 0;
};
Fit fit_front(const Samples& s, double lo, double hi) {
  double st = 0, sx = 0, stt = 0, stx = 0;
  Fit f;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    if (s.x[k] < lo || s.x[k] > hi) continue;
    st += s.t[k];
    sx += s.x[k];
    stt += s.t[k] * s.t[k];
    stx += s.t[k] * s.x[k];
    f.p_mean += s.p[k];
    f.p_max = std::max(f.p_max, s.p[k]);
    ++f.n;
  }
  f.speed = (f.n * stx - st * sx) / (f.n * stt - st * st);
  f.p_mean /= f.n;
  return f;
}

}  // namespace

TEST(TntSlab1D, FrontSpeedAndChapmanJouguetPressure) {
  const CaseConfig cfg = load("tnt_slab_1d.yaml", {"particles.spacing=5e-5"});
  const Samples s = run(cfg, 0.1e-6, -1);
  // The middle of the slab: from 20% to 80% of its length.
  const Fit f = fit_front(s, 0.02, 0.08);
  std::printf(
      "TNT slab 1D (dx = %g m): front speed %.1f m/s (%.2f%% from D), peak pressure "
      "mean %.3f GPa (%.2f%% from CJ), max %.3f GPa, %d samples; energy drift %.2e\n",
      cfg.spacing, f.speed, 100 * (f.speed / kD - 1), f.p_mean / 1e9, 100 * (f.p_mean / kPcj - 1),
      f.p_max / 1e9, f.n, s.max_drift);
  ASSERT_GE(f.n, 20);
  EXPECT_NEAR(f.speed, kD, 0.02 * kD);
  EXPECT_NEAR(f.p_mean, kPcj, 0.10 * kPcj);
  EXPECT_NEAR(f.p_max, kPcj, 0.10 * kPcj);
  // Measured 1.5e-5 (4000 particles) to 4e-5 (1000); the bound leaves a factor 10+.
  EXPECT_LT(s.max_drift, 5e-4);
  EXPECT_GT(s.released, 0.80);  // the front has passed 83% of the slab at t = 12 us
}

TEST(TntWater1D, InterfacePressure) {
  const CaseConfig cfg = load("tnt_water_1d.yaml", {"particles.spacing=5e-5", "time.end=16e-6"});
  const Samples s = run(cfg, 0.05e-6, 1);  // the water's pressure peak
  // Just after the wave hits the water (x = 0.1 m at t_hit = 0.1/D = 14.43 us): the mean of the
  // water's peak pressure over 0.1 to 1.0 us after t_hit, while the transmitted shock is within
  // 7 mm of the interface. (The single largest sample, at first contact, is a start-up transient
  // 19% above 14.6 GPa at this resolution; docs/validation.md.)
  const double t_hit = 0.1 / kD;
  double p_int = 0, p_first = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.t.size(); ++k) {
    if (s.t[k] > t_hit && s.t[k] < t_hit + 1.0e-6) p_first = std::max(p_first, s.p[k]);
    if (s.t[k] <= t_hit + 0.1e-6 || s.t[k] > t_hit + 1.0e-6) continue;
    p_int += s.p[k];
    ++n;
  }
  ASSERT_GE(n, 10);
  p_int /= n;
  std::printf(
      "TNT-water tube 1D (dx = %g m): interface pressure %.3f GPa (%.2f%% from %.1f GPa; %d "
      "samples; largest sample %.3f GPa); energy drift %.2e\n",
      cfg.spacing, p_int / 1e9, 100 * (p_int / kInterface - 1), kInterface / 1e9, n, p_first / 1e9,
      s.max_drift);
  EXPECT_NEAR(p_int, kInterface, 0.15 * kInterface);
  EXPECT_LT(s.max_drift, 5e-4);
}

TEST(TntSlab1D, InstantaneousDetonationConservesEnergy) {
  // Constant-volume detonation: every particle becomes products at t = 0 with p = p_JWL(rho0,
  // e0) = 8.38 GPa; the walls hold it, so the slab stays at rest and the energy in place.
  const CaseConfig cfg =
      load("tnt_slab_1d.yaml",
           {"particles.spacing=1e-4", "detonation.mode=instantaneous", "time.end=2e-6"});
  ShockStage<1, GaussianKernel<1>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  const EnergyBudget e0 = stage.energy();
  EXPECT_DOUBLE_EQ(e0.chemical_released, e0.chemical_total);
  while (stage.time() < cfg.t_end) stage.step();
  const EnergyBudget e1 = stage.energy();
  const PressurePeak<1> pk = measure_pressure_peak(stage.particles(), MPI_COMM_WORLD);
  EXPECT_NEAR(pk.p, JwlEos{}.pressure(1630.0, 4.29e6), 0.01 * 8.38e9);
  EXPECT_LT(std::abs(e1.total() - e0.total()) / e0.total(), 1e-6);
}

}  // namespace uwx
