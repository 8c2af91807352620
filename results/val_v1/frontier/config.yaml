config:
  name: frontier
  split: val_v1
  seed: 0
  oracle: false
  episodes_path: null
  scenes_root: null
  max_episodes: null
  workers: null
  executor: process
  ray_address: null
  save_steps: true
  sim:
    width: 640
    height: 480
    hfov_deg: 79.0
    min_depth: 0.5
    max_depth: 5.0
    semantic: true
    forward_step: 0.25
    turn_angle_deg: 30.0
    agent_radius: 0.18
    agent_height: 0.88
    camera_height: 0.88
    obstacle_min_height: 0.15
    collision_bisect_iters: 6
    max_steps: 500
    success_distance: 0.1
    view_point_radius: 1.0
    view_point_spacing: 0.1
    grid_cell_size: 0.05
    goal_categories:
    - chair
    - sofa
    - bed
    - toilet
    - tv_monitor
    - plant
  agent:
    variant: frontier
    prompt_level: full
    use_action_history: true
    use_map_image: true
    action_history_len: 10
    forward_step: 0.25
    turn_angle_deg: 30.0
    agent_radius: 0.18
    cells_per_metre: 20.0
    map_size_m: 64.0
    obstacle_min_height: 0.15
    obstacle_max_height: 0.88
    depth_stride: 4
    explore_range_m: 4.5
    value_decay: 0.25
    value_init: 0.5
    fuse_eps: 1.0e-06
    score_projection: fov_blend
    out_of_view_conf: 0.2
    value_range_m: 4.5
    vlm_every_n_steps: 1
    min_frontier_cells: 6
    frontier_query_radius_cells: 2
    value_tie_margin: 0.12
    hysteresis_margin: 0.06
    waypoint_reached_m: 0.4
    blacklist_radius_m: 0.6
    patrol_when_explored: true
    plan_cell_m: 0.1
    plan_window_m: 24.0
    replan_every: 4
    lookahead_m: 0.6
    turn_threshold_deg: 20.0
    stop_radius_m: 0.9
    approach_min_m: 0.72
    goal_stop_confirm_frames: 2
    goal_confirm_frames: 2
    goal_require_vlm: true
    goal_give_up_steps: 80
    investigate_leads: true
    lead_radius_m: 1.6
    lead_timeout_steps: 40
    blocked_move_m: 0.05
    no_progress_steps: 20
    no_progress_m: 0.3
    oscillation_switches: 3
    oscillation_window: 20
    turn_pattern_len: 10
    backup_steps: 3
    random_turn_prob: 0.1
    detector:
      kind: gt_noisy  # added 2026-12-21: the only detector when this ran; the default is now learned
      noise: true
      min_pixel_area: 60
      stride: 2
      miss_base: 0.05
      miss_per_metre: 0.05
      miss_small_area: 0.5
      miss_area_ref_px: 400.0
      miss_max: 0.95
      confusion_prob: 0.08
      confusion:
        sofa:
        - chair
        chair:
        - sofa
        tv_monitor:
        - cabinet
        cabinet:
        - tv_monitor
        monitor:
        - tv_monitor
        screen:
        - tv_monitor
        computer:
        - tv_monitor
      false_positive_rate: 0.02
      false_positive_categories:
      - chair
      - sofa
      - bed
      - toilet
      - tv_monitor
      - plant
      confidence_threshold: 0.4
  vlm:
    backend: prior
    base_url: http://127.0.0.1:8000/v1
    model: llava-hf/llava-v1.6-mistral-7b-hf
    timeout_s: 60.0
    max_retries: 2
    retry_backoff_s: 0.5
    seed: 0
    max_tokens: 512
    temperature: 0.0
    combine_images: false
    image_format: png
    send_context: false
    hf_model_path: null
    device: cpu
    dtype: auto
    prior_room_error: 0.1
    prior_can_be_found_error: 0.05
    prior_found_error: 0.05
    prior_score_noise: 0.05
    prior_format_error: 0.02
    prior_table: null
    replay_log: null
  failures:
    seen_fraction: 0.005
    approach_m: 1.0
    too_far_m: 2.0
    near_object_m: 1.0
    window: 100
    stuck_fraction: 0.5
    loop_cell_m: 0.5
    loop_max_new_cells: 2
    exhausted_steps: 20
    level_height_m: 1.5
data:
  episodes_file: episodes/val_v1.json.gz
  episodes_sha256: 1df03595c581af46b7f52c272731f6cb59152a68da379a81bcfa794f8027678b
  scenes_sha256: 003ffb0ee31f19d28e6bfd0e9e7df1404d711bcf5aa71c01530eac54abd0ecdd
software:
  python: 3.11.7
  objnav-mj: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  scipy: 1.17.1
  pydantic: 2.14.4
  opencv-python-headless: 5.1.0.95
  git_commit: 6d1fbf7cf2156fc25d0605ee75564c70c0bce8ed
  scene_generator: 1.1.0
created_utc: '2026-12-13T09:09:56Z'
