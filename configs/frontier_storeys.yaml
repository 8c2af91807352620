# The nearest-frontier baseline with the same storey awareness and sensors as full_storeys
# (3-D GPS), so the paired full - frontier difference on two-storey houses compares
# exploration only.
# The 3-D GPS is set here (sim.gps_dimensionality: 3); no override is needed.
sim:
  gps_dimensionality: 3
agent:
  variant: frontier
  storeys:
    storey_awareness: true
