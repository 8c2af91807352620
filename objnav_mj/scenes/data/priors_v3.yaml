# Placement priors of generator v3 (format: see priors.yaml): generator v2's lists with these
# entries appended per room type, so what rooms hold follows the same priors, with more clutter
# (small things on furniture) and look-alikes of the goal categories (armchair, stool, bench).
extends: priors_v2.yaml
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
