// The whole explosion, CI-sized (issue 7, item 8; inputs/tnt55g_ci.yaml; registered on 2 ranks):
// the charge's 1D spherical shock stage runs until the transition fires, the bubble stage starts
// from the sized bubble, and the first bubble minimum (time from the detonation: t* + the time
// from R0 to Rmax + the bubble stage's time to its volume minimum) comes within 25 % of the
// empirical first period T = 2.11 W^(1/3) / (D + 10)^(5/6) (Willis; thesis eq. 2.2) for open
// water; measured +9.6 % (docs/validation.md "Bubble pulsation").
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/mpi_temp_dir.hpp"
#include "bubble/empirical.hpp"
#include "io/case_config.hpp"
#include "io/yaml_reader.hpp"
#include "stage/simulation.hpp"

namespace uwx {

namespace {

/// Columns t and volume of bubble.csv.
void read_volume(const std::string& path, std::vector<double>& t, std::vector<double>& v) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: t,volume,...
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string a, b;
    std::getline(row, a, ',');
    std::getline(row, b, ',');
    t.push_back(std::stod(a));
    v.push_back(std::stod(b));
  }
}

}  // namespace

TEST(ExplosionCi, TransitionFiresAndTheFirstMinimumComesNearTheEmpiricalPeriod) {
  testing::TempDir dir({"out"});
  YamlReader r = YamlReader::from_file(std::string(UWX_SOURCE_DIR) + "/inputs/tnt55g_ci.yaml");
  const CaseConfig cfg = read_case(r);
  RunOptions opt;
  opt.out_dir = (dir / "out").string();
  opt.progress = false;
  const RunSummary s = run_case(cfg, opt, MPI_COMM_WORLD);
  ASSERT_TRUE(s.transition.has_value()) << "the transition did not fire";
  const bubble::BubbleSizing& b = *s.transition;
  EXPECT_NEAR(b.state.w, 0.055, 0.01 * 0.055);  // the shock stage's lattice charge
  EXPECT_TRUE(std::filesystem::exists(dir / "out/transition.json"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/tnt55g_ci_shock.xmf"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/tnt55g_ci.xmf"));
  std::vector<double> t, v;
  read_volume((dir / "out/bubble.csv").string(), t, v);
  ASSERT_GT(t.size(), 10u);
  // bubble.csv describes the whole bubble (output.bubble_symmetry: the quarter and its three
  // mirror images): its first volume is the sphere of Rmax, to the lattice's resolution
  // (3 particles across the radius), not a quarter of it.
  const double sphere = 4.0 / 3.0 * M_PI * std::pow(b.r_max_used, 3);
  EXPECT_NEAR(v[0] / sphere, 1.0, 0.25);
  std::size_t k_min = 0;
  for (std::size_t k = 1; k < v.size(); ++k)
    if (v[k] < v[k_min]) k_min = k;
  ASSERT_GT(k_min, 0u);
  ASSERT_LT(k_min + 1, v.size()) << "no minimum before the end of the run";
  // The half period of the model that sized the bubble (rmax: keller_miksis by default).
  const double to_rmax = b.time_to_r_max();
  const double first_period = b.state.t + to_rmax + t[k_min];
  const double empirical = bubble::first_period(b.state.w, b.state.depth);
  if (testing::comm_rank() == 0)
    std::printf(
        "t* = %.3g s, Rmax = %.4f m, to Rmax %.4f s, bubble minimum at %.4f s: first "
        "period %.4f s, empirical %.4f s (%+.1f %%); R(min)/Rmax = %.2f\n",
        b.state.t, b.r_max_used, to_rmax, t[k_min], first_period, empirical,
        100 * (first_period / empirical - 1), std::cbrt(v[k_min] / v[0]));
  EXPECT_NEAR(first_period / empirical, 1.0, 0.25);
}

}  // namespace uwx
