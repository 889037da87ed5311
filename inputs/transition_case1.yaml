# Transition point, thesis CASE 1 (Table 3.2; docs/validation.md "Transition point"): 60.2 g of
# TNT at 3.5 m depth in a 0.5 m cube of water. One octant is simulated (the planes x, y, z = 0 are
# mirror walls, i.e. symmetry planes; transition.symmetry: 8 scales the volume and mass back to
# the whole charge): a TNT cube of side 1/60 m at the corner = a 1/30 m cube of 60.37 g, the
# thesis's 60.2 g to 0.3 %. The default spacing 1/60 m is the thesis's 30 x 30 x 30 in the whole
# cube (15^3 = 3,375 particles here); --set particles.spacing=0.008333333333333333 and
# 0.005555555555555556 are 2x and 3x finer. The thesis found t* = 0.83 ms, P0 = 80.33 MPa,
# R0 = 4.465 cm.
case: transition_case1
dimension: 3
stage: shock
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [0.25, 0.25, 0.25]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip, z_lo: free_slip,
          z_hi: free_slip}
particles:
  spacing: 0.016666666666666666   # m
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
  - {material: tnt, lo: [0.0, 0.0, 0.0], hi: [0.016666666666666666, 0.016666666666666666, 0.016666666666666666]}
  - {material: water, lo: [0.016666666666666666, 0.0, 0.0], hi: [0.25, 0.25, 0.25]}
  - {material: water, lo: [0.0, 0.016666666666666666, 0.0], hi: [0.016666666666666666, 0.25, 0.25]}
  - {material: water, lo: [0.0, 0.0, 0.016666666666666666], hi: [0.016666666666666666, 0.016666666666666666, 0.25]}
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
  end: 3.0e-3                      # s; the stage ends at the transition
  cfl: 0.25
output:
  interval: 1.0e-4
  diagnostics_interval: 1.0e-5
