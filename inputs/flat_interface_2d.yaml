# Flat interface under gravity: a closed 0.1 x 0.1 m tank (free-slip mirror walls on all four
# faces), water (1000 kg/m^3) below y = 0.05 m, gas (1 kg/m^3, density ratio 1000 as in the
# thesis §3.3) above, g = 9.81 m/s^2, no surface tension; both at rest and hydrostatic at t = 0
# (each block from its own top: the water's pressure at the interface omits the gas column's
# rho_g g H_g = 0.49 Pa, 0.1 % of rho_w g H_w). The interface must stay flat, the fluids at
# rest, and no particle may cross to the other side (tests/validation/flat_interface_test.cpp).
# Sound speed: water c0 = 10 m/s (sqrt(g H_w) = 0.70 m/s; rho g H_w/(rho c0^2) = 0.5 %); the
# gas has the water's P0 = c0^2 rho0/7 = 14,286 Pa, gamma 1.4 and the same background pressure,
# so c_gas = sqrt(1.4 P0/1) = 141 m/s sets dt = 0.25 h/c_gas = 5.3e-6 s at dx = 2.5 mm.
# Acoustic crossing of the water: H_w/c0 = 5 ms; of the gas: H_g/c_gas = 0.35 ms. t_end = 0.02 s
# is four water crossings (3,800 steps); the lowest sloshing mode (wavelength 0.2 m) has the
# period 0.37 s, about 70,000 steps, out of reach of a short run.
case: flat_interface_2d
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [0.1, 0.1]
  walls: {x_lo: free_slip, x_hi: free_slip, y_lo: free_slip, y_hi: free_slip}
particles:
  spacing: 0.0025
  kernel: gaussian
  h_over_spacing: 1.2
materials:
  water:
    phase: liquid
    density: 1000
    sound_speed: 10
    gamma: 7
    background_pressure: 1000
    dynamic_viscosity: 1.0e-3
  gas:
    phase: gas
    density: 1
    reference_pressure: 14285.714285714286
    gamma: 1.4
    background_pressure: 1000
    dynamic_viscosity: 1.8e-5
fill:
  - {material: water, lo: [0.0, 0.0], hi: [0.1, 0.05], initial_pressure: hydrostatic}
  - {material: gas, lo: [0.0, 0.05], hi: [0.1, 0.1], initial_pressure: hydrostatic}
physics:
  gravity: [0.0, -9.81]
  density: summation
  viscosity: {model: hu_adams}
  interface_sharpness: 0.08
time:
  end: 0.02
output:
  interval: 0.005
