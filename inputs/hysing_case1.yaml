# Rising bubble, Hysing et al. (2009) test case 1 (Int. J. Numer. Meth. Fluids 60:1259-1288):
# rho1/rho2 = 1000/100, mu1/mu2 = 10/1, sigma = 24.5, g = 0.98, domain 1 x 2, bubble radius
# 0.25 at (0.5, 0.5); no-slip top and bottom walls, free-slip side walls; t_end = 3.
# Reference (MooNMD level 4): minimum circularity 0.9013 at t = 1.90, maximum rise velocity
# 0.2417 at t = 0.92, y_c(3) = 1.0818. Units are the benchmark's (dimensionless; SI-like).
# Sound speed: c_water = 40 (rise velocity 0.24: Mach 0.006); the gas gets the water's Tait
# pressure scale P0 = c^2 rho0 / 7 = 228571 (c_gas = 56.6). The weakly compressible error is an
# acoustic oscillation of the box riding on the rise velocity, of amplitude ~0.17/c: with c = 10
# the peak rise velocity is 7 % high at every resolution, with c = 40 1-2 % (docs/validation.md).
# Position Verlet: one force evaluation a step (the predictor-corrector gives y_c(3) within
# 0.03 % and v_max within 0.4 % of it at dx = 1/40, at 2.3 times the cost).
case: hysing_case1
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [1.0, 2.0]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: no_slip, y_hi: no_slip}
particles:
  spacing: 0.025
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  liquid:
    phase: liquid
    density: 1000
    sound_speed: 40
    gamma: 7
    background_pressure: 1000
    dynamic_viscosity: 10
  bubble:
    phase: gas
    density: 100
    reference_pressure: 228571.42857142858
    gamma: 1.4
    background_pressure: 1000
    dynamic_viscosity: 1
fill:
  - {material: liquid, lo: [0.0, 0.0], hi: [1.0, 2.0]}
  - {material: bubble, shape: circle, centre: [0.5, 0.5], radius: 0.25}
physics:
  gravity: [0.0, -0.98]
  density: summation
  viscosity: {model: hu_adams}
  interface_sharpness: 0.08
  surface_tension: 24.5
time:
  end: 3.0
  scheme: position_verlet
output:
  interval: 0.25
  diagnostics_interval: 0.01
