# 1D TNT-water shock tube (docs/validation.md "TNT-water tube 1D"): 0.1 m of TNT detonated from
# x = 0 (mirror wall) against 0.1 m of water (Mie-Grueneisen, AWG set) closed by a mirror wall.
# The CJ wave reaches the water at 14.4 us; a planar CJ wave gives an interface pressure of
# about 14.6 GPa (tnt_cj_and_water_interface_computed.csv, impedance matching along the CJ
# isentrope and the water Hugoniot).
case: tnt_water_1d
dimension: 1
stage: shock
domain:
  lo: [0.0]
  hi: [0.2]
  walls: {x_lo: free_slip, x_hi: free_slip}
particles:
  spacing: 2.5e-5        # 4000 TNT + 4000 water particles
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
  - {material: tnt, lo: [0.0], hi: [0.1]}
  - {material: water, lo: [0.1], hi: [0.2]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0]
time:
  end: 20.0e-6
  cfl: 0.25
output:
  interval: 1.0e-6
  diagnostics_interval: 1.0e-7
