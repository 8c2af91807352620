# Table 3 prompt level: No CoT: scores only (Listing 1).
agent:
  variant: full
  prompt_level: none
  use_action_history: true
  use_map_image: true
