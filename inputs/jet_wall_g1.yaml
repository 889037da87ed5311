# The collapse of a bubble at its maximum radius at stand-off gamma = d / Rmax = 1 from a rigid
# wall (docs/validation.md "Bubble jet"): the bubble and liquid of inputs/bubble_collapse_rp.yaml
# (the thesis's CASE 1 bubble at Rmax = 0.564057 m, gas at P(Rmax) = 5946.2 Pa, the liquid in the
# Rayleigh field of the bubble at rest, ambient P_ref = 135660 Pa, the hydrostatic pressure at
# 3.5 m; read its header for the model), its centre d = 0.564057 m above the wall y = 0. No
# gravity: the wall's effect alone, as in the image-source models it is compared with (Rattray
# 1951: the collapse takes k = 1 + 0.205/gamma times the Rayleigh time; uwx-rp --wall-distance).
# Model: a quarter, the axis x = z = 0 on the intersection of two symmetry planes (free-slip
# mirror walls x_lo, z_lo; output.bubble_symmetry), the wall y_lo free-slip (inviscid).
# The far field: the water reaches 14.4 m (25.5 Rmax) from the axis, the wall and the centre,
# then two spacings of the soft ambient layer of bubble_collapse_rp (c = 10 m/s at P_ref) hold the
# pressure there. A constant pressure at a finite distance R_o takes kinetic energy from the
# collapse (the liquid beyond it is missing), twice as much with the wall's image as without
# (the far field sees the bubble and its image as one source of twice the strength), so it
# shortens the wall's prolongation: in bubble_collapse_rp's box (P_ref about 3.8 m away) it
# halves it (1.046 instead of 1.096 at gamma 2: uwx-rp --wall-distance D --far-field 3.8 over
# uwx-rp --far-field 3.8); at 25 Rmax (about 19 m) the loss is 0.8 %.
# The particles: 0.72 m far away (level 0), refined to level 3 (0.09 m, Rmax / dx = 6.3) in a
# block holding the bubble and the water between it and the wall, with bands of levels 2 and 1
# around it (refinement.buffer).
# jet.csv: the bubble's poles on the axis and their velocities; the jet is the top pole moving
# down. Gauges on the wall: on the axis and at 0.5 and 1 Rmax from it. Measured (gamma 2,
# docs/validation.md "Bubble jet"): this far field makes the collapse itself slow (the free
# bubble in the same box: t_min +9.8 % of Keller-Miksis at alpha 0.005, +13.6 % at 0.02), so
# compare with the free run in the same box (k = t_min / t_min,free), not with T_R alone; the
# artificial viscosity of alpha = 0.02 (bubble_collapse_rp's) takes a fifth of the wall's effect.
# Resolutions: max_level 3 (as here, 16,087 particles), 4 (0.045 m), 5 (0.0225 m, Rmax / dx = 25,
# the jet's); CI (tests/validation/bubble_jet_test.cpp, gamma 2): max_level 2 (0.18 m).
case: jet_wall_g1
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
  - {material: gas, shape: sphere, centre: [0.0, 0.564057, 0.0], radius: 0.564057,
     inner_pressure: absolute, liquid_pressure: rayleigh}
physics:
  gravity: [0.0, 0.0, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.005}   # 0.02 damps the wall's effect (docs/validation.md)
  interface_sharpness: 0.0
time:
  end: 0.07
  cfl: 0.25
output:
  interval: 0.01
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_lo, z_lo]
  jet: true
gauges:
  - {name: wall_axis, x: [0.0, 0.0, 0.0]}
  - {name: wall_half_rmax, x: [0.282, 0.0, 0.0]}
  - {name: wall_rmax, x: [0.564, 0.0, 0.0]}
refinement:
  max_level: 3
  regions:
    - {shape: block, lo: [0.0, 0.0, 0.0], hi: [0.9, 1.53, 0.9], level: 3}
