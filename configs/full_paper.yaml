# The paper's agent (Think, Remember, Navigate): frontiers ranked by the VLM value map alone
# (QueryValueMap, SelectExplorationWaypoint), without the learned frontier prior of the default
# full agent; the reference row of the paper's ablations (configs/presets/paper.yaml).
agent:
  variant: full
  prompt_level: full
  use_action_history: true
  use_map_image: true
  exploration:
    frontier_prior: none
