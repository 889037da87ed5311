# 3D free-field shock of a spherical 60.2 g TNT charge (thesis Table 3.2 CASE 1;
# docs/validation.md "Spherical charge 3D"): charge radius R0 = (3 W/(4 pi 1630))^(1/3) = 2.07 cm
# at the centre of a 0.5 m water cube, 30 x 30 x 30 particles (dx = 1/60 m) as in the thesis.
# Octant symmetry: only x, y, z >= 0 is modelled (15^3 = 3375 particles); the free-slip mirror
# walls at x = y = z = 0 are exact symmetry planes, those at 0.25 m the cube's faces.
# The charge is the lattice sites within R0 of the centre (fill sphere); its lattice mass is
# (number of TNT sites) x 8 x 1630 dx^3 (60.4 g here; other resolutions in docs/validation.md).
# Gauges on the body diagonal at R/R0 = 6, 8, 10, 12 (the octant reaches 12 R0 on the axes).
# Finer runs: --set particles.spacing=...; far gauges (R/R0 up to 20): a 0.45 m octant,
# --set domain.hi=[0.45,0.45,0.45] --set fill=... --set gauges=... as in docs/validation.md.
case: shock_3d_sphere
dimension: 3
stage: shock
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [0.25, 0.25, 0.25]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.0166666666667   # 0.5 m / 30
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  tnt:
    eos: jwl
    density: 1630
  water:
    eos: mie_gruneisen
    density: 1000
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [0.25, 0.25, 0.25]}
  - {material: tnt, shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.02070}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0, 0.0, 0.0]
time:
  end: 200.0e-6
  cfl: 0.25
output:
  interval: 50.0e-6
  diagnostics_interval: 0.25e-6
gauges:                      # R = k R0 on the diagonal: x = y = z = k R0 / sqrt(3)
  - {name: r6, x: [0.071707, 0.071707, 0.071707]}
  - {name: r8, x: [0.095609, 0.095609, 0.095609]}
  - {name: r10, x: [0.119512, 0.119512, 0.119512]}
  - {name: r12, x: [0.143414, 0.143414, 0.143414]}
