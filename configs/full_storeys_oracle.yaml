# Privileged: the full_storeys agent asking the `oracle` backend, which scores each image region
# by the true geodesic progress towards the goal (vlm.oracle_noise mixes in seeded noise). The
# scores go through the parser, the value map and the frontier selection like a real VLM's;
# the learned frontier prior is off, so the ranking is the paper's (value map alone) and the
# run measures what the value-map machinery carries of a perfect scorer.
sim:
  gps_dimensionality: 3
agent:
  variant: full
  storey_awareness: true
  exploration:
    frontier_prior: none
vlm:
  backend: oracle
