case: t
dimension: 2
domain: {lo: [0, 0], hi: [1, 1]}
particles: {spacing: 0.05}
materials:
  ? [a, b]
  : {density: 1}
