# Table 2 "Without Action History": the last-10-actions block is left out of the prompt.
agent:
  variant: full
  prompt_level: full
  use_action_history: false
  use_map_image: true
