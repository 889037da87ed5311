# The free-field reference of inputs/jet_wall_g*.yaml (docs/validation.md "Bubble jet"): the same
# bubble (bubble_collapse_rp's CASE 1 bubble at Rmax at rest), water, far field and resolution
# (level 0 0.72 m, level 3 0.09 m in a block about the bubble), with no wall: the octant about the
# centre at the corner (three symmetry planes), the water reaching 14.4 m (25.5 Rmax). The wall's
# prolongation factor is the wall run's t_min over this run's. Measured: t_min 0.05122 s (+9.8 %
# of Keller-Miksis's 0.046639 s in open water: this far field's particles make the collapse slow;
# uniform lattices do not), 13,917 particles, ~7 min on 2 ranks.
case: jet_free
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [15.84, 15.84, 15.84]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.72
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
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [14.4, 14.4, 14.4]}
  - {material: ambient, lo: [14.4, 0.0, 0.0], hi: [15.84, 15.84, 15.84]}
  - {material: ambient, lo: [0.0, 0.0, 14.4], hi: [14.4, 15.84, 15.84]}
  - {material: ambient, lo: [0.0, 14.4, 0.0], hi: [14.4, 15.84, 14.4]}
  - {material: gas, shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.564057,
     inner_pressure: absolute, liquid_pressure: rayleigh}
physics:
  gravity: [0.0, 0.0, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.005}   # as inputs/jet_wall_g*.yaml
  interface_sharpness: 0.0
time:
  end: 0.062
  cfl: 0.25
output:
  interval: 0.01
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_lo, y_lo, z_lo]
refinement:
  max_level: 3
  regions:
    - {shape: block, lo: [0.0, 0.0, 0.0], hi: [0.9, 0.9, 0.9], level: 3}
