# The whole explosion in the thesis's full tank (thesis §3.5, Table 3.4): 55 g of TNT
# at 3.5 m depth, the 3.0 x 7.0 x 3.0 m of water as 60 x 140 x 60 = 504,000 particles. The same
# run as inputs/tnt55g.yaml, which models one quarter of this tank (the tank is symmetric about
# the planes x = 1.5 and z = 1.5 through the charge, and a mirror wall there is that symmetry)
# at the same spacing; see that file for the set-up. This file is the literal thesis set-up, for
# checking the quarter against it (docs/validation.md "Bubble pulsation": the two agree) and for
# runs where the symmetry may break.
case: tnt55g_full
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.0, 7.25, 3.0]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.05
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
    background_pressure: 98872.5   # P_atm - rho g 0.25 m: P_atm at the water surface
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [3.0, 7.0, 3.0]}
  - {material: ambient, lo: [0.0, 7.0, 0.0], hi: [3.0, 7.25, 3.0]}
physics:
  gravity: [0.0, -9.81, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
charge:
  mass: 0.055               # kg of TNT
  centre: [1.5, 3.5, 1.5]  # 3.5 m below the water's top (y = 7): the depth
  gas: gas
time:
  end: 0.2                  # s of bubble time; the run stops at the end of the first rebound
  scheme: position_verlet   # one force evaluation a step (docs/theory.md "Time integration")
  cfl: 0.4                  # 0.25 gives the same first period (55 g, 30 x 70 x 30: docs/validation.md)
  stop_at: rebound          # the second volume maximum
output:
  interval: 0.005
  diagnostics_interval: 0.0005
  bubble: true
