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

# How the prior scorer (objnav_mj/vlm/backends/prior.py, docs/vlm.md) turns what the agent sees
# into its answer. Every number it uses is here, by name; the code only computes the named terms.
# Each action's score is `bias + sum(weight * term)` over the terms listed under it, in order.
scoring:
  min_confidence: 0.3            # detections below this confidence are ignored
  max_ray_m: 3.0                 # free-space rays stop here (unknown cells count as open)
  side_rays_deg: [30, 60, 90]    # per side; the side's clearance is the best of them
  # room naming: sum over detections of weight * table row, plus a prior per room
  detection_weight: {base: 0.4, area: 0.6, saturation_px: 80.0}  # conf * (base + area * min(1, sqrt(A) / sat))
  room_prior: {living room: 0.05, corridor: 0.04}
  narrow_space: {room: corridor, bonus: 0.5, max_width_m: 1.8, min_ahead_m: 1.0}
  unknown_typicality: 0.3        # typicality of a target or room missing from the table
  # relatedness of what each image third shows to the target
  related_size: {base: 0.5, area: 0.5, saturation_px: 60.0}  # base + area * min(1, sqrt(A) / sat)
  related_threshold: 0.3         # "objects related to the target" in the reasons, "unpromising" below
  clearance_norm_m: 1.5          # clearance terms are min(1, metres / this)
  boxed_in_m: 0.5                # ahead and both sides closer than this: boxed in
  actions:
    forward: {bias: 0.15, related_center: 0.45, clearance_ahead: 0.30, room_typicality: 0.10}
    turn_left: {bias: 0.08, related_left: 0.55, clearance_left: 0.12}
    turn_right: {bias: 0.08, related_right: 0.55, clearance_right: 0.12}
    backward: {bias: 0.02, boxed_in: 0.6, unpromising: 0.2}
  blocked_ahead: {within_m: 0.35, forward_factor: 0.2}  # an obstacle this close cuts forward
  # stairs seen in a third (the share of its rays meeting stair cells within stairs_ray_m)
  # times (1 - room typicality), only with storeys known: the stairs_* terms, which a table
  # may weight under actions (unweighted here: docs/vlm.md, Stairs); the thirds' rays span the
  # camera's field of view (fov_deg, default: objnav_mj.constants.HFOV_DEG)
  stairs_ray_m: 4.0
  stairs_rays: 5
  target_ahead_forward: 1.2      # forward is at least this with the target in the centre third
  turning_loop:                  # the last actions alternate L/R or repeat one turn
    history: 10
    alternating: 4
    repeated: 6
    min_ahead_m: 0.5
    forward_bonus: 0.3
    turn_factor: 0.5
