# The whole explosion for 10 g of TNT at 3.5 m depth (thesis Fig. 3.23, §3.5): inputs/tnt55g.yaml
# with another charge; the shock stage writes <out>/tnt10g_shock.xmf, the transition sizes
# the bubble, the bubble stage runs in one quarter of the thesis's 3.0 x 7.0 x 3.0 m tank, as
# there, to the end of the first rebound (docs/validation.md "Bubble pulsation").
case: tnt10g
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [1.5, 7.25, 1.5]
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
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [1.5, 7.0, 1.5]}
  - {material: ambient, lo: [0.0, 7.0, 0.0], hi: [1.5, 7.25, 1.5]}
physics:
  gravity: [0.0, -9.81, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
charge:
  mass: 0.010               # kg of TNT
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
  bubble_symmetry: [x_hi, z_hi]   # the whole bubble in bubble.csv
