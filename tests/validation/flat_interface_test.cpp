// Flat interface under gravity (docs/validation.md "Flat interface under gravity and gas
// penetration"): inputs/flat_interface_2d.yaml, water below gas (density ratio 1000) in a closed
// tank, hydrostatic at rest, run for four acoustic crossings of the water (t = 0.02 s). (1) The
// interface stays flat and in place and the fluids at rest; (2) no gas particle is found more than
// dx below the interface, no water particle more than dx above it, at any step.
// The lattice start is symmetric in x: every column is the same and stays so to round-off, which
// would hide a broken interface (a gas with the wrong background pressure keeps the columns equal
// to 1e-9 dx for 0.02 s). A deterministic displacement of 1e-3 dx breaks that symmetry; the
// masses are then reset (m = rho_hydrostatic V) so that the start is still hydrostatic.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "diag/interface_height.hpp"
#include "diag/penetration.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "kernel/gaussian.hpp"
#include "stage/bubble_stage.hpp"

namespace uwx {

namespace {

constexpr double kY0 = 0.05;      // the interface height of the case file [m]
constexpr double kSeed = 1e-3;    // displacement of the start, in units of dx
constexpr double kSettle = 5e-3;  // one acoustic crossing of the water, H_w / c0 [s]

// splitmix64: a deterministic value in [-1, 1) per key, the same on any rank count.
double unit_noise(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
}

struct FlatResult {
  double dx = 0, t = 0, seconds = 0;
  double v_water = 0;        // largest water speed over the run [m/s]
  double v_gas = 0;          // largest gas speed over the run [m/s]
  double v_gas_settled = 0;  // largest gas speed after the first water crossing [m/s]
  double spread = 0;         // largest max - min of the column heights [m]
  double rms = 0;            // largest rms of the column heights about their mean [m]
  double mean_shift = 0;     // largest |mean column height - y0| [m]
  int missing = 0;           // most columns without one of the phases
  Penetration penetration;   // most particles on the wrong side, at any step
  long steps = 0;
};

FlatResult run_flat() {
  YamlReader r =
      YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/flat_interface_2d.yaml");
  const CaseConfig cfg = read_case(r);
  BubbleStage<2, GaussianKernel<2>> stage(cfg, MPI_COMM_WORLD);
  stage.init_particles();
  auto& ps = stage.particles();
  FlatResult out;
  out.dx = cfg.spacing;
  const double wall0 = MPI_Wtime();
  {
    const std::vector<double> rho(ps.rho.begin(), ps.rho.begin() + ps.n_owned);
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      for (int d = 0; d < 2; ++d) ps.x[i][d] += kSeed * out.dx * unit_noise(2 * ps.id[i] + d);
    stage.evaluate();  // V_i = 1/sum_j W_ij at the displaced positions (thesis eq. 2.22)
    for (std::size_t i = 0; i < ps.n_owned; ++i) ps.m[i] = rho[i] * ps.vol[i];  // eq. 2.23
  }
  const Vec<2> lo(cfg.lo[0], cfg.lo[1]), hi(cfg.hi[0], cfg.hi[1]);
  const int columns = static_cast<int>(std::lround((hi[0] - lo[0]) / out.dx));
  const auto phi = [](const Vec<2>& x) { return x[1] - kY0; };  // > 0 on the gas side
  while (stage.time() < cfg.t_end) {
    stage.step();
    double v[2] = {0, 0}, global[2];  // water, gas
    for (std::size_t i = 0; i < ps.n_owned; ++i) {
      const int k = ps.phase[i] == static_cast<std::uint8_t>(Phase::gas) ? 1 : 0;
      v[k] = std::max(v[k], ps.v[i].norm());
    }
    MPI_Allreduce(v, global, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    out.v_water = std::max(out.v_water, global[0]);
    out.v_gas = std::max(out.v_gas, global[1]);
    if (stage.time() > kSettle) out.v_gas_settled = std::max(out.v_gas_settled, global[1]);
    const InterfaceProfile prof = interface_height(ps, lo, hi, columns, MPI_COMM_WORLD);
    out.missing = std::max(out.missing, prof.missing);
    if (prof.missing < columns) {
      out.spread = std::max(out.spread, prof.spread());
      out.rms = std::max(out.rms, prof.rms);
      out.mean_shift = std::max(out.mean_shift, std::abs(prof.mean - kY0));
    }
    const Penetration pen = count_penetration(ps, phi, out.dx, MPI_COMM_WORLD);
    out.penetration.gas_in_liquid = std::max(out.penetration.gas_in_liquid, pen.gas_in_liquid);
    out.penetration.liquid_in_gas = std::max(out.penetration.liquid_in_gas, pen.liquid_in_gas);
  }
  out.t = stage.time();
  out.steps = stage.steps();
  out.seconds = MPI_Wtime() - wall0;
  std::printf(
      "flat interface: %ld steps to t = %.4f s (%.1f s wall): |v|max water %.3g m/s "
      "(%.3g sqrt(g H_w)), gas %.3g m/s (after t = %.3g s: %.3g m/s); interface spread %.3g dx, "
      "rms %.3g dx, |mean - y0| %.3g dx, columns missing a phase %d; gas below y0 - dx %llu, "
      "water above y0 + dx %llu\n",
      out.steps, out.t, out.seconds, out.v_water, out.v_water / std::sqrt(9.81 * kY0), out.v_gas,
      kSettle, out.v_gas_settled, out.spread / out.dx, out.rms / out.dx, out.mean_shift / out.dx,
      out.missing, static_cast<unsigned long long>(out.penetration.gas_in_liquid),
      static_cast<unsigned long long>(out.penetration.liquid_in_gas));
  return out;
}

// Both tests read the one run.
const FlatResult& flat_run() {
  static const FlatResult r = run_flat();
  return r;
}

}  // namespace

// Measured (dx = 2.5 mm, 3,774 steps): spread 0.0030 dx (the seed's 0.0016 dx at t = 0),
// |mean - y0| 0.0042 dx; |v|max water 0.023 m/s (3 % of sqrt(g H_w); the interface force widens
// the gap between the rows by 3 % of dx), gas 0.54 m/s in the first steps (the same kick on the
// light gas row: Mach 0.004), 0.042 m/s after the first crossing. With the gas's background
// pressure 0 (water 1000 Pa): spread 0.98 dx, mean shift 0.35 dx, water 0.17 m/s, gas 3.4 m/s
// (1.2 after the first crossing). Without the interface force it passes (docs/validation.md).
TEST(FlatInterface, StaysFlatAndAtRest) {
  const FlatResult& r = flat_run();
  EXPECT_EQ(r.missing, 0);
  EXPECT_LT(r.spread, 0.05 * r.dx);      // flat to a twentieth of the spacing
  EXPECT_LT(r.mean_shift, 0.05 * r.dx);  // and in place
  EXPECT_LT(r.v_water, 0.05);            // 7 % of sqrt(g H_w) = 0.70 m/s
  EXPECT_LT(r.v_gas_settled, 0.1);
  EXPECT_LT(r.v_gas, 1.0);  // Mach 0.007 of the gas
}

// Measured: 0 and 0 at every step. With the gas's background pressure -9000 Pa (the gas in
// tension against the water's 1000 Pa): 2 gas particles in the water, 33 water particles in the
// gas by t = 0.02 s.
TEST(FlatInterface, GasDoesNotPenetrateTheWater) {
  const FlatResult& r = flat_run();
  EXPECT_EQ(r.penetration.gas_in_liquid, 0u);
  EXPECT_EQ(r.penetration.liquid_in_gas, 0u);
}

}  // namespace uwx
