#pragma once
// The refined case of the rank-count and restart tests: a 2D dam break whose front runs through
// a refined box on the floor (level 2, bands of level 1 around it), so that particles split as
// they enter, merge as they leave, and every pair has its own h_ij.
namespace uwx::test {

inline constexpr const char* kRefinedDamBreak2D = R"(case: dbr
dimension: 2
domain: {lo: [0, 0], hi: [1.2, 0.8]}
particles: {spacing: 0.04, kernel: wendland_c2, h_over_spacing: 1.3}
materials:
  water: {density: 1000, sound_speed: 30, dynamic_viscosity: 1.0e-3}
fill:
  - {material: water, lo: [0, 0], hi: [0.4, 0.6]}
physics:
  gravity: [0, -9.81]
  viscosity: {model: monaghan, alpha: 0.05}
time: {end: 1.0}
decomposition: {rebalance_every: 10}
refinement:
  max_level: 2
  buffer: 0.5
  regions:
    - {lo: [0.3, 0], hi: [0.5, 0.12], level: 2}
)";

}  // namespace uwx::test
