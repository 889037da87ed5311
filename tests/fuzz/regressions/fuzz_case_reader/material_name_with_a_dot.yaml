case: tiny
dimension: 2
domain:
  lo: [0.0, 0.0]
  hi: [1.0, 1.0]
particles:
  spacing: 0.05
  kernel: gaussian
materials:
 materials.gravity water:
    density: 1000
    sound_speed: 20
    c¿lour: 1
fill:
  - {material: water, lo: [0.0, 0.0], hi: [0.5, 0.5]}
physics:
  gravity: [0.0, -9.81]
time:
  end: 0.01
  cfl: 0.25
output:
  interval: 0.005
