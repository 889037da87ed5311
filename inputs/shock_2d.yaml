# 2D free-field underwater explosion (thesis §3.2, Fig. 3.5; docs/validation.md "Free field 2D"):
# a square TNT charge b = 0.1 m at the centre of a square water domain a = 3.0 m, 90,000
# particles at dx = 0.01 m, gauges c = 0.72 m and 0.94 m from the centre, 700 us.
# Quadrant symmetry: only x, y >= 0 is modelled (22,500 particles, the same dx); the free-slip
# mirror walls at x = 0 and y = 0 are exact symmetry planes, those at x = y = 1.5 m are the
# thesis's outer boundary (their reflection reaches the gauges after 1.3 ms).
# Detonation: programmed burn from the charge centre.
case: shock_2d
dimension: 2
stage: shock
domain:
  lo: [0.0, 0.0]
  hi: [1.5, 1.5]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles:
  spacing: 0.01          # 150 x 150 in the quadrant (300 x 300 = 90,000 in the full square)
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  tnt:
    eos: jwl             # TNT defaults (docs/input.md)
    density: 1630
  water:
    eos: mie_gruneisen   # AWG water defaults: C 1500, S1 1.75, gamma0 0.28
    density: 1000
fill:
  - {material: tnt, lo: [0.0, 0.0], hi: [0.05, 0.05]}       # a quarter of the 0.1 m square
  - {material: water, lo: [0.05, 0.0], hi: [1.5, 0.05]}
  - {material: water, lo: [0.0, 0.05], hi: [1.5, 1.5]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}   # thesis §2.3.2
detonation:
  mode: programmed
  point: [0.0, 0.0]
time:
  end: 700.0e-6
  cfl: 0.25
output:
  interval: 100.0e-6
  diagnostics_interval: 0.5e-6
gauges:                  # on the x axis (the thesis's c) and, for the anisotropy, on the diagonal
  - {name: g1, x: [0.72, 0.0]}
  - {name: g2, x: [0.94, 0.0]}
  - {name: g1_diag, x: [0.509117, 0.509117]}
  - {name: g2_diag, x: [0.664680, 0.664680]}
