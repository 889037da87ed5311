# The whole explosion (thesis §3.5, Table 3.4; docs/validation.md "Bubble pulsation"):
# 55 g of TNT at 3.5 m depth. uwx first runs the charge's shock stage in 1D spherical symmetry
# (fields in <out>/tnt55g_shock.xmf) until the transition criterion fires (thesis §2.6),
# sizes the bubble (Keller-Miksis from the transition state, within 1.3 % of the empirical Rmax;
# docs/theory.md "Transition"), then runs this bubble stage: the bubble of radius Rmax at rest
# at (1.5, 3.5, 1.5), its gas at the absolute P(Rmax) (thesis eq. 2.43), the water at rest in
# that bubble's Rayleigh field about the hydrostatic pressure, 3.5 m below the free surface,
# with the cavitation cut-off at the vapour pressure (2,339 Pa, the default of a case with a
# charge; docs/theory.md "The explosion bubble's start"), until the bubble has passed its second volume maximum (the end
# of the first rebound).
# Domain: the thesis's 3.0 x 7.0 x 3.0 m tank of water at dx = 0.05 m (60 x 140 x 60 = 504,000
# particles in the whole tank), modelled as the quarter x, z in [0, 1.5]: the tank and the
# charge are symmetric about the planes x = 1.5 and z = 1.5, and the mirror walls x_hi and z_hi
# are those symmetry planes (the lattice is symmetric about them), so 126,000 water particles
# carry the whole tank's solution; bubble.csv describes the whole, mirrored bubble
# (output.bubble_symmetry). inputs/tnt55g_full.yaml is the full tank.
# Above the water a 0.25 m layer of "ambient" soft water (c = 10 m/s, at P_atm) under a lid: a
# pressure-release boundary that stands for the free surface (a free surface itself needs the
# continuity density, which the two-phase solver does not use; the soft layer's impedance is
# 1/150 of the water's) and lets the weakly compressible water expand as the bubble grows.
# Water: modified Tait (2.42) with P_atm, c0 = 1500 m/s (>= 10x the collapse's wall speed, 132 m/s
# in Rayleigh-Plesset); gas: the polytropic law p = P(Rmax) (rho/rho0)^1.25 (docs/theory.md
# "Bubble-stage equations of state"), density 10 kg/m^3 (the thesis's 1 gives a noisy radius:
# docs/validation.md "Bubble collapse"). Viscosity: Monaghan alpha = 0.02 as in the validated
# collapse case (the thesis's Re = 1000 viscosity is far smaller than it); no interface force (it
# scales with the absolute pressure, 136 kPa here). Position Verlet: one force evaluation a step
# instead of the predictor-corrector's two (the same collapse to 0.2 %: docs/theory.md "Time
# integration"), at an acoustic Courant number of 0.4 (dt = 0.4 h/c; 0.25 gives the same first
# period at 30 x 70 x 30; not a general setting: without the cavitation cut-off the water in tension
# next to the gas makes the Rayleigh-field bubble-collapse case unstable at 0.4).
# CI-sized: inputs/tnt55g_ci.yaml; other charges: inputs/tnt10g.yaml, inputs/tnt35g.yaml.
case: tnt55g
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
  mass: 0.055               # kg of TNT
  centre: [1.5, 3.5, 1.5]  # 3.5 m below the water's top (y = 7): the depth
  gas: gas
time:
  end: 0.2                  # s of bubble time; the run stops at the end of the first rebound
  scheme: position_verlet   # one force evaluation a step (docs/theory.md "Time integration")
  cfl: 0.4                  # checked against 0.25: the same pulsation (docs/validation.md)
  stop_at: rebound          # the second volume maximum
output:
  interval: 0.005
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_hi, z_hi]   # the whole bubble in bubble.csv
