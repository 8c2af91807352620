# Table 3 prompt level: Basic CoT: "best action?" (Listing 2).
agent:
  variant: full
  prompt_level: basic
  use_action_history: true
  use_map_image: true
