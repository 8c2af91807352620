# The paper's full framework: Full CoT prompt, action history, top-down map image (Table 2).
agent:
  variant: full
  prompt_level: full
  use_action_history: true
  use_map_image: true
