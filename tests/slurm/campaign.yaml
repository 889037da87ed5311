# The Slurm test's campaign (tests/slurm/slurm_campaign.sh): four CI-sized explosion runs of
# inputs/tnt55g_ci.yaml (35 and 55 g at 3.5 and 5 m), one rank each, each longer than the
# one-minute job limit's warning, so that every run is requeued at least once.
campaign: slurm_test
base: ../../inputs/tnt55g_ci.yaml
parameters:
  charge.mass: [0.035, 0.055]
  charge.centre: [[0.0, 3.4375, 0.0], [0.0, 1.9375, 0.0]]   # 3.5 and 5 m below the top
ranks: 1
slurm:
  time: "1"               # minutes: Slurm's smallest limit
  signal_seconds: 50      # SIGUSR1 10-40 s into each job (Slurm sends it up to 30 s late)
  launcher: direct
