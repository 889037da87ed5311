# The whole explosion above a rigid floor (docs/validation.md "Bubble jet", the UNDEX case):
# inputs/tnt55g_ci.yaml's pipeline (55 g of TNT at 3.5 m depth: the 1D spherical shock stage, the
# transition, the bubble sized by Keller-Miksis, Rmax = 0.534 m; read its header for the model)
# with the charge d = 0.801 m above a free-slip floor (y = 0): stand-off gamma = d / Rmax = 1.5
# (inputs/tnt55g_floor.yaml: gamma = 1). Near a wall at gamma < 1.2 the wall pressure has two
# peaks, the jet's impact and the collapse's (Chen, Yao et al. 2020); the gauges on the floor (on
# the axis, 0.5 Rmax and Rmax from it) record them in gauges.csv, jet.csv the poles on the axis.
# The shock stage is 1D and does not see the floor (its shock's reflection is not modelled); the
# floor acts from the bubble stage on. Model: a quarter about the vertical axis x = z = 0 (mirror
# walls x_lo, z_lo); the water to 2.8 m (5 Rmax) to the sides and 3.5 m up to the free surface,
# each under a layer of soft water (c = 10 m/s) at constant pressure, as tnt55g_ci. Gravity on
# (the buoyancy parameter sqrt(rho g Rmax / dp) = 0.20 here): the bubble is pulled to the floor by
# its image and lifted by buoyancy. A uniform lattice of 0.0935 m = 4.301 m / 46 puts the water's
# surface on a lattice plane: Rmax / dx = 5.7 (the jet needs about 25: docs/validation.md); finer:
# --set particles.spacing=0.062333 (4.301 m / 69: Rmax / dx = 8.6). Not refined: with a refined
# block about the bubble and the floor (levels 1 and 2 in bands) the water's pressure blows up
# from the level-1 band above the block from t = 20 ms on (docs/validation.md "Bubble jet").
case: tnt55g_floor_g1.5
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.179, 4.675, 3.179]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.0935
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
    background_pressure: 97656.1   # P_atm - rho g 0.374 m: P_atm at the water surface
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [2.805, 4.301, 2.805]}
  - {material: ambient, lo: [2.805, 0.0, 0.0], hi: [3.179, 4.675, 3.179]}
  - {material: ambient, lo: [0.0, 0.0, 2.805], hi: [2.805, 4.675, 3.179]}
  - {material: ambient, lo: [0.0, 4.301, 0.0], hi: [2.805, 4.675, 2.805]}
physics:
  gravity: [0.0, -9.81, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
charge:
  mass: 0.055               # kg of TNT
  centre: [0.0, 0.801, 0.0] # gamma = 1.5 above the floor y = 0, 3.5 m below the surface y = 4.301
  gas: gas
time:
  end: 0.075                # past the first minimum (about 0.053 s of bubble time)
  scheme: position_verlet
output:
  interval: 0.005
  diagnostics_interval: 0.00025
  bubble: true
  bubble_symmetry: [x_lo, z_lo]
  jet: true
gauges:
  - {name: floor_axis, x: [0.0, 0.0, 0.0]}
  - {name: floor_half_rmax, x: [0.267, 0.0, 0.0]}
  - {name: floor_rmax, x: [0.534, 0.0, 0.0]}
