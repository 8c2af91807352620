# Realistic LLaVA-1.6-style responses to the four prompts, with the answer a careful human
# reads from each. Styles are modelled on the paper's own quoted outputs (Figure "qualitative",
# the commented-out response example) and on typical LLaVA/Mistral formatting habits.
# expected.scores: the four scores in [0, 1] after the documented scale rule and fallback.
# Keys left out of `expected` are not checked.
- id: paper_full_cot_bathroom
  style: paper Full-CoT figure, plain labels, short-form scores
  text: |
    Part of the House: Bathroom
    Can a TV be Found Here?: No
    Recommended Action: Go forward
    Reasoning: The most logical next action for the robot is to continue moving forward to exit the bathroom.
    Scores: F:0.8, B:0.2, L:0.0, R:0.0
  expected:
    room_type: bathroom
    can_be_found: false
    recommended_action: forward
    scores: {forward: 0.8, backward: 0.2, turn_left: 0.0, turn_right: 0.0}
    ok: true
    fallback_used: false
    contradiction: false

- id: paper_no_cot_prose
  style: paper No-CoT figure, prose then short-form scores
  text: |
    It appears that the TV is located to the right of the cabinet. Therefore, the best action for the robot to take is to turn right.
    Scores: F:0.0, B:0.0, L:0.0, R:1.0
  expected:
    recommended_action: turn_right
    scores: {forward: 0.0, backward: 0.0, turn_left: 0.0, turn_right: 1.0}
    ok: true
    fallback_used: false

- id: paper_no_cot_forward
  style: paper No-CoT figure, prose mentioning left but recommending forward
  text: |
    It appears that the robot is already in the room where the TV is located. The TV is visible in the background, to the left of the image. To reach the TV, the robot should go forward.
    Scores: F:1.0, B:0.0, L:0.0, R:0.0
  expected:
    recommended_action: forward
    scores: {forward: 1.0, backward: 0.0, turn_left: 0.0, turn_right: 0.0}
    ok: true

- id: paper_response_example
  style: numbered fields, indented reasoning bullets, explanation repeating a number
  text: |
    1. Part of the House: Living room
        - Reasoning: The image shows a living room area with a large mirror on the wall, which is a common feature in living rooms. The presence of a mirror suggests that the room is designed for socializing and relaxation.

    2. Can a TV Be Found Here?: Yes
        - Reasoning: TVs are commonly found in living rooms, as they are used for entertainment purposes. The mirror's presence further supports this being a leisure space.

    3. Have You Found the TV?: No
        - Reasoning: The image does not show a television, so it has not been found yet.

    4. Recommended Action: Go forward
        - Reasoning: The robot should move forward as there is a higher likelihood of finding a television in this living room area.

    5. Probability Scores for Each Action:
        - Go forward: 0.8
        - Go backward: 0.2
        - Turn right: 0.1
        - Turn left: 0.1
        - Explanation: The probability of finding a television by moving forward is highest (0.8).
  expected:
    room_type: living room
    can_be_found: true
    found: false
    recommended_action: forward
    scores: {forward: 0.8, backward: 0.2, turn_left: 0.1, turn_right: 0.1}
    ok: true
    fallback_used: false

- id: full_cot_markdown_bold
  style: exactly the requested Full-CoT structure with **bold** labels
  text: |
    1. **Part of the House**: Bedroom
    - Reasoning: There is a bed with pillows and a nightstand with a lamp, which are typical of a bedroom.
    2. **Can a chair Be Found Here?**: Yes
    - Reasoning: Bedrooms often have a chair next to a desk or a dresser.
    3. **Have You Found the chair?**: No
    4. **Recommended Action**: Turn left
    - Reasoning: The left side of the room is not visible yet and may contain a desk with a chair.
    5. **Probability Scores for Each Action**:
    - Go forward: 0.30
    - Go backward: 0.05
    - Turn right: 0.15
    - Turn left: 0.50
  expected:
    room_type: bedroom
    can_be_found: true
    found: false
    recommended_action: turn_left
    scores: {forward: 0.30, backward: 0.05, turn_left: 0.50, turn_right: 0.15}
    ok: true
    contradiction: false

- id: bold_colon_inside
  style: bold with the colon inside (**Label:**), star bullets
  text: |
    **Part of the House:** Kitchen
    * **Reasoning:** I can see a refrigerator, a stove and kitchen cabinets.

    **Can a sofa Be Found Here?:** No
    * **Reasoning:** Sofas are usually found in living rooms rather than kitchens.

    **Have You Found the sofa?:** No

    **Recommended Action:** Go backward
    * **Reasoning:** Since there is no sofa in the kitchen, the robot should leave and explore other rooms.

    **Probability Scores for Each Action:**
    * Go forward: 0.10
    * Go backward: 0.60
    * Turn right: 0.15
    * Turn left: 0.15
  expected:
    room_type: kitchen
    can_be_found: false
    found: false
    recommended_action: backward
    scores: {forward: 0.10, backward: 0.60, turn_left: 0.15, turn_right: 0.15}
    ok: true

- id: headings_and_star_bullets
  style: markdown headings, star bullets, bold action names
  text: |
    ### Part of the House
    Living room

    ### Can a plant Be Found Here?
    Yes, living rooms often have potted plants near windows.

    ### Have You Found the plant?
    No

    ### Recommended Action
    Turn right

    ### Probability Scores
    * **Go forward**: 0.25
    * **Go backward**: 0.05
    * **Turn right**: 0.55
    * **Turn left**: 0.15
  expected:
    recommended_action: turn_right
    scores: {forward: 0.25, backward: 0.05, turn_left: 0.15, turn_right: 0.55}
    ok: true

- id: percents
  style: scores as percentages
  text: |
    1. Part of the House: Corridor
    2. Can a toilet Be Found Here?: No
    3. Have You Found the toilet?: No
    4. Recommended Action: Go forward
    5. Probability Scores for Each Action:
    - Go forward: 70%
    - Go backward: 5%
    - Turn right: 15%
    - Turn left: 10%
  expected:
    room_type: corridor
    can_be_found: false
    scores: {forward: 0.70, backward: 0.05, turn_left: 0.10, turn_right: 0.15}
    ok: true

- id: out_of_ten_fraction
  style: 0-10 scale written as a/10
  text: |
    Recommended Action: Turn left
    Probability Scores:
    - Go forward: 3/10
    - Go backward: 1/10
    - Turn right: 2/10
    - Turn left: 6/10
  expected:
    recommended_action: turn_left
    scores: {forward: 0.3, backward: 0.1, turn_left: 0.6, turn_right: 0.2}
    ok: true

- id: zero_to_ten_integers
  style: 0-10 scale as bare integers
  text: |
    Based on the image, I am in a hallway. I rate each action from 0 to 10.
    Go forward: 8
    Go backward: 1
    Turn right: 3
    Turn left: 2
  expected:
    room_type: corridor
    scores: {forward: 0.8, backward: 0.1, turn_left: 0.2, turn_right: 0.3}
    ok: true

- id: zero_to_hundred_integers
  style: 0-100 scale without percent signs
  text: |
    Probability Scores for Each Action:
    - Go forward: 60
    - Go backward: 10
    - Turn right: 20
    - Turn left: 10
  expected:
    scores: {forward: 0.6, backward: 0.1, turn_left: 0.1, turn_right: 0.2}
    ok: true

- id: fields_reordered
  style: scores first, then the judgements, in a different order
  text: |
    Probability Scores for Each Action:
    - Turn left: 0.05
    - Turn right: 0.65
    - Go backward: 0.10
    - Go forward: 0.20

    Recommended Action: Turn right
    Have You Found the bed?: No
    Part of the House: Living room
    Can a bed Be Found Here?: No
  expected:
    room_type: living room
    can_be_found: false
    found: false
    recommended_action: turn_right
    scores: {forward: 0.20, backward: 0.10, turn_left: 0.05, turn_right: 0.65}
    ok: true

- id: all_caps
  style: upper-case labels and actions
  text: |
    PART OF THE HOUSE: BATHROOM
    CAN A TOILET BE FOUND HERE?: YES
    HAVE YOU FOUND THE TOILET?: YES
    RECOMMENDED ACTION: GO FORWARD
    PROBABILITY SCORES FOR EACH ACTION:
    - GO FORWARD: 0.90
    - GO BACKWARD: 0.00
    - TURN RIGHT: 0.05
    - TURN LEFT: 0.05
  expected:
    room_type: bathroom
    can_be_found: true
    found: true
    recommended_action: forward
    scores: {forward: 0.90, backward: 0.0, turn_left: 0.05, turn_right: 0.05}
    ok: true

- id: all_lower
  style: lower-case everything, no numbering
  text: |
    part of the house: bedroom
    can a bed be found here?: yes
    have you found the bed?: yes
    recommended action: go forward
    go forward: 0.95
    go backward: 0.0
    turn right: 0.05
    turn left: 0.0
  expected:
    room_type: bedroom
    found: true
    recommended_action: forward
    scores: {forward: 0.95, backward: 0.0, turn_left: 0.0, turn_right: 0.05}
    ok: true

- id: json_object
  style: JSON object with snake_case keys
  text: |
    ```json
    {"room": "kitchen", "can_be_found": "no", "found": "no", "recommended_action": "turn_left",
     "scores": {"forward": 0.2, "backward": 0.3, "turn_left": 0.4, "turn_right": 0.1}}
    ```
  expected:
    room_type: kitchen
    scores: {forward: 0.2, backward: 0.3, turn_left: 0.4, turn_right: 0.1}
    ok: true

- id: markdown_table
  style: markdown table of actions and scores
  text: |
    The robot appears to be in a dining room with a table and several chairs.

    | Action | Score |
    |---|---|
    | Go forward | 0.45 |
    | Go backward | 0.05 |
    | Turn right | 0.20 |
    | Turn left | 0.30 |
  expected:
    room_type: dining room
    scores: {forward: 0.45, backward: 0.05, turn_left: 0.30, turn_right: 0.20}
    ok: true

- id: contradiction
  style: recommended action disagrees with the scores
  text: |
    1. **Part of the House**: Living room
    2. **Can a TV Be Found Here?**: Yes
    3. **Have You Found the TV?**: No
    4. **Recommended Action**: Turn left
    - Reasoning: The left side of the room has a cabinet that might hold a TV.
    5. **Probability Scores for Each Action**:
    - Go forward: 0.70
    - Go backward: 0.00
    - Turn right: 0.10
    - Turn left: 0.20
  expected:
    recommended_action: turn_left
    scores: {forward: 0.70, backward: 0.0, turn_left: 0.20, turn_right: 0.10}
    ok: true
    contradiction: true

- id: no_scores_recommended_only
  style: model ignored the scores section (fallback from the recommended action)
  text: |
    1. Part of the House: Corridor
    - Reasoning: A long narrow space with doors on both sides.
    2. Can a bed Be Found Here?: No
    3. Have You Found the bed?: No
    4. Recommended Action: Go forward
    - Reasoning: Continue down the corridor to reach a bedroom.
  expected:
    room_type: corridor
    can_be_found: false
    recommended_action: forward
    scores: {forward: 0.7, backward: 0.1, turn_left: 0.1, turn_right: 0.1}
    ok: false
    fallback_used: true

- id: no_scores_no_action
  style: pure description, nothing usable (uniform fallback)
  text: |
    The image shows a white wall with a painting and a wooden floor. There is not enough information to determine the location of the object.
  expected:
    scores: {forward: 0.25, backward: 0.25, turn_left: 0.25, turn_right: 0.25}
    ok: false
    fallback_used: true

- id: partial_scores
  style: zero-score actions left out
  text: |
    Recommended Action: Go forward
    Probability Scores:
    - Go forward: 0.85
    - Turn left: 0.15
  expected:
    scores: {forward: 0.85, backward: 0.0, turn_left: 0.15, turn_right: 0.0}
    ok: true
    fallback_used: true

- id: one_line_scores
  style: all scores on one line, comma separated
  text: |
    Part of the House: Office. Recommended Action: Turn right. Probability Scores: Go forward: 0.3, Go backward: 0.1, Turn right: 0.5, Turn left: 0.1.
  expected:
    room_type: office
    recommended_action: turn_right
    scores: {forward: 0.3, backward: 0.1, turn_left: 0.1, turn_right: 0.5}
    ok: true

- id: score_word_between
  style: label, dash, the word Score, then the value
  text: |
    Probability Scores for Each Action:
    - Go forward - Score: 0.65
    - Go backward - Score: 0.05
    - Turn right - Score: 0.20
    - Turn left - Score: 0.10
  expected:
    scores: {forward: 0.65, backward: 0.05, turn_left: 0.10, turn_right: 0.20}
    ok: true

- id: bracketed_values
  style: values left inside the template's brackets
  text: |
    1. **Part of the House**: [Living room]
    2. **Can a sofa Be Found Here?**: [Yes]
    3. **Have You Found the sofa?**: [Yes]
    4. **Recommended Action**: [Go forward]
    5. **Probability Scores for Each Action**:
    - Go forward: [0.90]
    - Go backward: [0.00]
    - Turn right: [0.05]
    - Turn left: [0.05]
  expected:
    room_type: living room
    can_be_found: true
    found: true
    recommended_action: forward
    scores: {forward: 0.90, backward: 0.0, turn_left: 0.05, turn_right: 0.05}
    ok: true

- id: intermediate_cot_format
  style: Intermediate-CoT response structure (area type, likelihood)
  text: |
    1. Area Type: Hallway leading to a kitchen
    2. Target Likelihood in Area: Low - Reasoning: Beds are not found in hallways or kitchens.
    3. Recommended Action: Turn right
    4. Probability Scores for Each Action:
       - Go forward: 0.2
       - Go backward: 0.2
       - Turn right: 0.5
       - Turn left: 0.1
  expected:
    room_type: corridor
    can_be_found: false
    recommended_action: turn_right
    scores: {forward: 0.2, backward: 0.2, turn_left: 0.1, turn_right: 0.5}
    ok: true

- id: basic_cot_format
  style: Basic-CoT response structure (best action)
  text: |
    1. Best Action: Turn left
    2. Probability Scores:
       - Go forward: 0.25
       - Go backward: 0.05
       - Turn right: 0.10
       - Turn left: 0.60
  expected:
    recommended_action: turn_left
    scores: {forward: 0.25, backward: 0.05, turn_left: 0.60, turn_right: 0.10}
    ok: true
    contradiction: false

- id: template_echo_then_answer
  style: model repeats the template placeholders before answering
  text: |
    Sure! Following the format:
    5. Provide a probability score for each possible action in the following format:
    - Go forward: [Score]
    - Go backward: [Score]
    - Turn right: [Score]
    - Turn left: [Score]

    My answer:
    Recommended Action: Go backward
    Probability Scores for Each Action:
    - Go forward: 0.1
    - Go backward: 0.6
    - Turn right: 0.2
    - Turn left: 0.1
  expected:
    recommended_action: backward
    scores: {forward: 0.1, backward: 0.6, turn_left: 0.1, turn_right: 0.2}
    ok: true

- id: prose_recommend_no_scores
  style: prose recommendation only
  text: |
    The room looks like a bathroom with a sink and a mirror. I would recommend turning right to look for the toilet next to the sink.
  expected:
    room_type: bathroom
    recommended_action: turn_right
    scores: {forward: 0.1, backward: 0.1, turn_left: 0.1, turn_right: 0.7}
    ok: false
    fallback_used: true

- id: unicode_dashes_bullets
  style: en dashes and unicode bullets
  text: |
    Part of the House – Living room
    Recommended Action – Turn left
    • Go forward – 0.35
    • Go backward – 0.05
    • Turn right – 0.10
    • Turn left – 0.50
  expected:
    room_type: living room
    recommended_action: turn_left
    scores: {forward: 0.35, backward: 0.05, turn_left: 0.50, turn_right: 0.10}
    ok: true

- id: word_scores
  style: qualitative High/Medium/Low instead of numbers
  text: |
    Probability Scores for Each Action:
    - Go forward: High
    - Go backward: Low
    - Turn right: Medium
    - Turn left: None
  expected:
    scores: {forward: 0.8, backward: 0.2, turn_left: 0.0, turn_right: 0.5}
    ok: true

- id: leading_dot_decimals
  style: decimals without a leading zero, equals signs
  text: |
    F=.6 B=.1 L=.2 R=.1
  expected:
    scores: {forward: 0.6, backward: 0.1, turn_left: 0.2, turn_right: 0.1}
    ok: true

- id: truncated_max_tokens
  style: cut off by max_tokens in the middle of the scores
  text: |
    1. **Part of the House**: Bedroom
    2. **Can a bed Be Found Here?**: Yes
    3. **Have You Found the bed?**: No
    4. **Recommended Action**: Go forward
    5. **Probability Scores for Each Action**:
    - Go forward: 0.75
    - Go backward: 0.
  expected:
    room_type: bedroom
    scores: {forward: 0.75, backward: 0.0, turn_left: 0.0, turn_right: 0.0}
    ok: true
    fallback_used: true

- id: parenthesised_scores
  style: actions with scores in parentheses, prose around
  text: |
    Considering the open door on the right, I suggest Turn right (0.6), Go forward (0.3), Turn left (0.1) and Go backward (0.0).
  expected:
    recommended_action: turn_right
    scores: {forward: 0.3, backward: 0.0, turn_left: 0.1, turn_right: 0.6}
    ok: true

- id: yes_no_with_explanation
  style: yes/no answers followed by explanation on the same line
  text: |
    Part of the House: Kitchen, because of the counter and the oven.
    Can a chair Be Found Here?: Yes, kitchens often have chairs or stools at a table.
    Have You Found the chair?: Yes - there is a wooden chair in the center of the view.
    Recommended Action: Go forward towards the chair.
    Probability Scores for Each Action:
    - Go forward: 0.85
    - Go backward: 0.00
    - Turn right: 0.10
    - Turn left: 0.05
  expected:
    room_type: kitchen
    can_be_found: true
    found: true
    recommended_action: forward
    scores: {forward: 0.85, backward: 0.0, turn_left: 0.05, turn_right: 0.10}
    ok: true

- id: gerund_labels
  style: probability of going forward / turning left
  text: |
    The probability of going forward: 0.5
    The probability of going backward: 0.1
    The probability of turning left: 0.3
    The probability of turning right: 0.1
  expected:
    scores: {forward: 0.5, backward: 0.1, turn_left: 0.3, turn_right: 0.1}
    ok: true

- id: scores_over_one_sum
  style: scores that do not sum to 1 (kept as written)
  text: |
    Scores: Go forward: 0.9, Go backward: 0.4, Turn right: 0.6, Turn left: 0.6
  expected:
    scores: {forward: 0.9, backward: 0.4, turn_left: 0.6, turn_right: 0.6}
    ok: true

- id: mistral_inst_leftover
  style: chat-template tokens left in the text
  text: |
    [/INST] 1. Part of the House: Bathroom
    2. Can a toilet Be Found Here?: Yes
    3. Have You Found the toilet?: No
    4. Recommended Action: Turn left
    5. Probability Scores for Each Action: - Go forward: 0.2 - Go backward: 0.1 - Turn right: 0.2 - Turn left: 0.5</s>
  expected:
    room_type: bathroom
    can_be_found: true
    found: false
    recommended_action: turn_left
    scores: {forward: 0.2, backward: 0.1, turn_left: 0.5, turn_right: 0.2}
    ok: true

- id: empty
  style: empty response
  text: ""
  expected:
    scores: {forward: 0.25, backward: 0.25, turn_left: 0.25, turn_right: 0.25}
    ok: false
    fallback_used: true

- id: label_with_letter_in_parentheses
  style: long label with its short form in parentheses, then the value
  text: |
    Probability Scores for Each Action:
    Go forward (F): 0.6
    Turn left (L): 0.2
    Turn right (R): 0.1
    Go backward (B): 0.1
  expected:
    scores: {forward: 0.6, backward: 0.1, turn_left: 0.2, turn_right: 0.1}
    ok: true
    fallback_used: false

- id: left_turn_wording
  style: left turn / right turn wording, semicolons
  text: |
    Forward: 0.5; Backward: 0.1; Left turn: 0.3; Right turn: 0.1
  expected:
    scores: {forward: 0.5, backward: 0.1, turn_left: 0.3, turn_right: 0.1}
    ok: true
    fallback_used: false
