// The Rayleigh-field bubble collapse at its depth, under gravity
// (inputs/bubble_collapse_depth.yaml, docs/validation.md "Bubble collapse at depth"): the
// thesis's CASE 1 bubble at Rmax, its gas at the absolute P(Rmax), 3.5 m below the surface in
// hydrostatic water, collapses in the time the same bubble takes without gravity in the same
// domain at the same P_ref (the water at a uniform 135,660 Pa): gravity changes the collapse
// time only by the buoyancy and the head across the bubble, both small next to the 130 kPa that
// drive it. The gas given the head of its depth on top of P(Rmax) instead (fill
// inner_pressure: equilibrium, as for a bubble in balance) is driven by 34 kPa less and
// collapses later: the test sees that mistake too.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../unit/mpi_temp_dir.hpp"
#include "collapse_run.hpp"
#include "io/csv.hpp"

namespace uwx {

namespace {

const std::string kCase = std::string(UWX_SOURCE_DIR) + "/inputs/bubble_collapse_depth.yaml";

// The same water at the same pressure at the bubble's centre, with no gravity.
const std::vector<std::string> kNoGravity = {"physics.gravity=[0,0,0]",
                                             "materials.water.background_pressure=135660",
                                             "materials.ambient.background_pressure=135660"};

struct Minimum {
  double t = 0, volume = 0, v0 = 0;
  std::size_t rows = 0, index = 0;
};

/// The case with `sets`, run into a fresh folder; the first volume minimum of its bubble.csv.
Minimum run(const std::vector<std::string>& sets) {
  testing::TempDir dir({"out"});
  run_case_into(kCase, sets, (dir / "out").string());
  const auto rows = read_csv_columns((dir / "out/bubble.csv").string(), 0, 1, MPI_COMM_WORLD);
  Minimum m;
  m.rows = rows.size();
  if (rows.empty()) return m;
  m.index = smallest_row(rows);
  m.t = parabola_vertex(rows, m.index);
  m.volume = rows[m.index].second;
  m.v0 = rows[0].second;
  return m;
}

}  // namespace

// dx = 0.18 m, 12,312 particles, one rank, three runs (~2 min).
TEST(BubbleCollapseDepth, GravityLeavesTheCollapseTimeAtTheSameReferencePressure) {
  const Minimum g = run({});
  const Minimum flat = run(kNoGravity);
  // The defect this guards against: the gas given the head of its depth on top of P(Rmax).
  const Minimum head = run({"fill[4].inner_pressure=equilibrium"});
  for (const Minimum* m : {&g, &flat, &head}) {
    ASSERT_GT(m->index, 0u);
    ASSERT_LT(m->index + 1, m->rows) << "no minimum before the end of the run";
  }
  const double diff = g.t / flat.t - 1.0, late = head.t / flat.t - 1.0;
  if (testing::comm_rank() == 0)
    std::printf(
        "collapse at 3.5 m depth: t_min %.5f s with gravity, %.5f s without (%+.2f %%), "
        "%.5f s with the head in the gas (%+.2f %%); R_min/Rmax %.3f, %.3f, %.3f\n",
        g.t, flat.t, 100 * diff, head.t, 100 * late, std::cbrt(g.volume / g.v0),
        std::cbrt(flat.volume / flat.v0), std::cbrt(head.volume / head.v0));
  EXPECT_LT(std::abs(diff), 0.02);  // physics: the same collapse time at the same P_ref
  // Regression, near the measured +0.47 % and t_min 0.04395 s (Keller-Miksis in open water
  // 0.04663 s; the soft layers 5 Rmax away shorten it): a change of a few per cent shows here.
  EXPECT_LT(std::abs(diff), 0.01);
  EXPECT_NEAR(g.t, 0.04395, 0.01 * 0.04395);
  EXPECT_GT(late, 0.05);  // measured +25.1 %
}

}  // namespace uwx
