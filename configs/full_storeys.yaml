# The full agent on two-storey houses with the 3-D GPS (x, y and z): one map per storey,
# stairs from depth, unexplored stairs as frontiers (docs/agent.md, Storeys).
# The 3-D GPS is set here (sim.gps_dimensionality: 3); no override is needed.
sim:
  gps_dimensionality: 3
agent:
  variant: full
  storeys:
    storey_awareness: true
