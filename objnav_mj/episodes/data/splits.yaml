# Benchmark splits. Scene seeds of different splits never overlap.
#
# scene_generator: version of objnav_mj.scenes that builds the houses (1 = one storey, 7 rooms;
#   2 = up to two storeys with stairs, doors, HM3D-like clutter; 3 = the hard tier: layout
#   families, one to three storeys, more clutter).
# episode_sampler: 1 = the v1 sampler (kept byte-identical), 2 = the harder v2 rules
#   (docs/simulator.md, "Episodes"), 3 = the v2 rules with the start's goal visibility checked
#   as far as the camera renders (the hard tier).
# frozen: committed manifest + episode file; `train` is a spec generated on demand
#   (`objnav-bench freeze-split train --root DIR`).
# scenes: committed (scene files in git) or materialise (only the manifest is committed; the
#   houses are regenerated from their seeds on first use and checked against its sha256).
# scene_ids_dir: v1 splits were renamed <name> -> <name>_v1 with byte-identical files, so their
#   episode files still name scenes "<scene_ids_dir>/house_<seed>.xml".
splits:
  mini_v1:
    scene_seeds: "9000-9001"
    episodes_per_scene: 5
    episode_seed: 9000
    scene_ids_dir: mini
  val_v1:
    scene_seeds: "1000-1009"
    episodes_per_scene: 10
    episode_seed: 1000
    scene_ids_dir: val
  test_v1:
    scene_seeds: "2000-2029"
    episodes_per_scene: 17
    episode_seed: 2000
    scene_ids_dir: test
  mini:
    scene_seeds: "9100,9103"  # one two-storey house, one single-storey
    episodes_per_scene: 5
    episode_seed: 9100
    scene_generator: 2
    episode_sampler: 2
  val:
    scene_seeds: "1100-1159"
    episodes_per_scene: 5
    episode_seed: 1100
    scene_generator: 2
    episode_sampler: 2
    scenes: materialise
  test:
    scene_seeds: "2100-2319"
    episodes_per_scene: 5
    episode_seed: 2100
    scene_generator: 2
    episode_sampler: 2
    scenes: materialise
  train:
    scene_seeds: "0-999"
    episodes_per_scene: 50
    episode_seed: 0
    scene_generator: 2
    episode_sampler: 2
    frozen: false
  train_hard:
    scene_seeds: "6000-6999"  # the hard tier's houses for tuning (never val_hard / test_hard)
    episodes_per_scene: 5
    episode_seed: 6000
    scene_generator: 3
    episode_sampler: 3
    frozen: false
  val_hard:
    scene_seeds: "4100-4159"  # generator 3: the hard tier (layout families, 1-3 storeys)
    episodes_per_scene: 5
    episode_seed: 4100
    scene_generator: 3
    episode_sampler: 3
    scenes: materialise
  test_hard:
    scene_seeds: "5100-5309"
    episodes_per_scene: 5
    episode_seed: 5100
    scene_generator: 3
    episode_sampler: 3
    scenes: materialise
