# Frozen benchmark splits. Scene seeds of different splits never overlap.
# `frozen: true` splits are committed (scenes/<name>/, episodes/<name>.json.gz + manifest);
# `train` is a spec: `objnav-bench freeze-split train --root DIR` generates it on demand.
splits:
  mini:
    scene_seeds: "9000-9001"
    episodes_per_scene: 5
    episode_seed: 9000
    frozen: true
  val:
    scene_seeds: "1000-1009"
    episodes_per_scene: 10
    episode_seed: 1000
    frozen: true
  test:
    scene_seeds: "2000-2029"
    episodes_per_scene: 17
    episode_seed: 2000
    frozen: true
  train:
    scene_seeds: "0-999"
    episodes_per_scene: 50
    episode_seed: 0
    frozen: false
