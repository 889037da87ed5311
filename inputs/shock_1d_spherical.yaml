# Spherical 60.2 g TNT charge in free-field water as a 1D spherical run (docs/validation.md
# "Spherical charge, 1D spherical"): x is the radius, each particle a spherical shell
# (domain.geometry: spherical; the mirror at r = 0 is the centre). The charge radius
# R0 = (3 W / (4 pi 1630))^(1/3) = 2.0659 cm, detonated at the centre; water out to 1 m, so the
# wall's reflection does not reach the gauges before 0.9 ms; 500 us holds 5 theta at 25 R0. Gauges at R/R0 = 6 ... 25, the
# range of Cole's law Pm = 52.16 MPa (W^(1/3)/R)^1.13, theta = 92.5 us W^(1/3) (W^(1/3)/R)^-0.22.
# dx = 0.25 mm: 83 TNT + 3917 water shells; a finer run: --set particles.spacing=1.25e-4.
case: shock_1d_spherical
dimension: 1
stage: shock
domain:
  lo: [0.0]
  hi: [1.0]
  geometry: spherical
  walls: {x_lo: free_slip, x_hi: free_slip}
particles:
  spacing: 2.5e-4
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
  - {material: water, lo: [0.020658879], hi: [1.0]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0]
time:
  end: 500.0e-6
  cfl: 0.25
output:
  interval: 50.0e-6
  diagnostics_interval: 0.25e-6
gauges:                      # R = k R0
  - {name: r6, x: [0.123953]}
  - {name: r8, x: [0.165271]}
  - {name: r10, x: [0.206589]}
  - {name: r12, x: [0.247907]}
  - {name: r15, x: [0.309883]}
  - {name: r20, x: [0.413178]}
  - {name: r25, x: [0.516472]}
