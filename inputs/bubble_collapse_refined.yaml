# The Rayleigh-field collapse of inputs/bubble_collapse_rp.yaml (same bubble, water, far field and
# model; read its header) with the particles refined around the bubble (docs/validation.md
# "Refined collapse"; docs/theory.md "Adaptive resolution"): level 2 (spacing 0.03 m,
# h = 0.039 m) within 0.7 m of the centre, a band of level 1 around it, level 0 (0.12 m) beyond.
# The region holds the bubble's wall all the way (R = 0.564 m at the start): a gas-liquid
# interface across a level interface lets the fine gas particles into the coarse water (a level-3
# sphere of 0.25 m, which the collapsing wall crosses, failed so at t = 0.028 s). The water that
# follows the wall in splits as it enters. The reference is Keller-Miksis with c = 1500 m/s
# (uwx-rp --P0 5946.2 --R0 0.564057 --depth 3.5 --keller-miksis): t_min = 0.046639 s,
# R_min = 0.0531 m, rebound to 0.5074 m at 0.0890 s. A uniform lattice at 0.03 m would need
# 1.26 million particles.
# CI (tests/validation/bubble_collapse_test.cpp): --set particles.spacing=0.18
#   --set refinement.regions[0].level=1 --set refinement.regions[0].radius=0.9
case: bubble_collapse_refined
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.24, 3.24, 3.24]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.12
  kernel: wendland_c2
  h_over_spacing: 1.3
materials:
  water:
    phase: liquid
    density: 1000
    sound_speed: 1500
    gamma: 7
    background_pressure: 135660
  gas:
    phase: gas
    density: 10
    eos: polytropic
    pressure: 5946.2
    exponent: 1.25
  ambient:
    phase: liquid
    density: 1000
    sound_speed: 10
    gamma: 7
    background_pressure: 135660
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [2.88, 2.88, 2.88]}
  - {material: ambient, lo: [2.88, 0.0, 0.0], hi: [3.24, 3.24, 3.24]}
  - {material: ambient, lo: [0.0, 2.88, 0.0], hi: [2.88, 3.24, 3.24]}
  - {material: ambient, lo: [0.0, 0.0, 2.88], hi: [2.88, 2.88, 3.24]}
  - {material: gas, shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.564057,
     inner_pressure: absolute, liquid_pressure: rayleigh}
physics:
  gravity: [0.0, 0.0, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
time:
  end: 0.1
  cfl: 0.25   # 0.4, fine for the explosion runs, blows up here (docs/validation.md "Bubble pulsation")
output:
  interval: 0.01
  diagnostics_interval: 0.0005
  bubble: true
checkpoint:
  wall_seconds: 600
  keep: 2
refinement:
  max_level: 2
  regions:
    - {shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.7, level: 2}
