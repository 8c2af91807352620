# Table 2 "Without Obstacle Map": the top-down map image is not sent to the VLM.
# The paper's agent: frontiers ranked by the VLM value map alone (the learned frontier prior
# off), so the row measures this prompt component.
agent:
  variant: full
  exploration:
    frontier_prior: none
  prompt_level: full
  use_action_history: true
  use_map_image: false
