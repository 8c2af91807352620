# Placement priors of generator v3 (format: see priors.yaml): generator v2's lists with these
# entries appended per room type, so what rooms hold follows the same priors, with more clutter
# (small things on furniture) and look-alikes of the goal categories (armchair, stool, bench).
extends: priors_v2.yaml
# Goal categories are rarer than in v2 in every room type alike (generator 3.1.0): with v2's
# rates a hard-tier house held plants in 13 rooms, chairs in 9 and TVs or monitors in 5 on
# average, most of them on every storey, and nearest-frontier exploration found one as often as
# on v2 `val`. Beds, toilets and sofas define their rooms and keep their rates.
scale_prob: {plant: 0.15, chair: 0.3, tv_monitor: 0.3}
living_room:
  objects:
    - {category: books, prob: 0.6, count: [1, 1], place: ontop, anchor: shelf}
    - {category: books, prob: 0.4, count: [1, 1], place: ontop, anchor: tv_stand}
    - {category: armchair, prob: 0.5, count: [1, 1], place: corner}
    - {category: stool, prob: 0.4, count: [1, 1], place: wall}
    - {category: trash_can, prob: 0.4, count: [1, 1], place: corner}
    - {category: vase, prob: 0.5, count: [1, 1], place: corner}
kitchen:
  objects:
    - {category: books, prob: 0.3, count: [1, 1], place: ontop, anchor: counter}
    - {category: stool, prob: 0.4, count: [1, 1], place: corner}
    - {category: vase, prob: 0.3, count: [1, 1], place: ontop, anchor: table}
dining_room:
  objects:
    - {category: books, prob: 0.3, count: [1, 1], place: ontop, anchor: dresser}
    - {category: stool, prob: 0.3, count: [1, 1], place: corner}
    - {category: armchair, prob: 0.3, count: [1, 1], place: corner}
bedroom:
  objects:
    - {category: books, prob: 0.4, count: [1, 1], place: ontop, anchor: nightstand}
    - {category: stool, prob: 0.3, count: [1, 1], place: wall}
    - {category: vase, prob: 0.3, count: [1, 1], place: corner}
bathroom:
  objects:
    - {category: vase, prob: 0.3, count: [1, 1], place: ontop, anchor: sink}
office:
  objects:
    - {category: books, prob: 0.6, count: [1, 1], place: ontop, anchor: desk}
    - {category: books, prob: 0.4, count: [1, 1], place: ontop, anchor: shelf}
    - {category: stool, prob: 0.3, count: [1, 1], place: corner}
    - {category: vase, prob: 0.3, count: [1, 1], place: corner}
corridor:
  objects:
    - {category: bench, prob: 0.3, count: [1, 1], place: wall}
    - {category: vase, prob: 0.4, count: [1, 1], place: corner}
    - {category: stool, prob: 0.2, count: [1, 1], place: corner}
entrance_hall:
  objects:
    - {category: stool, prob: 0.3, count: [1, 1], place: corner}
    - {category: trash_can, prob: 0.3, count: [1, 1], place: corner}
