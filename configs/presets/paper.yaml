# The paper's ablations (Table 2: components, Table 3: prompt levels) plus the baselines.
# `no_cot` is the No-CoT prompt, so Table 3's first row reuses it instead of a duplicate run.
# Every ablation row is the paper's agent (value map alone: full_paper.yaml) without one part;
# `full` (the default, with the learned frontier prior) is a row of the baselines table.
description: Tables 2 and 3 of "Think, Remember, Navigate" plus frontier / random baselines
runs:
  full: full.yaml
  full_paper: full_paper.yaml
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
      full_paper: Full framework (the paper's ranking)
      no_cot: Without Chain-of-Thought
      no_action_history: Without Action History
      no_obstacle_map: Without Obstacle Map
  cot:
    caption: Prompt complexity (paper Table 3)
    rows:
      no_cot: No CoT (scores only)
      prompt_basic: Basic CoT ("Best action?")
      prompt_intermediate: Intermediate CoT (scene ID)
      full_paper: Full CoT (multi-step)
  baselines:
    caption: The full agent against the exploration baselines
    rows:
      full: Full framework with the learned frontier prior (default)
      full_paper: Full framework (the paper's ranking)
      frontier: Frontier only
      random: Random walk
