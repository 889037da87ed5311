#pragma once
// The refined cases of the rank-count and restart tests: a 2D dam break whose front runs through
// a refined box on the floor (level 2, bands of level 1 around it), so that particles split as
// they enter, merge as they leave, and every pair has its own h_ij (continuity density); and a
// 2D bubble in a corner, mirror walls all round, whose collapse draws the water into a refined
// circle (summation density over each level's lattice sites, adapt/level_lattice.hpp; mirror
// images of children of both levels); and the same bubble refined along its interface
// (`refinement.interface`: the zone moves with the wall, gathered from every rank).
#include <string>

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

/// The 2D corner bubble of both bubble cases, without its refinement section.
inline const std::string kBubble2DCase = R"(dimension: 2
domain:
  lo: [0, 0]
  hi: [0.8, 0.8]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles: {spacing: 0.04, kernel: wendland_c2, h_over_spacing: 1.3}
materials:
  water: {phase: liquid, density: 1000, sound_speed: 40, gamma: 7, background_pressure: 20000}
  gas: {phase: gas, density: 10, eos: polytropic, pressure: 4000, exponent: 1.4}
fill:
  - {material: water, lo: [0, 0], hi: [0.8, 0.8]}
  - {material: gas, shape: circle, centre: [0, 0], radius: 0.3, inner_pressure: absolute}
physics:
  gravity: [0, 0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.05}
  interface_sharpness: 0.0
time: {end: 0.2}
decomposition: {rebalance_every: 10}
)";

inline const std::string kRefinedBubble2D = "case: rbc\n" + kBubble2DCase + R"(refinement:
  max_level: 2
  buffer: 0.5
  regions:
    - {shape: circle, centre: [0, 0], radius: 0.15, level: 2}
)";

inline const std::string kInterfaceBubble2D = "case: rbi\n" + kBubble2DCase + R"(refinement:
  max_level: 2
  buffer: 0.5
  interface: {level: 2, width: 0.06}
)";

}  // namespace uwx::test
