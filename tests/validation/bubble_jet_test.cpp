// The collapse near a rigid wall against the image-source model (docs/validation.md "Bubble
// jet"): the Rayleigh-field bubble of inputs/bubble_collapse_rp.yaml (Rmax = 0.564057 m at rest,
// P(Rmax) = 5946.2 Pa, P_ref = 135660 Pa) at dx = 0.18 m, once in its octant (the free field)
// and once as a quarter at stand-off gamma = 2 above a free-slip wall (the same water, gas and
// soft far-field layer: the octant's box stretched along y to keep 2.88 m of water above the
// bubble). The wall lengthens the collapse by k = 1 + 0.205/gamma (Rattray 1951) in an unbounded
// liquid; the box holds P_ref about 3.8 m away (the octant's equivalent sphere, docs/validation.md
// "Bubble collapse"), which takes the image's share of the far field with it: the image model
// in the same far field (bubble/rayleigh_plesset.hpp) is the reference.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "../unit/mpi_temp_dir.hpp"
#include "bubble/rayleigh_plesset.hpp"
#include "collapse_run.hpp"
#include "io/csv.hpp"

namespace uwx {

namespace {

const std::string kCase = std::string(UWX_SOURCE_DIR) + "/inputs/bubble_collapse_rp.yaml";
constexpr double kRmax = 0.564057, kStandoff = 2.0 * kRmax, kFarField = 3.8;

// The octant's blocks as a quarter with the wall y = 0 below the bubble and the axis x = z = 0.
const std::vector<std::string> kWall = {"domain.hi=[3.24,4.32,3.24]",
                                        "fill[0].hi=[2.88,3.96,2.88]",
                                        "fill[1].hi=[3.24,4.32,3.24]",
                                        "fill[2].lo=[0.0,3.96,0.0]",
                                        "fill[2].hi=[2.88,4.32,3.24]",
                                        "fill[3].hi=[2.88,3.96,3.24]",
                                        "fill[4].centre=[0.0,1.128114,0.0]",
                                        "output.bubble_symmetry=[x_lo,z_lo]",
                                        "output.jet=true"};

struct Collapse {
  double t_min = 0;                      ///< the volume minimum (parabola vertex)
  std::size_t index = 0, rows = 0;       ///< its row, of
  std::vector<std::vector<double>> jet;  ///< jet.csv's columns 1..11 at t = 0 and at the minimum
};

Collapse run(std::vector<std::string> sets, double t_end) {
  testing::TempDir dir({"out"});
  sets.push_back("particles.spacing=0.18");
  sets.push_back("time.end=" + std::to_string(t_end));
  sets.push_back("output.interval=" + std::to_string(t_end));
  const CaseConfig cfg = run_case_into(kCase, sets, (dir / "out").string());
  const auto rows = read_csv_columns((dir / "out/bubble.csv").string(), 0, 1, MPI_COMM_WORLD);
  Collapse c;
  c.rows = rows.size();
  if (rows.empty()) return c;
  c.index = smallest_row(rows);
  c.t_min = parabola_vertex(rows, c.index);
  if (cfg.jet)
    for (int col = 1; col <= 11; ++col) {
      const auto j = read_csv_columns((dir / "out/jet.csv").string(), 0, col, MPI_COMM_WORLD);
      c.jet.push_back({j.front().second, j[c.index].second});
    }
  return c;
}

/// The image model with P_ref held at kFarField (Rayleigh-Plesset from Rmax at rest, the gas of
/// the case): the collapse time at the stand-off over the free one's, and the Kelvin impulse
/// the image gives the bubble by its minimum.
std::pair<double, double> image_model() {
  bubble::RpParams p;
  p.r0 = kRmax;
  p.p0 = 5946.2;
  p.depth = 3.5;
  p.far_field = kFarField;
  const double free = bubble::solve_rayleigh_plesset(p).t_min;
  p.boundary = bubble::RpParams::Boundary::rigid_wall;
  p.standoff = kStandoff;
  bubble::RpOptions o;
  o.history = true;
  o.max_step = free / 20000.0;
  const bubble::RpResult r = bubble::solve_rayleigh_plesset(p, o);
  return {r.t_min / free, bubble::image_kelvin_impulse(p, r.history, r.t_min)};
}

}  // namespace

// dx = 0.18 m: 5,832 particles in the octant, 11,664 in the quarter; one rank, ~1 min.
TEST(BubbleJet, TheWallProlongsTheCollapseAsTheImageModel) {
  const Collapse free = run({}, 0.058);
  const Collapse wall = run(kWall, 0.062);
  for (const Collapse* c : {&free, &wall}) {
    ASSERT_GT(c->index, 0u);
    ASSERT_LT(c->index + 1, c->rows) << "no minimum before the end of the run";
  }
  const auto [model, model_impulse] = image_model();
  const double k = wall.t_min / free.t_min;
  const double err = k / model - 1.0;
  // jet.csv columns: pole_lo, pole_hi, v_lo, v_hi, gas_on_axis, segments, centroid,
  // v_centroid, radius_equiv, rho_liquid, kelvin (along +y: < 0 towards the wall).
  const double centroid_start = wall.jet[6][0], centroid_min = wall.jet[6][1];
  const double impulse = -wall.jet[10][1];
  if (testing::comm_rank() == 0)
    std::printf(
        "collapse at gamma = 2 from a wall, dx = 0.18 m: t_min %.5f s (free %.5f s), k = %.4f "
        "against the image model's %.4f with P_ref at %.1f m (%+.2f %%; Rattray unbounded "
        "1.1025); poles at the start %.3f, %.3f m (%g segment), the centroid %.4f -> %.4f m; "
        "the Kelvin impulse at the minimum %.2f N s towards the wall (the image model's %.2f; "
        "the liquid at %.1f kg/m^3)\n",
        wall.t_min, free.t_min, k, model, kFarField, 100 * err, wall.jet[0][0], wall.jet[1][0],
        wall.jet[5][0], centroid_start, centroid_min, impulse, model_impulse, wall.jet[9][1]);
  EXPECT_LT(std::abs(err), 0.03);  // physics
  // Regression, near the measured k = 1.0283 (-1.64 % of the model): a change of a few per cent
  // in the wall's effect shows here.
  EXPECT_NEAR(k, 1.0283, 0.01);
  // The bubble on its axis: one gas segment about the centre to a spacing, and it moves to the
  // wall as it collapses.
  EXPECT_EQ(wall.jet[5][0], 1.0);
  EXPECT_NEAR(wall.jet[0][0], kStandoff - kRmax, 0.18);
  EXPECT_NEAR(wall.jet[1][0], kStandoff + kRmax, 0.18);
  EXPECT_LT(centroid_min, centroid_start);
  // The Kelvin impulse at the minimum points to the wall; at this resolution the bubble hardly
  // migrates (the centroid moves 0.01 m) and holds about 1 % of the image model's 236 N s: a
  // regression bound about the measured 1.83 N s (a factor of 2), not the physics.
  EXPECT_GT(impulse, 0.9);
  EXPECT_LT(impulse, 3.7);
}

}  // namespace uwx
