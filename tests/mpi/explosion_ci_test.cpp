// The whole explosion, CI-sized (inputs/tnt55g_ci.yaml; registered on 2 ranks): the charge's 1D
// spherical shock stage runs until the transition fires, the bubble stage starts from the sized
// bubble — the gas at the absolute P(Rmax) that transition.json announces, the liquid in the
// Rayleigh field of the hydrostatic water (both checked at t = 0) — and the first bubble
// minimum (time from the detonation: t* + the time from R0 to Rmax + the bubble stage's time to
// its volume minimum) is compared with the empirical first period T = 2.11 W^(1/3) / (D +
// 10)^(5/6) (Willis; thesis eq. 2.2) for open water: measured -7.5 % (Keller-Miksis from the
// same transition state, the model the sizing uses, gives -3.9 %; 3 particles across the radius
// and the constant-pressure layer 5 Rmax away shorten the collapse; docs/validation.md "Bubble
// pulsation"). The same pipeline at an acoustic Courant number of 0.4 (the explosion inputs'
// setting) gives the same minimum.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../unit/mpi_temp_dir.hpp"
#include "bubble/empirical.hpp"
#include "bubble/rayleigh_plesset.hpp"
#include "eos/jwl.hpp"
#include "io/case_config.hpp"
#include "io/csv.hpp"
#include "io/yaml_reader.hpp"
#include "stage/simulation.hpp"

namespace uwx {

namespace {

/// Columns t and volume of bubble.csv.
void read_volume(const std::string& path, std::vector<double>& t, std::vector<double>& v) {
  for (const auto& [time, volume] : read_csv_columns(path, 0, 1, MPI_COMM_WORLD)) {
    t.push_back(time);
    v.push_back(volume);
  }
}

/// Column `col` of the first data row of a CSV file written by CsvWriter.
double first_row_value(const std::string& path, int col) {
  return read_csv_columns(path, col, col, MPI_COMM_WORLD).at(0).first;
}

/// One whole dataset of an output file (serial read; every rank reads the same).
template <class T>
std::vector<T> read_h5(const std::string& file, const char* name, hid_t type, std::size_t per) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t sp = H5Dget_space(d);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  std::vector<T> out(dims[0] * per);
  H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

/// Index of the smallest volume.
std::size_t index_of_minimum(const std::vector<double>& v) {
  std::size_t k_min = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k] < v[k_min]) k_min = k;
  return k_min;
}

/// inputs/tnt55g_ci.yaml with the given --set overrides, run into dir/out; its bubble.csv.
RunSummary run_ci(const testing::TempDir& dir, const std::vector<std::string>& sets,
                  std::vector<double>& t, std::vector<double>& v) {
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/tnt55g_ci.yaml");
  for (const std::string& a : sets) r.set_override(a);
  const CaseConfig cfg = read_case(r);
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  opt.progress = false;
  const RunSummary s = run_case(cfg, opt, MPI_COMM_WORLD);
  read_volume((dir / "out/bubble.csv").string(), t, v);
  return s;
}

/// transition_profile.csv, the shock stage's state at t* (diag/transition_profile.hpp): the
/// particles in order of radius (sorted: two water particles next to the products have
/// crossed by t*), the products inside the water, their shell masses the charge's
/// W (each shell's m r^2 is kept constant), and the energies at t* the chemical energy released
/// (the shock stage's energy drift) — what a bubble stage started at t* would map.
void check_transition_profile(const std::string& path, const bubble::BubbleSizing& b) {
  const auto r_phase = read_csv_columns(path, 0, 1, MPI_COMM_WORLD);
  const auto mass_e = read_csv_columns(path, 2, 5, MPI_COMM_WORLD);
  const auto p_v = read_csv_columns(path, 4, 6, MPI_COMM_WORLD);
  ASSERT_GT(r_phase.size(), 100u);
  ASSERT_EQ(mass_e.size(), r_phase.size());
  double products = 0, energy = 0, r_products = 0;
  bool ordered = true, products_inside = true, water_seen = false;
  for (std::size_t k = 0; k < r_phase.size(); ++k) {
    const auto [r, phase] = r_phase[k];
    const auto [m, e] = mass_e[k];
    const double v = p_v[k].second;
    if (k > 0) ordered = ordered && r >= r_phase[k - 1].first;
    const bool gas = phase == 1.0;
    products_inside = products_inside && !(gas && water_seen);
    water_seen = water_seen || !gas;
    if (gas) {
      products += m;
      r_products = r;
    }
    energy += m * (e + 0.5 * v * v);
  }
  EXPECT_TRUE(ordered) << "the rows are not sorted by radius";
  EXPECT_TRUE(products_inside) << "water inside the products";
  EXPECT_NEAR(products / b.state.w, 1.0, 1e-9);
  // The outermost products particle lies within a spacing of R0 = (3V/4 pi)^(1/3).
  EXPECT_NEAR(r_products / b.r0, 1.0, 0.05);
  const double chemical = b.state.w * JwlEos{}.e0;  // the charge is the JWL defaults' TNT
  if (testing::comm_rank() == 0)
    std::printf(
        "transition_profile.csv: %zu rows, products %.6g kg (W %.6g), outermost at %.4f m "
        "(R0 %.4f), energy %.6g J (%.6f of W e0)\n",
        r_phase.size(), products, b.state.w, r_products, b.r0, energy, energy / chemical);
  // Physics: the shock stage conserves the charge's energy (2e-4 at dx = 1 mm, docs/theory.md
  // "1D cylinder and sphere"), so the profile holds what the detonation released, within 1e-3;
  // regression: measured -1.61e-4 at this resolution.
  EXPECT_NEAR(energy / chemical, 1.0, 1e-3);
  EXPECT_NEAR(energy / chemical - 1.0, -1.61e-4, 1.6e-4);
}

}  // namespace

TEST(ExplosionCi, TransitionFiresAndTheFirstMinimumComesNearTheEmpiricalPeriod) {
  testing::TempDir dir({"out"});
  std::vector<double> t, v;
  const RunSummary s = run_ci(dir, {}, t, v);
  ASSERT_TRUE(s.transition.has_value()) << "the transition did not fire";
  const bubble::BubbleSizing& b = *s.transition;
  EXPECT_NEAR(b.state.w, 0.055, 0.01 * 0.055);  // the shock stage's lattice charge
  EXPECT_TRUE(std::filesystem::exists(dir / "out/transition.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/tnt55g_ci_shock.xmf"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/tnt55g_ci.xmf"));
  check_transition_profile((dir / "out/transition_profile.csv").string(), b);
  ASSERT_GT(t.size(), 10u);
  // bubble.csv describes the whole bubble (output.bubble_symmetry: the quarter and its three
  // mirror images): its first volume is the sphere of Rmax, to the lattice's resolution
  // (3 particles across the radius), not a quarter of it.
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(b.r_max_used, 3);
  EXPECT_NEAR(v[0] / sphere, 1.0, 0.25);
  // The bubble stage starts at the state the sizing announces: the gas at the absolute P(Rmax)
  // of transition.json, not P(Rmax) plus the head of its depth (which would be 40.9 kPa),
  // measured -0.025 %; ...
  const double p_gas = first_row_value((dir / "out/bubble.csv").string(), 10);
  if (testing::comm_rank() == 0)
    std::printf("t = 0, gas: volume-weighted mean pressure %.2f Pa, P_Rmax %.2f Pa (%+.3f %%)\n",
                p_gas, b.p_at_r_max, 100 * (p_gas / b.p_at_r_max - 1));
  EXPECT_NEAR(p_gas / b.p_at_r_max, 1.0, 0.005);
  // The cavitation cut-off is on by default in an explosion case: none at t = 0 (the water
  // starts above the vapour pressure), and bubble.csv counts the water it holds later.
  const auto cavitating =
      read_csv_columns((dir / "out/bubble.csv").string(), 0, 11, MPI_COMM_WORLD);
  double most = 0;
  for (const auto& [time, n] : cavitating) most = std::max(most, n);
  EXPECT_EQ(cavitating.at(0).second, 0.0);
  EXPECT_GT(most, 0.0);
  // ... and the liquid in the Rayleigh field of the bubble at rest in hydrostatic water,
  // p = p_inf(y) + (P(Rmax) - p_inf(y_c)) R/r + (rho_gas - rho_w) g.(x - x_c) (R/r)^3
  // (docs/input.md "fill": the dipole keeps the pressure continuous at the interface),
  // p_inf(y) = P_atm + rho_w g (y_s - y), at t = 0: within 2 % at 1.5 R and 3 R.
  const std::string h5 = (dir / "out/tnt55g_ci_000000.h5").string();
  const std::vector<double> x = read_h5<double>(h5, "position", H5T_NATIVE_DOUBLE, 3);
  const std::vector<double> p = read_h5<double>(h5, "pressure", H5T_NATIVE_DOUBLE, 1);
  const std::vector<unsigned char> phase = read_h5<unsigned char>(h5, "phase", H5T_NATIVE_UCHAR, 1);
  const double p_atm = 101325, rho_w = 1000, rho_g = 10, g = 9.81, y_s = 6.9375;
  const double xc = 0.0, yc = 3.4375, zc = 0.0, R = b.r_max_used, dx = 0.1875;
  const double p_inf_c = p_atm + rho_w * g * (y_s - yc);
  for (const double shell : {1.5, 3.0}) {
    double worst = 0, worst_monopole = 0;
    int count = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double ex = x[3 * i] - xc, ey = x[3 * i + 1] - yc, ez = x[3 * i + 2] - zc;
      const double r = std::sqrt(ex * ex + ey * ey + ez * ez);
      if (phase[i] == 1 || std::abs(r - shell * R) > 0.5 * dx) continue;
      const double p_inf = p_atm + rho_w * g * (y_s - x[3 * i + 1]);
      const double monopole = p_inf + (b.p_at_r_max - p_inf_c) * R / r;
      const double expected = monopole - (rho_g - rho_w) * g * ey * std::pow(R / r, 3);
      worst = std::max(worst, std::abs(p[i] / expected - 1));
      worst_monopole = std::max(worst_monopole, std::abs(p[i] / monopole - 1));
      ++count;
    }
    if (testing::comm_rank() == 0)
      std::printf(
          "t = 0, liquid at %.1f R (%d particles): largest deviation %.2e from the "
          "field, %.2e from its monopole alone\n",
          shell, count, worst, worst_monopole);
    EXPECT_GT(count, 10);
    EXPECT_LT(worst, 0.02);
  }
  const std::size_t k_min = index_of_minimum(v);
  ASSERT_GT(k_min, 0u);
  ASSERT_LT(k_min + 1, v.size()) << "no minimum before the end of the run";
  // The half period of the model that sized the bubble (rmax: keller_miksis by default).
  const double to_rmax = b.time_to_r_max();
  const double first_period = b.state.t + to_rmax + t[k_min];
  const double empirical = bubble::first_period(b.state.w, b.state.depth);
  // Keller-Miksis from the bubble stage's own start (Rmax at rest, P(Rmax), the depth).
  bubble::RpParams km;
  km.p0 = b.p_at_r_max, km.r0 = b.r_max_used, km.depth = b.state.depth, km.keller_miksis = true;
  const bubble::RpResult collapse = bubble::solve_rayleigh_plesset(km);
  const double r_min_ratio = std::cbrt(v[k_min] / v[0]);
  if (testing::comm_rank() == 0)
    std::printf(
        "t* = %.3g s, Rmax = %.4f m, to Rmax %.5f s, bubble minimum at %.5f s (Keller-Miksis "
        "%.5f s): first period %.5f s, empirical %.5f s (%+.2f %%); R_min/Rmax = %.3f "
        "(Keller-Miksis %.3f)\n",
        b.state.t, b.r_max_used, to_rmax, t[k_min], collapse.t_min, first_period, empirical,
        100 * (first_period / empirical - 1), r_min_ratio, collapse.r_min / b.r_max_used);
  // Physics: within twice the measured -7.5 % of Willis's open-water period.
  EXPECT_NEAR(first_period / empirical, 1.0, 0.15);
  // Regression, near the measured 0.084790 s (the minimum is sampled every 0.5 ms) and
  // R_min/Rmax 0.389: a change of a few per cent in the collapse shows here.
  EXPECT_NEAR(first_period, 0.084790, 0.015 * 0.084790);
  EXPECT_NEAR(r_min_ratio, 0.389, 0.02);
}

// charge.bubble_start: transition (experimental; docs/validation.md "The expansion from the
// transition"): the bubble stage starts at t* from transition_profile.csv, the charge's region
// refined to level 5 (5.9 mm, R0 = 5.7 spacings). At its start: the gas sphere's volume against
// (4/3) pi R0^3 (the lattice's staircase sphere: measured -3.09 %), the gas's mass against the
// products' W (-3.94 %, the same staircase) and its volume-weighted mean pressure against P0
// (+0.354 %: each particle's pressure is the polytropic law at its shells' mean density).
TEST(ExplosionCi, TheTransitionStartMapsTheShockStagesState) {
  testing::TempDir dir({"out"});
  std::vector<double> t, v;
  const RunSummary s =
      run_ci(dir,
             {"charge.bubble_start=transition", "refinement.max_level=5",
              "refinement.regions=[{shape: sphere, centre: [0.0, 3.4375, 0.0], radius: 0.1, "
              "level: 5}]",
              "time.end=2e-5", "output.diagnostics_interval=1e-5"},
             t, v);
  ASSERT_TRUE(s.transition.has_value());
  const bubble::BubbleSizing& b = *s.transition;
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t[0], 0.0);
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(b.r0, 3);
  const double p_gas = first_row_value((dir / "out/bubble.csv").string(), 10);
  const std::string h5 = (dir / "out/tnt55g_ci_000000.h5").string();
  const std::vector<double> m = read_h5<double>(h5, "mass", H5T_NATIVE_DOUBLE, 1);
  const std::vector<unsigned char> phase = read_h5<unsigned char>(h5, "phase", H5T_NATIVE_UCHAR, 1);
  double gas = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (phase[i] == 1) gas += 4 * m[i];  // the quarter's
  if (testing::comm_rank() == 0)
    std::printf(
        "transition start: gas volume %.5g m^3 (%+.2f %% of the sphere of R0), mass %.5g kg "
        "(%+.2f %% of W), mean pressure %.5g Pa (%+.3f %% of P0); volume after %.3g s "
        "%.5g m^3\n",
        v[0], 100 * (v[0] / sphere - 1), gas, 100 * (gas / b.state.w - 1), p_gas,
        100 * (p_gas / b.state.p0 - 1), t.back(), v.back());
  // Physics: a sphere of 5.7 spacings in radius holds its volume and mass to 10 %, and the
  // gas's law gives P0 at the products' mean state to 2 %.
  EXPECT_NEAR(v[0] / sphere, 1.0, 0.10);
  EXPECT_NEAR(gas / b.state.w, 1.0, 0.10);
  EXPECT_NEAR(p_gas / b.state.p0, 1.0, 0.02);
  // Regression, near the measured values.
  EXPECT_NEAR(v[0] / sphere - 1, -0.0309, 0.006);
  EXPECT_NEAR(gas / b.state.w - 1, -0.0394, 0.008);
  EXPECT_NEAR(p_gas / b.state.p0 - 1, 0.00354, 0.0035);
  // The bubble grows from its start (the water moves out at up to 560 m/s at t*).
  EXPECT_GT(v.back(), v[0]);
}

// The explosion inputs run at time.cfl 0.4 (docs/validation.md "Bubble pulsation": the tank's
// first period as at 0.25 to 0.02 %; the Rayleigh-field collapse case is unstable there): the
// CI pipeline at 0.4 puts the bubble minimum within 0.5 % of its time at 0.25 (measured
// 0.050545 s against 0.050529 s) and the minimum volume within 1 %; an unstable step moves
// both by 10 % or more (the collapse case: 12 % in radius within 10 ms).
TEST(ExplosionCi, CourantNumberFourTenthsGivesTheSameMinimum) {
  std::vector<double> t25, v25, t40, v40;
  {
    testing::TempDir dir({"out"});
    run_ci(dir, {}, t25, v25);
  }
  {
    testing::TempDir dir({"out"});
    run_ci(dir, {"time.cfl=0.4"}, t40, v40);
  }
  const std::size_t a = index_of_minimum(v25), b = index_of_minimum(v40);
  ASSERT_GT(a, 0u);
  ASSERT_GT(b, 0u);
  if (testing::comm_rank() == 0)
    std::printf("bubble minimum: cfl 0.25 at %.6f s (V %.5g), cfl 0.4 at %.6f s (V %.5g)\n", t25[a],
                v25[a], t40[b], v40[b]);
  EXPECT_NEAR(t40[b] / t25[a], 1.0, 0.005);
  EXPECT_NEAR(v40[b] / v25[a], 1.0, 0.01);
}

}  // namespace uwx
