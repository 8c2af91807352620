# Privileged ceiling: the frontier_storeys agent whose frontier choice minimises the path to the
# frontier plus the TRUE geodesic from it to the nearest goal view point (the bench passes that
# cost in; perception, leads and goal approach are the frontier agent's). Not an agent: tables
# mark it privileged.
sim:
  gps_dimensionality: 3
agent:
  variant: oracle_ranked
  storey_awareness: true
