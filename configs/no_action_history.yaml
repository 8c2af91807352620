# Table 2 "Without Action History": the last-10-actions block is left out of the prompt.
# The paper's agent: frontiers ranked by the VLM value map alone (the learned frontier prior
# off), so the row measures this prompt component.
agent:
  variant: full
  exploration:
    frontier_prior: none
  prompt_level: full
  use_action_history: false
  use_map_image: true
