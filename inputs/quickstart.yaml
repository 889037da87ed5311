# Quick start: a coarse 2D dam break (thesis §3.1, Fig. 3.1): a water column a = 0.5 m wide and 2a = 1.0 m high at the
# left of a tank, released at t = 0 under gravity. Reference: Martin & Moyce 1952 (n^2 = 2),
# surge front Z = x/a against T = t sqrt(2g/a). The tank is 2.5 m = 5a long, so the front reaches
# the far wall only after Z = 4 (T ~ 3.3, t ~ 0.53 s).
case: quickstart
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [2.5, 1.5]          # m
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles:
  spacing: 0.02           # m -> 25 x 50 = 1,250 particles
  kernel: gaussian        # renormalised Gaussian, support 3h (thesis eq. 2.19)
  h_over_spacing: 1.2
materials:
  water:
    density: 1000         # kg/m^3
    sound_speed: 50       # m/s, > 10 x sqrt(2 g H) = 44 m/s
    gamma: 7
    dynamic_viscosity: 1.0e-3   # Pa s (only used by the hu_adams model)
fill:
  - {material: water, lo: [0.0, 0.0], hi: [0.5, 1.0], initial_pressure: hydrostatic}
physics:
  gravity: [0.0, -9.81]   # m/s^2
  density: continuity
  viscosity: {model: monaghan, alpha: 0.02, beta: 0.0, epsilon: 0.01}
time:
  end: 0.6                # s (T = t sqrt(2g/a) = 3.76)
  cfl: 0.25
output:
  interval: 0.05          # s between field files
  diagnostics_interval: 0.005
  dam_front: true         # front.csv: t, front, height
gauges:                   # gauges.csv: t and the pressure [Pa] at each point
  - {name: column_base, x: [0.02, 0.02]}   # under the column: rho g 2a ~ 9.6 kPa at t = 0
  - {name: far_wall, x: [2.48, 0.04]}      # where the surge hits the far wall (t ~ 0.5 s)
