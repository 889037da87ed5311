# CI-sized explosion run (tests/mpi/explosion_ci_test.cpp): the pipeline of
# inputs/tnt55g.yaml (55 g of TNT at 3.5 m: the 1D spherical shock stage, the transition, the
# bubble stage from the sized bubble) in a domain that stands for open water, because the
# reference it is checked against, the empirical first period T = 2.11 W^(1/3)/(D+10)^(5/6),
# is for open water. One quarter is modelled (the planes x = 0 and z = 0 through the bubble
# centre are mirror walls, i.e. symmetry planes); the water reaches 2.8125 m (5 Rmax) to the
# sides, where a 0.375 m layer of soft water (c = 10 m/s) stands for the far field at constant
# pressure, and 3.5 m up to the free surface (soft layer, P_atm) and down to a rigid bottom.
# The thesis's 3.0 x 7.0 x 3.0 m tank (inputs/tnt55g.yaml) confines the bubble: its walls 1.5 m
# from the centre lengthen the period (docs/validation.md "Bubble pulsation").
# dx = 0.1875 m: about 3 particles across the bubble radius; to the first minimum. Position
# Verlet, as the headline case.
case: tnt55g_ci
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.1875, 7.3125, 3.1875]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.1875
  kernel: wendland_c2
  h_over_spacing: 1.3
materials:
  water:
    phase: liquid
    density: 1000
    sound_speed: 1500
    gamma: 7
    background_pressure: 101325
  gas:
    phase: gas
    density: 10
    eos: polytropic
    pressure: 5000          # replaced by P(Rmax) from the transition (the log gives the value)
    exponent: 1.25
  ambient:
    phase: liquid
    density: 1000
    sound_speed: 10
    gamma: 7
    background_pressure: 97646.25  # P_atm - rho g 0.375 m: P_atm at the water surface
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [2.8125, 6.9375, 2.8125]}
  - {material: ambient, lo: [2.8125, 0.0, 0.0], hi: [3.1875, 7.3125, 3.1875]}
  - {material: ambient, lo: [0.0, 0.0, 2.8125], hi: [2.8125, 7.3125, 3.1875]}
  - {material: ambient, lo: [0.0, 6.9375, 0.0], hi: [2.8125, 7.3125, 2.8125]}
physics:
  gravity: [0.0, -9.81, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
charge:
  mass: 0.055               # kg of TNT
  centre: [0.0, 3.4375, 0.0]  # 3.5 m below the water's top (y = 6.9375): the depth
  gas: gas
time:
  end: 0.08
  scheme: position_verlet   # one force evaluation a step, as inputs/tnt55g.yaml
output:
  interval: 0.02
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_lo, z_lo]   # the whole bubble in bubble.csv
