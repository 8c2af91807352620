# Table 3 prompt level: Intermediate CoT: scene identification first (Listing 3).
# The paper's agent: frontiers ranked by the VLM value map alone (the learned frontier prior
# off), so the row measures this prompt component.
agent:
  variant: full
  exploration:
    frontier_prior: none
  prompt_level: intermediate
  use_action_history: true
  use_map_image: true
