# Category x room-type co-occurrence table used by the offline `prior` scorer (not a VLM).
#
# Each value is a hand-set, common-sense estimate of how typical it is to see an object of that
# category in that room type in a home, from 0 (essentially never) to 1 (almost always). The
# numbers are judgement, not statistics from any data set; they are documented in docs/vlm.md.
# The scorer uses them three ways:
#   - room naming: sum over visible detections of weight * value, argmax over rooms
#     (plus the free-space "corridor" cue when nothing is visible);
#   - "can the target be found here": value[target][room] >= can_be_found_threshold;
#   - relatedness of a seen category to the target: cosine similarity of their rows
#     (1 for the target itself), which drives turning towards regions with related objects.
# Categories not listed are ignored (neither evidence for a room nor related to a target).
rooms: [bedroom, living room, kitchen, corridor, bathroom, dining room, office]
can_be_found_threshold: 0.3
table:
  #                bedroom living kitchen corridor bathroom dining office
  chair:           [0.45,   0.60,  0.55,   0.10,    0.02,   0.95,  0.90]
  sofa:            [0.15,   0.95,  0.05,   0.05,    0.01,   0.10,  0.25]
  bed:             [0.98,   0.03,  0.01,   0.01,    0.01,   0.01,  0.05]
  toilet:          [0.02,   0.01,  0.01,   0.01,    0.98,   0.01,  0.01]
  tv_monitor:      [0.45,   0.90,  0.15,   0.05,    0.02,   0.10,  0.70]
  plant:           [0.30,   0.65,  0.35,   0.35,    0.20,   0.40,  0.45]
  table:           [0.20,   0.50,  0.60,   0.10,    0.02,   0.90,  0.50]
  dining_table:    [0.02,   0.15,  0.40,   0.01,    0.01,   0.98,  0.05]
  coffee_table:    [0.05,   0.90,  0.02,   0.02,    0.01,   0.05,  0.10]
  nightstand:      [0.90,   0.03,  0.01,   0.01,    0.01,   0.01,  0.02]
  wardrobe:        [0.85,   0.05,  0.01,   0.15,    0.02,   0.01,  0.05]
  dresser:         [0.80,   0.10,  0.01,   0.10,    0.05,   0.05,  0.05]
  desk:            [0.35,   0.10,  0.02,   0.02,    0.01,   0.05,  0.95]
  bookshelf:       [0.30,   0.55,  0.02,   0.15,    0.01,   0.10,  0.85]
  shelf:           [0.35,   0.45,  0.40,   0.20,    0.35,   0.25,  0.60]
  cabinet:         [0.30,   0.40,  0.85,   0.20,    0.55,   0.40,  0.40]
  counter:         [0.01,   0.02,  0.95,   0.01,    0.35,   0.05,  0.01]
  sink:            [0.01,   0.01,  0.85,   0.01,    0.95,   0.01,  0.01]
  bathtub:         [0.01,   0.01,  0.01,   0.01,    0.80,   0.01,  0.01]
  shower:          [0.01,   0.01,  0.01,   0.01,    0.80,   0.01,  0.01]
  towel:           [0.05,   0.01,  0.30,   0.01,    0.90,   0.01,  0.01]
  mirror:          [0.50,   0.30,  0.02,   0.40,    0.90,   0.10,  0.05]
  refrigerator:    [0.01,   0.02,  0.98,   0.01,    0.01,   0.05,  0.01]
  stove:           [0.01,   0.01,  0.95,   0.01,    0.01,   0.01,  0.01]
  oven:            [0.01,   0.01,  0.95,   0.01,    0.01,   0.01,  0.01]
  microwave:       [0.01,   0.02,  0.90,   0.01,    0.01,   0.05,  0.02]
  washing_machine: [0.01,   0.01,  0.25,   0.05,    0.50,   0.01,  0.01]
  armchair:        [0.30,   0.85,  0.02,   0.05,    0.01,   0.05,  0.30]
  stool:           [0.05,   0.10,  0.70,   0.02,    0.05,   0.30,  0.05]
  lamp:            [0.75,   0.75,  0.05,   0.20,    0.05,   0.20,  0.70]
  rug:             [0.50,   0.75,  0.15,   0.40,    0.30,   0.40,  0.30]
  picture:         [0.55,   0.75,  0.25,   0.60,    0.20,   0.55,  0.45]
  curtain:         [0.70,   0.75,  0.30,   0.10,    0.30,   0.40,  0.40]
  fireplace:       [0.05,   0.45,  0.01,   0.01,    0.01,   0.05,  0.05]
  shoe_rack:       [0.10,   0.05,  0.01,   0.65,    0.01,   0.01,  0.01]
  coat_rack:       [0.10,   0.05,  0.01,   0.70,    0.01,   0.01,  0.01]
  door:            [0.50,   0.40,  0.30,   0.90,    0.50,   0.30,  0.40]
