config:
  name: no_action_history
  split: val
  seed: 0
  oracle: false
  agent_factory: null
  episodes_path: null
  scenes_root: null
  max_episodes: null
  workers: 1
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
    privileged_semantic_scale: 8
    gps_dimensionality: 2
    forward_step: 0.25
    turn_angle_deg: 30.0
    agent_radius: 0.18
    agent_height: 0.88
    camera_height: 0.88
    obstacle_min_height: 0.15
    collision_bisect_iters: 6
    look_actions: false
    look_angle_deg: 30.0
    max_pitch_deg: 60.0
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
    reward:
      distance_weight: 1.0
      success: 2.5
      slack: -0.01
  agent:
    variant: full
    prompt_level: full
    use_action_history: false
    use_map_image: true
    action_history_len: 10
    vlm_every_n_steps: 1
    context_half_m: 8.0
    embodiment:
      forward_step: 0.25
      turn_angle_deg: 30.0
      agent_radius: 0.18
    mapping:
      cells_per_metre: 20.0
      map_size_m: 64.0
      obstacle_min_height: 0.15
      obstacle_max_height: 0.88
      depth_stride: 4
      explore_range_m: 4.5
    value_map:
      value_decay: 0.25
      value_init: 0.5
      fuse_eps: 1.0e-06
      score_projection: fov_blend
      out_of_view_conf: 0.2
      value_range_m: 4.5
    exploration:
      min_frontier_cells: 6
      frontier_query_radius_cells: 2
      value_tie_margin: 0.12
      hysteresis_margin: 0.06
      waypoint_reached_m: 0.4
      waypoint_switch_m: 0.5
      blacklist_radius_m: 0.6
      patrol_when_explored: true
      patrol_min_distance_m: 2.0
      patrol_reached_m: 0.5
      frontier_prior: none
      prior_model_path: null
      prior_weight: 1.0
      value_weight_m: 0.0
      prior_hysteresis_m: 0.5
    planner:
      plan_cell_m: 0.1
      plan_window_m: 24.0
      replan_every: 4
      lookahead_m: 0.6
      turn_threshold_deg: 20.0
      path_end_reached_m: 0.15
      path_check_skip_points: 3
      path_check_points: 20
    goal:
      stop_radius_m: 0.9
      approach_min_m: 0.72
      approach_margin_m: 0.05
      goal_stop_confirm_frames: 2
      goal_confirm_frames: 2
      goal_require_vlm: true
      goal_give_up_steps: 80
      goal_trusted_votes: 4
      goal_min_contradictions: 2
      goal_near_miss_frames: 3
      goal_face_tolerance_deg: 25.0
      goal_forget_after_missed: 3
      goal_near_surface_quantile: 0.05
      object_depth_gap_m: 0.5
      same_object_m: 0.75
      goal_blacklist_radius_m: 1.0
      contradiction_match_m: 0.12
      contradiction_min_fraction: 0.5
      object_max_points: 400
      near_object_min_mask_fraction: 0.15
      near_object_distance_m: 0.45
      investigate_leads: true
      lead_radius_m: 1.6
      lead_approach_margin_m: 0.2
      lead_timeout_steps: 40
    stuck:
      blocked_move_m: 0.05
      blocked_steps: 3
      no_progress_steps: 20
      no_progress_m: 0.3
      oscillation_switches: 3
      oscillation_window: 20
      turn_pattern_len: 10
      backup_steps: 3
    storeys:
      storey_awareness: true
      storey_height_m: 3.0
      storey_snap_m: 1.0
      goal_other_storey_margin_m: 0.5
      stairs_from_depth: true
      stair_max_rise_m: 0.2
      stair_min_rise_m: 0.08
      stair_min_steps: 2
      stair_bin_m: 0.05
      stair_min_run_m: 0.2
      stair_close_m: 0.15
      stair_max_height_m: 1.5
      drop_floor_tol_m: 0.05
      drop_max_m: 4.0
      drop_min_columns: 3
      drop_mark_m: 0.6
      floor_holes: true
      hole_min_depth_m: 0.1
      side_flights: true
      side_flight:
        side_flight_edge_gap_m: 0.3
        side_flight_min_height_m: 0.12
        side_flight_max_height_m: 3.5
        side_flight_slope:
        - 0.45
        - 0.8
        side_flight_max_residual_m: 0.07
        side_flight_bin_m: 0.1
        side_flight_outlier_m: 0.15
        side_flight_min_inliers: 0.6
        side_flight_min_length_m: 0.8
        side_flight_max_width_m: 0.4
        side_flight_min_cells: 12
        side_flight_rail_height_m: 0.95
        side_flight_max_extrapolation_m: 3.0
        side_flight_floor_check_m: 0.5
        side_flight_mark_from_m: 0.25
        side_flight_mark_width_m: 0.5
        side_flight_same_m: 0.5
        side_flight_mark_max_m: 2.5
      stair_commit: true
      stair_commit_m: 0.1
      stair_commit_lookahead_m: 0.6
      stair_axis_snap_deg: 45.0
      stair_walls_radius_m: 5.0
      stair_line_shift_m: 0.1
      stair_commit_max_steps: 80
    random_walk:
      random_turn_prob: 0.1
      random_turn_steps: 5
      random_free_ahead_steps: 2
    detector:
      kind: gt_noisy
      model_path: null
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
    deadline_s: 90.0
    max_retries: 2
    retry_backoff_s: 0.5
    seed: 0
    max_tokens: 512
    temperature: 0.0
    combine_images: false
    image_format: png
    send_context: false
    always_build_images: false
    hf_model_path: null
    device: cpu
    dtype: auto
    prior_room_error: 0.1
    prior_can_be_found_error: 0.05
    prior_found_error: 0.05
    prior_score_noise: 0.05
    prior_format_error: 0.02
    prior_table: null
    oracle_noise: 0.0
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
    on_floor_m: 0.25
sensors:
  rgb:
  - 480
  - 640
  - 3
  depth:
  - 480
  - 640
  semantic:
  - 480
  - 640
  gps:
  - 2
  compass:
  - 1
  objectgoal:
  - 1
data:
  episodes_file: episodes/val.json.gz
  episodes_sha256: 9f78f6a3af47dfeedf458e316df8eac5c3b046a7e899cda393c957c61b0ed413
  scenes_sha256: fd2b187381a9d05e3baa5022e7433d682fe323f495d331cdc9609884c5f33287
software:
  python: 3.11.7
  objnav-mj: 0.1.0
  mujoco: 4.0.1
  numpy: 2.4.6
  scipy: 1.17.1
  pydantic: 2.14.4
  opencv-python-headless: 5.1.0.95
  git_commit: 18e858872b3fa4fb3dc0752653a9d0b2f76d0f65
  scene_generator: 2.1.0
created_utc: '2026-12-25T01:12:32Z'
