# Baseline: random walk with collision avoidance.
agent:
  variant: random
