# Storey awareness on two-storey houses (Benchmark v2): the full agent with and without one map
# per storey, and the frontier baseline with it. All three configs set the 3-D GPS themselves
# (sim.gps_dimensionality: 3), so the ablation changes only the agent's use of it:
#   objnav-bench ablate --preset storeys --split val --out runs/storeys
description: full agent with and without storey awareness, and the frontier baseline
runs:
  full_storeys: full_storeys.yaml
  full_no_storeys: full_no_storeys.yaml
  frontier_storeys: frontier_storeys.yaml
tables:
  storeys:
    caption: Storey awareness (one map per storey, switched by the 3-D GPS elevation)
    rows:
      full_storeys: Full framework, per-storey maps
      full_no_storeys: Full framework, one map for all floors
      frontier_storeys: Frontier only, per-storey maps
