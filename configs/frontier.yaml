# Baseline: nearest-frontier exploration, no value map, no VLM.
agent:
  variant: frontier
