# The 55 g explosion of inputs/tnt55g.yaml with a 2D bubble stage (thesis §3.5,
# Fig. 3.21: 2D cannot give the right period). The same pipeline (1D spherical shock stage,
# transition, Keller-Miksis sizing), then the tank's vertical mid-plane, 3.0 x 7.0 m at
# dx = 0.05 m, as its symmetric half (x in [0, 1.5], the mirror wall x_hi the symmetry plane):
# the bubble is a circle of the same Rmax and gas pressure, i.e. a cylinder in 3D, whose
# surrounding water has more inertia than the sphere's; its period is longer
# (docs/validation.md "Bubble pulsation").
case: tnt55g_2d
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [1.5, 7.25]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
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
  - {material: water, lo: [0.0, 0.0], hi: [1.5, 7.0]}
  - {material: ambient, lo: [0.0, 7.0], hi: [1.5, 7.25]}
physics:
  gravity: [0.0, -9.81]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
charge:
  mass: 0.055               # kg of TNT
  centre: [1.5, 3.5]       # 3.5 m below the water's top (y = 7): the depth
  gas: gas
time:
  end: 0.4                  # s of bubble time; the run stops at the end of the first rebound
  scheme: position_verlet   # one force evaluation a step (docs/theory.md "Time integration")
  stop_at: rebound          # the second volume maximum
output:
  interval: 0.005
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_hi]   # the whole bubble in bubble.csv
