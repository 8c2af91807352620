# Table 2 "Without Chain-of-Thought": the No-CoT prompt (scores only), as the paper's numbers
# for this row equal its No-CoT row in Table 3. Same settings as prompt_none.yaml.
# The paper's agent: frontiers ranked by the VLM value map alone (the learned frontier prior
# off), so the row measures this prompt component.
agent:
  variant: full
  exploration:
    frontier_prior: none
  prompt_level: none
  use_action_history: true
  use_map_image: true
