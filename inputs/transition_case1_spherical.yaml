# Transition point of the thesis's CASE 1 (60.2 g of TNT at 3.5 m depth) as a 1D spherical run
# (docs/validation.md "Transition point"): x is the radius, each particle a spherical shell
# (domain.geometry: spherical), the charge a sphere of R0 = 2.0659 cm detonated at its centre,
# free-field water out to 2 m (the wall's reflection returns to the bubble after 2.5 ms). The
# bubble volume and the mean products pressure weigh each shell by 4 pi r^2 dr. The thesis (3D,
# 30^3 particles) found t* = 0.83 ms, P0 = 80.33 MPa, R0 = 4.465 cm. dx = 0.5 mm: 4,000
# particles; finer: --set particles.spacing=2.5e-4.
case: transition_case1_spherical
dimension: 1
stage: shock
domain:
  lo: [0.0]
  hi: [2.0]
  geometry: spherical
  walls: {x_lo: free_slip, x_hi: free_slip}
particles:
  spacing: 5.0e-4
  kernel: gaussian
  h_over_spacing: 1.2
  h_floor: 0.5               # h >= 0.5 h0: the water shells round the products thin as 1/r^2
materials:
  tnt:
    eos: jwl
    density: 1630
  water:
    eos: mie_gruneisen
    density: 1000
fill:
  - {material: tnt, lo: [0.0], hi: [0.020658879]}
  - {material: water, lo: [0.020658879], hi: [2.0]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0]
transition:
  depth: 3.5                 # m below the free surface
  tolerance: 0.005
time:
  end: 2.0e-3                # s; the stage ends at the transition
  cfl: 0.25
output:
  interval: 1.0e-4
  diagnostics_interval: 1.0e-6
