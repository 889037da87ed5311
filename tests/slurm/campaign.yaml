# The Slurm test's campaign (tests/slurm/slurm_campaign.sh): four CI-sized explosion runs of
# inputs/tnt55g_ci.yaml (35 and 55 g at 3.5 and 5 m, to t = 0.09 s), one rank each, each
# longer (~42 s here, at a Courant number of 0.15 for 1.7 times the steps: at the case's 0.25
# a run took 25 s) than the time to the one-minute limit's warning, so that every run is
# requeued at least once. The warning is due 2 s into a job; Slurm looks at the limits every
# 30 s, so it comes 2 to 32 s in (a task that starts on a requeue: 30 s in).
campaign: slurm_test
base: ../../inputs/tnt55g_ci.yaml
parameters:
  charge.mass: [0.035, 0.055]
  charge.centre: [[0.0, 3.4375, 0.0], [0.0, 1.9375, 0.0]]   # 3.5 and 5 m below the top
  time.end: 0.09
  time.cfl: 0.15
ranks: 1
slurm:
  time: "1"               # minutes: Slurm's smallest limit
  signal_seconds: 58      # SIGUSR1 2-32 s into each job
  launcher: direct
