# Bubble rising in water, the thesis's case (§3.3, Table 3.1, Figs. 3.12-3.13): a gas bubble of
# radius R = 0.025 m at (0.075, 0.05) m in a 0.15 x 0.25 m tank of water, mirror (free-slip)
# walls, gravity, no surface tension; density ratio 1000, kinematic viscosity ratio
# nu_G/nu_W = 128, Reynolds number 1000.
#   Reynolds number (our reading; the thesis does not define it): Re = sqrt(g R) R / nu_W, with
#   the radius, as the figures' time scale t sqrt(g/R) is. Re = 1000 gives nu_W = 1.2380e-5 m^2/s
#   (eta_W = 0.012380 Pa s) and nu_G = 128 nu_W = 1.5846e-3 m^2/s (eta_G = 1.5846e-3 Pa s).
#   (With the diameter, Re_D = sqrt(g 2R) 2R / nu_W = 2.83 Re.)
# Sound speed: water c0 = 15 m/s (rise speeds < 1 m/s: Mach < 0.07; rho g H/(rho c0^2) = 1 %);
# the gas has the water's P0 = c0^2 rho0/7 = 32143 Pa, so c_gas = sqrt(1.4 P0/1) = 212 m/s sets
# the time step: dt = 0.25 h/212 = 1.1e-6 s at the thesis's spacing 0.00075 m (66,667 particles,
# 270,000 steps to t sqrt(g/R) = 5.6) -- a long run; a coarse look: --set particles.spacing=0.003.
# Snapshots at t sqrt(g/R) = 2.8, 3.2, ..., 5.6: t = 0.1413, 0.1615, ..., 0.2827 s.
case: bubble_rising_2d
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [0.15, 0.25]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles:
  spacing: 0.00075
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  water:
    phase: liquid
    density: 1000
    sound_speed: 15
    gamma: 7
    background_pressure: 1000
    dynamic_viscosity: 0.012380
  gas:
    phase: gas
    density: 1
    reference_pressure: 32142.857142857143
    gamma: 1.4
    background_pressure: 1000
    dynamic_viscosity: 1.5846e-3
fill:
  - {material: water, lo: [0.0, 0.0], hi: [0.15, 0.25]}
  - {material: gas, shape: circle, centre: [0.075, 0.05], radius: 0.025}
physics:
  gravity: [0.0, -9.81]
  density: summation
  viscosity: {model: hu_adams}
  interface_sharpness: 0.08
time:
  end: 0.2827
output:
  interval: 0.020193
  diagnostics_interval: 0.002
