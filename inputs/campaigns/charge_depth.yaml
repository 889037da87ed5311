# The example campaign (docs/campaigns.md): 10, 35 and 55 g of TNT at 2.5, 3.5 and 5 m, each
# run the CI-sized explosion of inputs/tnt55g_ci.yaml (shock stage, transition, bubble stage to
# t = 0.08 s) with its charge mass and centre changed: 9 runs.
#   uwx-campaign inputs/campaigns/charge_depth.yaml --dry-run     # the runs, their sizes
#   uwx-campaign inputs/campaigns/charge_depth.yaml --local 2     # here, two at a time
#   uwx-campaign inputs/campaigns/charge_depth.yaml --slurm       # on a cluster (slurm: below)
#   uwx-campaign collect out/campaigns/charge_depth               # campaign.csv and the plots
# The 10 g bubble (Rmax ~0.31 m) gets half the spacing (0.09375 m, 3.3 spacings across Rmax as
# 55 g has 2.8 at 0.1875 m; the lattice still fits the base case's blocks): the spacing varies
# with the mass (a zip group), the depth across both.
campaign: charge_depth
base: ../tnt55g_ci.yaml
parameters:
  charge.mass: [0.010, 0.035, 0.055]
  particles.spacing: [0.09375, 0.1875, 0.1875]
  # 2.5, 3.5 and 5 m below the water's top (y = 6.9375 m); the bubble sits on the symmetry
  # planes x = 0 and z = 0 as in the base case.
  charge.centre: [[0.0, 4.4375, 0.0], [0.0, 3.4375, 0.0], [0.0, 1.9375, 0.0]]
zip: [[charge.mass, particles.spacing]]
ranks: 1
slurm:
  time: "00:30:00"        # one job; a longer run is requeued and continues
  signal_seconds: 120     # SIGUSR1 two minutes before the limit: uwx checkpoints
  launcher: srun
