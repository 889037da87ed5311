// Bubble collapse against Rayleigh-Plesset (docs/validation.md): the thesis's CASE 1 bubble at Rmax
// at rest (inputs/bubble_collapse_rp.yaml, one octant) at a coarse resolution. The reference comes
// from lib/bubble/rayleigh_plesset: Rmax and P_Rmax from the transition state (P0, R0) of the
// thesis (§3.4), then the collapse from Rmax at rest with P_B = P_Rmax (Rmax/R)^(3 kappa). The SPH
// radius R = (3 * 8 V / (4 pi))^(1/3), V the gas volume.
// UWX_BUBBLE_COLLAPSE_SET="key=value;key=value" overrides case keys (e.g. a wrong gas exponent)
// and UWX_BUBBLE_COLLAPSE_CASE names another case file (e.g. the thesis's gas law, eq. 2.45), to
// show the check can fail; the reference stays that of the thesis's state.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "bubble/rayleigh_plesset.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/wendland.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

const std::string kCase = std::string(UWX_SOURCE_DIR) + "/inputs/bubble_collapse_rp.yaml";
const std::string kRefinedCase =
    std::string(UWX_SOURCE_DIR) + "/inputs/bubble_collapse_refined.yaml";

/// The case file: kCase, or UWX_BUBBLE_COLLAPSE_CASE (a variant, e.g. the thesis's gas law).
std::string case_file() {
  const char* c = std::getenv("UWX_BUBBLE_COLLAPSE_CASE");
  return c ? c : kCase;
}

// The thesis's CASE 1 transition state (§3.4) and depth.
bubble::RpParams case1() {
  bubble::RpParams p;
  p.p0 = 80.330e6, p.r0 = 0.0446498, p.depth = 3.5, p.gamma = 1.25;
  return p;
}

// Rayleigh-Plesset from Rmax at rest, Rmax and P_Rmax from the transition state.
bubble::RpParams collapse_reference() {
  const bubble::RpParams t = case1();
  const bubble::RpResult first = bubble::solve_rayleigh_plesset(t);
  bubble::RpParams p = t;
  p.r0 = first.r_max;
  p.p0 = first.p_at_r_max;  // P0 (R0/Rmax)^3.75, thesis eq. 2.43
  return p;
}

CaseConfig read(const std::vector<std::string>& overrides, const std::string& file) {
  YamlReader r = YamlReader::from_file(file);
  for (const std::string& o : overrides) r.set_override(o);
  return read_case(r);
}

double gas_volume(const ParticleSet<3>& ps) {
  double v = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    if (ps.phase[i] == static_cast<std::uint8_t>(Phase::gas)) v += ps.vol[i];
  double sum = 0;
  MPI_Allreduce(&v, &sum, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return sum;
}

struct Collapse {
  double t_min = 0, r_min = 1e30;  ///< first minimum of R
  double v_max = 0;                ///< largest particle speed [m/s]
  double wall = 0;                 ///< wall-clock seconds
  long steps = 0;
  std::uint64_t particles = 0;
  CaseConfig cfg;
};

/// Runs the case (with the overrides and those of UWX_BUBBLE_COLLAPSE_SET) to t_stop and tracks
/// R(t) after every step.
Collapse run_collapse(std::vector<std::string> overrides, double t_stop,
                      const std::string& file = case_file()) {
  if (const char* extra = std::getenv("UWX_BUBBLE_COLLAPSE_SET")) {
    std::stringstream s(extra);
    for (std::string o; std::getline(s, o, ';');)
      if (!o.empty()) overrides.push_back(o);
  }
  Collapse c;
  c.cfg = read(overrides, file);
  BubbleStage<3, WendlandC2Kernel<3>> stage(c.cfg, MPI_COMM_WORLD);
  stage.init_particles();
  bool past_min = false;
  double r_start = 0;  // the SPH radius at t = 0 (the lattice's sphere is not exactly Rmax)
  const double t0 = MPI_Wtime();
  while (stage.time() < t_stop) {
    const double r =
        std::cbrt(3.0 * 8.0 * gas_volume(stage.particles()) / (4.0 * std::numbers::pi));
    if (stage.steps() == 0) r_start = r;
    if (!past_min && r < c.r_min) c.r_min = r, c.t_min = stage.time();
    // Past the minimum once R has fallen by a fifth and grown again by a tenth of that fall.
    if (!past_min && c.r_min < 0.8 * r_start && r > c.r_min + 0.1 * (r_start - c.r_min))
      past_min = true;
    double v = 0;
    for (std::size_t i = 0; i < stage.particles().n_owned; ++i)
      v = std::max(v, stage.particles().v[i].norm());
    c.v_max = std::max(c.v_max, v);
    stage.step();
  }
  c.wall = MPI_Wtime() - t0;
  c.steps = stage.steps();
  c.particles = stage.global_count();
  return c;
}

/// The uniform CI-sized run (dx = 0.18 m), to 1.35 times the later of the two references'
/// minima, run once for the tests that compare with it.
const Collapse& uniform_collapse() {
  static const Collapse c = [] {
    bubble::RpParams km = collapse_reference();
    km.keller_miksis = true;
    km.c = 1500.0;
    const double t_min = std::max(bubble::solve_rayleigh_plesset(collapse_reference()).t_min,
                                  bubble::solve_rayleigh_plesset(km).t_min);
    return run_collapse({"particles.spacing=0.18"}, 1.35 * t_min);
  }();
  return c;
}

}  // namespace

// The case file holds the state the reference starts from.
TEST(BubbleCollapse, CaseFileHoldsTheRayleighPlessetState) {
  const bubble::RpParams rp = collapse_reference();
  const CaseConfig cfg = read({}, kCase);
  const MaterialConfig& water = cfg.materials[0];
  const MaterialConfig& gas = cfg.materials[1];
  ASSERT_EQ(gas.eos, EosType::polytropic);
  EXPECT_NEAR(cfg.fill.back().radius, rp.r0, 1e-6);
  EXPECT_NEAR(gas.polytropic.p_ref, rp.p0, 0.1);
  EXPECT_DOUBLE_EQ(gas.polytropic.kappa, rp.gamma);
  EXPECT_NEAR(water.background_pressure, rp.p_ref(), 1e-6);
  EXPECT_DOUBLE_EQ(cfg.momentum_reference_pressure, 0.0);  // see the case file
  EXPECT_TRUE(cfg.fill.back().rayleigh_pressure);
}

// Measured (dx = 0.18 m, 5,832 particles, 1,646 steps, 42 s): t_min = 0.04678 s against RP
// 0.04632 s (+0.97 %), |v|max = 149.8 m/s. Wrong states fail: P_ref = P_atm (both water
// backgrounds 101325) +21.9 %; gas exponent 3: -12.9 % (docs/validation.md, "Bubble collapse").
TEST(BubbleCollapse, FirstMinimumTimeFollowsRayleighPlesset) {
  const bubble::RpParams rp = collapse_reference();
  const bubble::RpResult ref = bubble::solve_rayleigh_plesset(rp);
  const Collapse& c = uniform_collapse();
  const double err = (c.t_min - ref.t_min) / ref.t_min;
  std::printf(
      "bubble collapse, dx = %g m, %llu particles: %ld steps in %.1f s; t_min = %.5f s (RP "
      "%.5f s, error %+.2f %%), R_min = %.4f m (RP %.4f m), |v|max = %.1f m/s (c0 = %g m/s)\n",
      c.cfg.spacing, static_cast<unsigned long long>(c.particles), c.steps, c.wall, c.t_min,
      ref.t_min, 100 * err, c.r_min, ref.r_min, c.v_max, c.cfg.materials[0].sound_speed);
  EXPECT_LT(std::abs(err), 0.10);
  EXPECT_LT(c.t_min, 0.98 * 1.35 * ref.t_min);     // a minimum, not the end of the run
  EXPECT_NEAR(c.t_min, 0.04678, 0.002 * 0.04678);  // regression: the measured t_min, 0.2 %
}

// The refined collapse (inputs/bubble_collapse_refined.yaml at CI size: dx = 0.18 m, level 1,
// 0.09 m, within 0.9 m of the centre) against Keller-Miksis (c = 1500 m/s, the water's) and
// against the uniform lattice of its level 0. Measured: refined 6,315 -> 6,301 particles, 3,257
// steps, t_min = 0.04669 s (KM 0.04664 s, +0.11 %), R_min = 0.1814 m; uniform 5,832 particles,
// t_min = 0.04678 s, R_min = 0.2072 m: the refined bubble collapses 12 % deeper, with 14 % of
// the particles of the uniform lattice at 0.09 m (46,656). The full run (level 3, 0.015 m) is in
// docs/validation.md "Refined collapse".
TEST(BubbleCollapse, RefinedCollapseGoesDeeperThanItsCoarseLattice) {
  bubble::RpParams km = collapse_reference();
  km.keller_miksis = true;
  km.c = 1500.0;
  const bubble::RpResult ref = bubble::solve_rayleigh_plesset(km);
  const double t_stop = 1.35 * ref.t_min;
  const Collapse refined = run_collapse({"particles.spacing=0.18", "refinement.regions[0].level=1",
                                         "refinement.regions[0].radius=0.9"},
                                        t_stop, kRefinedCase);
  const Collapse& uniform = uniform_collapse();
  const double err = (refined.t_min - ref.t_min) / ref.t_min;
  std::printf(
      "refined collapse: %llu particles, %ld steps in %.1f s; t_min = %.5f s (KM %.5f s, error "
      "%+.2f %%), R_min = %.4f m (KM %.4f m); uniform: %llu particles, t_min = %.5f s, R_min = "
      "%.4f m\n",
      static_cast<unsigned long long>(refined.particles), refined.steps, refined.wall,
      refined.t_min, ref.t_min, 100 * err, refined.r_min, ref.r_min,
      static_cast<unsigned long long>(uniform.particles), uniform.t_min, uniform.r_min);
  EXPECT_LT(std::abs(err), 0.02);                        // the bound on t_min
  EXPECT_LT(refined.t_min, 0.98 * t_stop);               // a minimum, not the end of the run
  EXPECT_LT(refined.r_min, 0.92 * uniform.r_min);        // deeper than its coarse lattice
  EXPECT_LT(refined.particles, 46656 / 5);               // 1/5 of the uniform fine lattice
  EXPECT_NEAR(refined.t_min, 0.04669, 0.002 * 0.04669);  // regression: 0.2 %
  EXPECT_NEAR(refined.r_min, 0.1814, 0.02 * 0.1814);     // regression: 2 %
}

}  // namespace uwx
