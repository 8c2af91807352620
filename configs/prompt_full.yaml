# Table 3 prompt level: Full CoT: room, can-be-found, found, action (Listing 4); same as full.yaml.
# The paper's agent: frontiers ranked by the VLM value map alone (the learned frontier prior
# off), so the row measures this prompt component.
agent:
  variant: full
  exploration:
    frontier_prior: none
  prompt_level: full
  use_action_history: true
  use_map_image: true
