# The hydrostatic tank (hydrostatic_2d.yaml) with a refined band across its middle: levels 1 and
# 2 (dx/2, dx/4) around 0.45 < y < 0.55. It must stay at rest as the uniform tank does
# (tests/validation/refined_tank_test.cpp; docs/validation.md "Refined tank").
case: hydrostatic_refined_2d
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [1.0, 1.2]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles:
  spacing: 0.025
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  water: {density: 1000, sound_speed: 40, gamma: 7, dynamic_viscosity: 1.0e-3}
fill:
  - {material: water, lo: [0.0, 0.0], hi: [1.0, 1.0], initial_pressure: hydrostatic}
physics:
  gravity: [0.0, -9.81]
  density: continuity
  viscosity: {model: monaghan, alpha: 0.02}
time:
  end: 1.0
output:
  interval: 0.25
refinement:
  max_level: 2
  regions:
    - {lo: [0.0, 0.45], hi: [1.0, 0.55], level: 2}
gauges:
  - {name: y025, x: [0.5, 0.25]}
  - {name: y050, x: [0.5, 0.5]}
  - {name: y075, x: [0.5, 0.75]}
  - {name: wall_y050, x: [0.01, 0.5]}
  - {name: floor, x: [0.5, 0.01]}
