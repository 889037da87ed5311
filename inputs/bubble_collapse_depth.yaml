# The Rayleigh-field bubble collapse of inputs/bubble_collapse_rp.yaml at its depth, under gravity
# (tests/validation/bubble_collapse_depth_test.cpp): the thesis's CASE 1 bubble at its maximum
# radius Rmax = 0.564057 m, at rest, its gas at the absolute pressure
# P(Rmax) = 5946.2 Pa (thesis eq. 2.43; fill inner_pressure: absolute), 3.5 m below the free
# surface, in water that is hydrostatic: p_inf(y) = P_atm + rho g (y_s - y), 135,660 Pa at the
# centre. The liquid starts in the field of the bubble at rest about that (liquid_pressure:
# rayleigh): p = p_inf(y) + (P(Rmax) - p_inf(y_c)) R/r + (rho_gas - rho_water) g.(x - x_c) (R/r)^3,
# the dipole keeping the pressure continuous at the interface (docs/input.md "fill").
# With --set physics.gravity=[0,0,0] --set materials.water.background_pressure=135660
# --set materials.ambient.background_pressure=135660 the same bubble collapses in the same
# domain at the same P_ref without gravity; its first minimum comes at the same time to 2 %.
# Model: the quarter x, z >= 0 (the planes x = 0 and z = 0 through the centre are mirror walls);
# water to 2.88 m (5.1 Rmax) to the sides and up to the surface y_s = 6.48 m, a rigid bottom
# 2.98 m (5.3 Rmax) below the centre; a 0.36 m layer of soft water (c = 10 m/s) beside and above
# it stands for the far field and the free surface at constant pressure, as in
# inputs/bubble_collapse_rp.yaml. The layer's background is P_atm - rho g 0.36 m, so that its
# hydrostatic pressure (from its own top, y = 6.84 m) equals the water's at every height: P_atm
# at the surface.
# Water: modified Tait, c0 = 1500 m/s, with the cavitation cut-off at the vapour pressure of
# water at 20 C (no tension). Resolutions: spacing 0.18 (the CI test, 12,312 particles), 0.12,
# 0.09 (every block a whole number of spacings).
case: bubble_collapse_depth
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.24, 6.84, 3.24]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.18
  kernel: wendland_c2
  h_over_spacing: 1.3
materials:
  water:
    phase: liquid
    density: 1000
    sound_speed: 1500
    gamma: 7
    background_pressure: 101325
    cavitation_pressure: 2339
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
    background_pressure: 97793.4   # P_atm - 1000 * 9.81 * 0.36
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [2.88, 6.48, 2.88]}
  - {material: ambient, lo: [2.88, 0.0, 0.0], hi: [3.24, 6.84, 3.24]}
  - {material: ambient, lo: [0.0, 0.0, 2.88], hi: [2.88, 6.84, 3.24]}
  - {material: ambient, lo: [0.0, 6.48, 0.0], hi: [2.88, 6.84, 2.88]}
  - {material: gas, shape: sphere, centre: [0.0, 2.98, 0.0], radius: 0.564057,
     inner_pressure: absolute, liquid_pressure: rayleigh}
physics:
  gravity: [0.0, -9.81, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
time:
  end: 0.06
  cfl: 0.25
  scheme: position_verlet
output:
  interval: 0.06
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_lo, z_lo]
