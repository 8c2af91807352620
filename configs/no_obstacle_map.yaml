# Table 2 "Without Obstacle Map": the top-down map image is not sent to the VLM.
agent:
  variant: full
  prompt_level: full
  use_action_history: true
  use_map_image: false
