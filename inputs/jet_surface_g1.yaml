# The collapse of a bubble at its maximum radius at stand-off gamma = d / Rmax = 1 below a free
# surface (docs/validation.md "Bubble jet"): the bubble of inputs/bubble_collapse_rp.yaml (the
# thesis's CASE 1 bubble at Rmax = 0.564057 m, gas at P(Rmax) = 5946.2 Pa; read its header),
# its centre d = 1 Rmax = 0.564057 m below the surface y = 4.32 m. No gravity: the surface is
# held at P_ref = 135660 Pa (the hydrostatic pressure at 3.5 m) by a layer of "air" above it, a
# polytropic gas at P_ref of the bubble gas's density (10 kg/m^3; output.bubble_material: gas
# keeps it out of bubble.csv and jet.csv). The image of a free surface is a sink: the collapse
# is shorter, k = 1 - 0.205/gamma (first order; the image model, uwx-rp --surface-distance
# 0.564057, gives 0.7704 over the free bubble). The far field hardly matters here: the bubble
# and its image together are no source (uwx-rp's N = 0).
# Model: a quarter about the axis x = z = 0 (symmetry planes x_lo, z_lo); the water reaches
# 3.40 m below and 2.88 m beside the bubble, then the soft ambient layer of bubble_collapse_rp
# (c = 10 m/s at P_ref); closed by free-slip walls. The water starts at a uniform P_ref (fill
# liquid_pressure: uniform): the Rayleigh field of an unbounded liquid would not be P_ref at the
# surface. gamma = 1 is the limit: the bubble's top touches the surface, no water film holds
# the two gases apart, and the air flows into the bubble from the start (docs/validation.md
# "Bubble jet": its volume minimum is not the image model's; the surface's shape is the case).
# jet.csv: the jet is the top pole (nearest the surface) moving down, away from it.
# Resolution: spacing 0.18 (Rmax / dx = 3.1; 33 s on 2 ranks), --set particles.spacing=0.09.
case: jet_surface_g1
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.24, 5.76, 3.24]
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
  air:
    phase: gas
    density: 10
    eos: polytropic
    pressure: 135660
    exponent: 1.4
fill:
  - {material: water, lo: [0.0, 0.36, 0.0], hi: [2.88, 4.32, 2.88]}
  - {material: ambient, lo: [0.0, 0.0, 0.0], hi: [2.88, 0.36, 2.88]}
  - {material: ambient, lo: [2.88, 0.0, 0.0], hi: [3.24, 4.32, 3.24]}
  - {material: ambient, lo: [0.0, 0.0, 2.88], hi: [2.88, 4.32, 3.24]}
  - {material: air, lo: [0.0, 4.32, 0.0], hi: [3.24, 5.76, 3.24]}
  - {material: gas, shape: sphere, centre: [0.0, 3.755943, 0.0], radius: 0.564057,
     inner_pressure: absolute}
physics:
  gravity: [0.0, 0.0, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
time:
  end: 0.06
  cfl: 0.25
output:
  interval: 0.01
  diagnostics_interval: 0.0005
  bubble: true
  bubble_symmetry: [x_lo, z_lo]
  bubble_material: gas
  jet: true
