# The reference results: the default full agent and the two exploration baselines.
description: full agent vs frontier-only vs random walk
runs:
  full: full.yaml
  frontier: frontier.yaml
  random: random.yaml
tables:
  baselines:
    caption: The full agent against the exploration baselines
    rows:
      full: Full framework
      frontier: Frontier only
      random: Random walk
