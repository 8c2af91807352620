# Table 3 prompt level: Full CoT: room, can-be-found, found, action (Listing 4); same as full.yaml.
agent:
  variant: full
  prompt_level: full
  use_action_history: true
  use_map_image: true
