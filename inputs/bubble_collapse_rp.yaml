# Bubble collapse against Rayleigh-Plesset (docs/validation.md): the thesis's
# CASE 1 bubble (§3.4-3.5: P0 = 80.330 MPa, R0 = 0.0446498 m at the transition, depth 3.5 m)
# started, as the thesis's bubble stage is (§2.6), at its maximum radius at rest:
#   Rmax  = 0.564057 m (uwx-rp --P0 80.330e6 --R0 0.0446498 --depth 3.5; the thesis: 0.5640)
#   P_Rmax = P0 (R0/Rmax)^3.75 = 5946.2 Pa (thesis eq. 2.43)
#   P_ref = P_atm + rho g D = 101325 + 1000 * 9.81 * 3.5 = 135660 Pa
# The same state in Rayleigh-Plesset: uwx-rp --P0 5946.2 --R0 0.564057 --depth 3.5 gives the
# first minimum at t = 0.046325 s (R_min = 0.04465 m, |R'|max = 132 m/s) and the rebound to
# Rmax at 0.09265 s.
# Model: one octant (the centre at the origin; free-slip mirror walls on the three symmetry planes
# x, y, z = 0, so R = (3 * 8 V / (4 pi))^(1/3) from bubble.csv's volume V). No gravity. Water
# fills [0, 2.88]^3 m (5.1 Rmax); outside it, up to 3.24 m, an "ambient" layer of soft water
# (c = 10 m/s, background P_ref, impedance 1/150 of the water's) stands for the far field at
# constant pressure, closed by free-slip walls: the water is weakly compressible, so a rigid box
# would hold the collapse back (the water would have to expand by 0.4 %: rho c0^2 * 0.004 = 9 MPa),
# and a free surface needs continuity density, which the two-phase solver does not use. The
# layer's compression by the bubble's 0.094 m^3 raises its pressure by ~1 kPa.
# A constant pressure at a finite distance shortens the collapse: RP in an incompressible shell
# with p = P_ref at R_o gives t_min 8.4 % (R_o = 5 Rmax), 5.2 % (8 Rmax) shorter; the octant
# cube acts like R_o ~ 0.66 * 5.76 m = 6.7 Rmax: t_min = 0.04345 s (-6.2 %).
# The liquid starts in the pressure field of the bubble at rest, p = P_ref + (P_Rmax - P_ref)
# Rmax/r (fill liquid_pressure: rayleigh), the gas at its absolute P_Rmax (inner_pressure:
# absolute; without gravity the same as equilibrium): the pressure is continuous at the interface.
# Water: modified Tait (eq. 2.42) with background P_ref; c0 = 1500 m/s >= 10x the largest flow
# speed (RP: 132 m/s at the wall just before the minimum; SPH at dx = 0.18 m: 150 m/s). The
# thesis gives no sound speed for its bubble stage. With c0 = 1500 the water is as compressible
# as real water: compare the rebound with Keller-Miksis (c = 1500: Rmax 0.507 m).
# Gas: the polytropic law p = P_Rmax (rho/rho0)^1.25 (thesis eq. 2.43; docs/theory.md "Bubble-stage
# equations of state"), density 10 (with the thesis's 1, R(t) is noisy: 1 % below RP at 2 ms, 2.5 %
# at 10 ms, dx = 0.12 m, c0 = 300 m/s, where 10 follows RP to 0.3 %; the gas is still 1/100 of the
# water's density and its sound speed, 27 m/s, crosses the bubble in 21 ms). The thesis's Tait form
# (2.45), P_Rmax [(rho/rho0)^1.25 - 1], is
#   gas: {phase: gas, density: 10, eos: tait, reference_pressure: 5946.2, gamma: 1.25}
# physics.momentum_reference_pressure stays 0: with P_ref subtracted the gas sits at
# p - P_ref = -130 kPa, in tension, and the tensile instability lets the water through the gas
# within 5 ms (the bubble then stalls at 0.56 Rmax); with mirror walls all round there is no
# free surface that would need it. Interface sharpness force off: it is a repulsion ~ |p|, an
# extra pressure against the collapse that RP does not have, and not needed here.
# Resolutions: spacing 0.12 (about 2 min on 2 ranks), --set particles.spacing=0.18 (CI, 1 min),
# 0.09 (46,656 particles, 8 min) or 0.06 (157,464, 25 min with time.scheme=position_verlet); the
# block edges are multiples of these. The rebound is not resolved (docs/validation.md).
case: bubble_collapse_rp
dimension: 3
domain:
  lo: [0.0, 0.0, 0.0]
  hi: [3.24, 3.24, 3.24]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip,
          z_lo: free_slip, z_hi: free_slip}
particles:
  spacing: 0.12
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
fill:
  - {material: water, lo: [0.0, 0.0, 0.0], hi: [2.88, 2.88, 2.88]}
  - {material: ambient, lo: [2.88, 0.0, 0.0], hi: [3.24, 3.24, 3.24]}
  - {material: ambient, lo: [0.0, 2.88, 0.0], hi: [2.88, 3.24, 3.24]}
  - {material: ambient, lo: [0.0, 0.0, 2.88], hi: [2.88, 2.88, 3.24]}
  - {material: gas, shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.564057,
     inner_pressure: absolute, liquid_pressure: rayleigh}
physics:
  gravity: [0.0, 0.0, 0.0]
  density: summation
  viscosity: {model: monaghan, alpha: 0.02}
  interface_sharpness: 0.0
time:
  end: 0.1
  cfl: 0.25   # 0.4, fine for the explosion runs, blows up here (docs/validation.md "Bubble pulsation")
output:
  interval: 0.1
  diagnostics_interval: 0.0005
  bubble: true
