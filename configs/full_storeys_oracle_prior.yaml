# Privileged: the default full_storeys agent (learned frontier prior on) asking the `oracle`
# backend, with the value map's say in the frontier ranking switched on. Each frontier's total is
# path + predicted metres to go - value_weight_m x (V - 0.5); the oracle scores a region
# 0.5 + 0.5 x progress / max_depth (5 m), so 10 m turns a value back into metres of progress.
# The run measures what the full agent keeps of a perfect scorer (configs/full_storeys_oracle.yaml
# is the paper's ranking, value map alone).
sim:
  gps_dimensionality: 3
agent:
  variant: full
  storeys:
    storey_awareness: true
  exploration:
    value_weight_m: 10.0
vlm:
  backend: oracle
