# 1D TNT slab detonated from one end (Liu et al. 2003 style; docs/validation.md "TNT slab 1D").
# 0.1 m of TNT between two mirror walls, 4000 particles; a programmed burn from x = 0 at
# D = 6930 m/s. The detonation front must carry the Chapman-Jouguet pressure 21.0 GPa and travel
# at 6930 m/s; it reaches the far wall at 14.4 us, the run stops at 12 us (front at 0.083 m).
case: tnt_slab_1d
dimension: 1
stage: shock
domain:
  lo: [0.0]
  hi: [0.1]
  walls: {x_lo: free_slip, x_hi: free_slip}
particles:
  spacing: 2.5e-5        # 4000 particles
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  tnt:
    eos: jwl             # TNT: A, B, R1, R2, omega, e0, detonation_velocity (defaults shown)
    density: 1630
    A: 3.712e11
    B: 3.231e9
    R1: 4.15
    R2: 0.95
    omega: 0.30
    e0: 4.29e6
    detonation_velocity: 6930
fill:
  - {material: tnt, lo: [0.0], hi: [0.1]}
physics:
  density: continuity
  viscosity: {model: monaghan, alpha: 1.0, beta: 10.0, epsilon: 0.1}
detonation:
  mode: programmed
  point: [0.0]
time:
  end: 12.0e-6
  cfl: 0.25
output:
  interval: 2.0e-6
  diagnostics_interval: 1.0e-7
