# The paper's ablations (Table 2: components, Table 3: prompt levels) plus the baselines.
# `no_cot` is the No-CoT prompt, so Table 3's first row reuses it instead of a duplicate run.
description: Tables 2 and 3 of "Think, Remember, Navigate" plus frontier / random baselines
runs:
  full: full.yaml
  no_cot: no_cot.yaml
  no_action_history: no_action_history.yaml
  no_obstacle_map: no_obstacle_map.yaml
  prompt_basic: prompt_basic.yaml
  prompt_intermediate: prompt_intermediate.yaml
  frontier: frontier.yaml
  random: random.yaml
tables:
  ablation:
    caption: Each row removes one component (paper Table 2)
    rows:
      full: Full framework
      no_cot: Without Chain-of-Thought
      no_action_history: Without Action History
      no_obstacle_map: Without Obstacle Map
  cot:
    caption: Prompt complexity (paper Table 3)
    rows:
      no_cot: No CoT (scores only)
      prompt_basic: Basic CoT ("Best action?")
      prompt_intermediate: Intermediate CoT (scene ID)
      full: Full CoT (multi-step)
  baselines:
    caption: The full agent against the exploration baselines
    rows:
      full: Full framework
      frontier: Frontier only
      random: Random walk
