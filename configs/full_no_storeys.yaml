# Ablation of storey awareness: the same sensors as full_storeys (3-D GPS), but the agent
# ignores z and maps every floor into one grid (stairs are still classified from depth).
# The 3-D GPS is set here (sim.gps_dimensionality: 3); no override is needed.
sim:
  gps_dimensionality: 3
agent:
  variant: full
  storeys:
    storey_awareness: false
