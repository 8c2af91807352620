# Table 3 prompt level: Intermediate CoT: scene identification first (Listing 3).
agent:
  variant: full
  prompt_level: intermediate
  use_action_history: true
  use_map_image: true
