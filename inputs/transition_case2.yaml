# Transition point, thesis CASE 2 (Table 3.2): 483 g of TNT at 3.5 m depth in a 1.0 m cube of
# water. One octant (mirror walls at x, y, z = 0; transition.symmetry: 8): a TNT cube of side
# 1/30 m at the corner = a 1/15 m cube of 482.96 g. The default spacing 1/30 m is the thesis's
# 30 x 30 x 30 in the whole cube (15^3 particles here). The thesis's transition state:
# P0 = 80.477 MPa, R0 = 8.92428 cm (docs/theory.md, K1).
case: transition_case2
dimension: 3
stage: shock
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [0.5, 0.5, 0.5]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip, z_lo: free_slip,
          z_hi: free_slip}
particles:
  spacing: 0.03333333333333333   # m
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  tnt:
    eos: jwl                       # TNT (docs/input.md)
    density: 1630
  water:
    eos: mie_gruneisen             # AWG water
    density: 1000
fill:
  - {material: tnt, lo: [0.0, 0.0, 0.0], hi: [0.03333333333333333, 0.03333333333333333, 0.03333333333333333]}
  - {material: water, lo: [0.03333333333333333, 0.0, 0.0], hi: [0.5, 0.5, 0.5]}
  - {material: water, lo: [0.0, 0.03333333333333333, 0.0], hi: [0.03333333333333333, 0.5, 0.5]}
  - {material: water, lo: [0.0, 0.0, 0.03333333333333333], hi: [0.03333333333333333, 0.03333333333333333, 0.5]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0, 0.0, 0.0]           # the centre of the whole charge
transition:
  depth: 3.5                       # m below the free surface
  symmetry: 8
  tolerance: 0.005
time:
  end: 6.0e-3                      # s; the stage ends at the transition
  cfl: 0.25
output:
  interval: 1.0e-4
  diagnostics_interval: 1.0e-5
