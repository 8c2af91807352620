# Semantic headroom: how much SPL a perfect scorer would give the full agent, and how much of
# it survives as the scorer gets worse. The full agent with the privileged `oracle` backend at
# five noise levels (vlm.oracle_noise: 0 = the true geodesic progress, 1 = seeded noise only),
# ranking by the paper's value map alone; the default full agent (learned frontier prior) with the
# oracle's values in its ranking; the nearest-frontier baseline and the oracle_ranked ceiling:
#   objnav-bench ablate --preset headroom --split val --out runs/headroom agent.detector=gt_noisy
description: SPL against scorer quality, between the frontier baseline and oracle_ranked
runs:
  frontier_storeys: frontier_storeys.yaml
  oracle_ranked: oracle_ranked_storeys.yaml
  oracle_noise_0: full_storeys_oracle.yaml
  oracle_noise_25: full_storeys_oracle.yaml
  oracle_noise_50: full_storeys_oracle.yaml
  oracle_noise_75: full_storeys_oracle.yaml
  oracle_noise_100: full_storeys_oracle.yaml
  oracle_prior: full_storeys_oracle_prior.yaml
overrides:
  oracle_noise_0: [vlm.oracle_noise=0.0]
  oracle_noise_25: [vlm.oracle_noise=0.25]
  oracle_noise_50: [vlm.oracle_noise=0.5]
  oracle_noise_75: [vlm.oracle_noise=0.75]
  oracle_noise_100: [vlm.oracle_noise=1.0]
tables:
  headroom:
    caption: Semantic headroom (privileged rows read ground truth)
    rows:
      frontier_storeys: Frontier only, per-storey maps
      oracle_noise_0: Full framework, oracle scorer, noise 0
      oracle_noise_25: Full framework, oracle scorer, noise 0.25
      oracle_noise_50: Full framework, oracle scorer, noise 0.5
      oracle_noise_75: Full framework, oracle scorer, noise 0.75
      oracle_noise_100: Full framework, oracle scorer, noise 1
      oracle_prior: Full framework with the frontier prior, oracle scorer, noise 0
      oracle_ranked: Frontier ranked by the true geodesic (oracle_ranked)
plots:
  - file: headroom.png
    title: SPL against scorer quality
    x: vlm.oracle_noise
    x_label: "vlm.oracle_noise (0: true geodesic progress, 1: noise only)"
    curve_label: Full framework, --vlm oracle (SPL, 95% CI)
    curve: [oracle_noise_0, oracle_noise_25, oracle_noise_50, oracle_noise_75, oracle_noise_100]
    lines: [frontier_storeys, oracle_prior, oracle_ranked]
