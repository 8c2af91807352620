# Placement priors per room type: what is placed, how often, how many and where.
#
# Each entry of `objects` is tried in order (so big or anchoring pieces come first):
#   category   furniture category (objnav_mj/scenes/catalogue.py BUILDERS)
#   variant    model variant ('' = default), e.g. chair: dining | arm | office
#   name       optional handle that later entries refer to as `anchor`
#   prob       probability that the entry is used at all in a room of this type
#   count      [min, max] instances when used (uniform integer)
#   place      wall     back against a wall, anywhere along it
#              corner   back against one wall and a side against another
#              middle   free-standing near the room centre
#              facing   against the wall opposite the anchor, turned towards it (TV -> sofa)
#              front    in front of the anchor, facing it (coffee table before the sofa)
#              behind   against the anchor's back, same way round (plant behind a sofa)
#              beside   against the same wall, left or right of the anchor (nightstands)
#              around   around the anchor (a table), facing it (chairs)
#              ontop    standing on top of the anchor (TV on a stand, monitor on a desk)
#   gap        [min, max] metres between the object and its anchor (front / behind / around /
#              beside); negative for `around` tucks a chair under its table (parts may not touch)
#   fallback   a mode without anchor used for the second half of the tries (a TV stand that
#              cannot face the sofa goes on any wall)
#   tries      candidate poses sampled per instance (default 30)
# Every placement keeps a clear zone inside each doorway, keeps the room's free floor connected
# for an agent of radius 0.18 m and keeps every object reachable; a candidate that breaks one of
# these is resampled and, after `tries` failures, dropped.
living_room:
  objects:
    - {category: rug, prob: 0.7, count: [1, 1], place: middle}
    - {category: sofa, name: sofa, prob: 0.97, count: [1, 1], place: wall}
    - {category: cabinet, variant: tv_stand, name: tv_stand, prob: 0.95, count: [1, 1], place: facing, anchor: sofa, fallback: wall}
    - {category: tv_monitor, variant: tv, prob: 1.0, count: [1, 1], place: ontop, anchor: tv_stand}
    - {category: table, variant: coffee, prob: 0.75, count: [1, 1], place: front, anchor: sofa, gap: [0.35, 0.5]}
    - {category: chair, variant: arm, prob: 0.6, count: [1, 2], place: wall}
    - {category: sofa, prob: 0.3, count: [1, 1], place: wall}
    - {category: table, variant: small, name: side_table, prob: 0.35, count: [1, 1], place: middle}
    - {category: chair, prob: 1.0, count: [2, 4], place: around, anchor: side_table, gap: [0.05, 0.12]}
    - {category: plant, prob: 0.85, count: [1, 3], place: corner}
    - {category: lamp, prob: 0.6, count: [1, 1], place: corner}
    - {category: shelf, prob: 0.5, count: [1, 2], place: wall}
kitchen:
  objects:
    - {category: refrigerator, prob: 0.97, count: [1, 1], place: corner}
    - {category: counter, name: counter, prob: 1.0, count: [1, 2], place: wall}
    - {category: stove, name: counter, prob: 0.95, count: [1, 1], place: beside, anchor: counter, gap: [0.02, 0.04], fallback: wall, tries: 40}
    - {category: sink, variant: kitchen, prob: 0.95, count: [1, 1], place: beside, anchor: counter, gap: [0.02, 0.04], fallback: wall, tries: 40}
    - {category: table, variant: small, name: table, prob: 0.6, count: [1, 1], place: middle}
    - {category: chair, prob: 1.0, count: [2, 3], place: around, anchor: table, gap: [0.05, 0.12]}
    - {category: plant, prob: 0.35, count: [1, 1], place: corner}
    - {category: cabinet, prob: 0.3, count: [1, 1], place: wall}
dining_room:
  objects:
    - {category: rug, prob: 0.5, count: [1, 1], place: middle}
    - {category: table, name: table, prob: 1.0, count: [1, 1], place: middle}
    - {category: chair, prob: 1.0, count: [4, 6], place: around, anchor: table, gap: [0.05, 0.12]}
    - {category: cabinet, variant: dresser, name: dresser, prob: 0.6, count: [1, 1], place: wall}
    - {category: plant, prob: 0.6, count: [1, 2], place: corner}
    - {category: tv_monitor, variant: tv, prob: 0.2, count: [1, 1], place: ontop, anchor: dresser}
    - {category: lamp, prob: 0.3, count: [1, 1], place: corner}
bedroom:
  objects:
    - {category: bed, name: bed, prob: 1.0, count: [1, 1], place: wall}
    - {category: nightstand, name: nightstand, prob: 0.85, count: [1, 2], place: beside, anchor: bed, gap: [0.03, 0.08]}
    - {category: lamp, variant: table, prob: 0.7, count: [1, 1], place: ontop, anchor: nightstand}
    - {category: wardrobe, prob: 0.85, count: [1, 1], place: wall}
    - {category: cabinet, variant: dresser, name: dresser, prob: 0.45, count: [1, 1], place: wall}
    - {category: tv_monitor, variant: tv, prob: 0.35, count: [1, 1], place: ontop, anchor: dresser}
    - {category: chair, prob: 0.35, count: [1, 1], place: corner}
    - {category: plant, prob: 0.4, count: [1, 1], place: corner}
    - {category: rug, prob: 0.3, count: [1, 1], place: middle}
bathroom:
  objects:
    - {category: toilet, prob: 1.0, count: [1, 1], place: wall}
    - {category: sink, variant: bathroom, prob: 0.97, count: [1, 1], place: wall}
    - {category: bathtub, prob: 0.55, count: [1, 1], place: corner}
    - {category: shower, prob: 0.6, count: [1, 1], place: corner}
    - {category: cabinet, variant: bathroom, prob: 0.4, count: [1, 1], place: wall}
    - {category: plant, prob: 0.25, count: [1, 1], place: corner}
    - {category: rug, variant: mat, prob: 0.4, count: [1, 1], place: middle}
office:
  objects:
    - {category: desk, name: desk, prob: 1.0, count: [1, 1], place: wall}
    - {category: chair, variant: office, prob: 1.0, count: [1, 1], place: front, anchor: desk, gap: [0.03, 0.1]}
    - {category: tv_monitor, variant: monitor, prob: 0.9, count: [1, 1], place: ontop, anchor: desk}
    - {category: shelf, prob: 0.8, count: [1, 2], place: wall}
    - {category: plant, prob: 0.6, count: [1, 1], place: corner}
    - {category: sofa, prob: 0.25, count: [1, 1], place: wall}
    - {category: cabinet, prob: 0.4, count: [1, 1], place: wall}
corridor:
  objects:
    - {category: plant, prob: 0.5, count: [1, 1], place: corner}
    - {category: cabinet, prob: 0.35, count: [1, 1], place: wall}
    - {category: rug, prob: 0.3, count: [1, 1], place: middle}
