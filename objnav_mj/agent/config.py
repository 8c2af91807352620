"""Typed configuration of the navigation agent; defaults follow docs/design.md and docs/agent.md."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from objnav_mj.constants import (
    AGENT_HEIGHT,
    AGENT_RADIUS,
    MAX_ACTION_HISTORY,
    MAX_CELLS_PER_METRE,
    MAX_MAP_CELLS_PER_SIDE,
    MAX_STEP_UP,
    STOREY_HEIGHT,
    TARGET_CATEGORIES,
)
from objnav_mj.errors import ObjnavError
from objnav_mj.variants import AGENT_VARIANTS

Variant = Literal[tuple(AGENT_VARIANTS)]  # type: ignore[valid-type]  # objnav_mj/variants.py
PromptLevel = Literal["none", "basic", "intermediate", "full"]
Projection = Literal["fov_blend", "fov_forward", "four_sectors"]
DetectorKind = Literal["learned", "gt_noisy", "gt"]  # objnav_mj/agent/detector.py:make_detector
# The policy ignores detections under this confidence unless `confidence_threshold` is given.
# learned: its regions' mean probability, tuned on train episodes (docs/agent.md, Detector);
# the semantic detectors: their noise model's confidences.
DEFAULT_CONFIDENCE: dict[str, float] = {"learned": 0.8, "gt_noisy": 0.4, "gt": 0.4}


class AgentConfigError(ObjnavError, ValueError):
    """An agent setting that cannot work (an unknown variant, a missing VLM backend)."""


SEMANTIC_SENSOR_FIELDS = frozenset(
    {
        "noise",
        "min_pixel_area",
        "stride",
        "miss_base",
        "miss_per_metre",
        "miss_small_area",
        "miss_area_ref_px",
        "miss_max",
        "confusion_prob",
        "confusion",
        "false_positive_rate",
        "false_positive_categories",
    }
)
"""DetectorConfig fields only the `gt` / `gt_noisy` detectors read (learned ignores them)."""


class DetectorConfig(BaseModel):
    """The detector: `learned` (default; an ONNX net that sees only RGB-D), or the semantic
    sensor through its seeded noise model (`gt_noisy`) or without it (`gt`), as ablations.

    `gt_noisy` misses a true object at median depth d metres covering A pixels with
    p_miss = clip(miss_base + miss_per_metre * d + miss_small_area * A0 / (A0 + A), 0, miss_max)
    with A0 = `miss_area_ref_px`. See docs/agent.md, Detector.
    """

    model_config = ConfigDict(extra="forbid")

    kind: DetectorKind = "learned"
    model_path: str | None = Field(None, description="ONNX file of `learned`; None: packaged")
    noise: bool = True
    min_pixel_area: int = Field(60, ge=1)
    stride: int = Field(2, ge=1, le=8)
    miss_base: float = Field(0.05, ge=0, le=1)
    miss_per_metre: float = Field(0.05, ge=0, le=1)
    miss_small_area: float = Field(0.5, ge=0, le=1)
    miss_area_ref_px: float = Field(400.0, gt=0)
    miss_max: float = Field(0.95, ge=0, le=1)
    confusion_prob: float = Field(0.08, ge=0, le=1)
    confusion: dict[str, list[str]] = Field(
        default_factory=lambda: {
            "sofa": ["chair"],
            "chair": ["sofa"],
            "tv_monitor": ["cabinet"],
            "cabinet": ["tv_monitor"],
            "monitor": ["tv_monitor"],
            "screen": ["tv_monitor"],
            "computer": ["tv_monitor"],
        }
    )
    false_positive_rate: float = Field(0.02, ge=0, le=1)
    false_positive_categories: list[str] = Field(default_factory=lambda: list(TARGET_CATEGORIES))
    confidence_threshold: float | None = Field(
        None, ge=0, le=1, description="None: the kind's DEFAULT_CONFIDENCE (filled in)"
    )

    @model_validator(mode="before")
    @classmethod
    def _from_kind(cls, raw: object) -> object:
        """`agent.detector=learned` (a bare kind) means the defaults with that kind; settings
        of the semantic-sensor detectors without a kind are refused: the default kind
        (`learned`) would ignore them, silently (a config written before `kind` existed)."""
        if isinstance(raw, str):
            return {"kind": raw}
        if isinstance(raw, dict) and "kind" not in raw:
            sensor_only = sorted(set(raw) & SEMANTIC_SENSOR_FIELDS)
            if sensor_only:
                raise ValueError(
                    f"sets {', '.join(sensor_only)} (settings of the semantic-sensor detectors) "
                    "but no kind, and the default kind, learned, ignores them: name the kind "
                    "(gt_noisy is what configs written before detector.kind existed ran with; "
                    "gt, or learned to ignore them)"
                )
        return raw

    @model_validator(mode="after")
    def _kind_confidence(self) -> DetectorConfig:
        """An unset confidence cut becomes the kind's, so resolved configs record the number."""
        if self.confidence_threshold is None:
            self.confidence_threshold = DEFAULT_CONFIDENCE[self.kind]
        return self


class AgentConfig(BaseModel):
    """Everything that changes the agent's decisions (variants, ablations, map, value map)."""

    model_config = ConfigDict(extra="forbid")

    variant: Variant = next(iter(AGENT_VARIANTS))
    # ablation switches (paper Table 3)
    prompt_level: PromptLevel = "full"
    use_action_history: bool = True
    use_map_image: bool = True
    action_history_len: int = Field(10, ge=0, le=MAX_ACTION_HISTORY)
    # embodiment (docs/design.md, Constants)
    forward_step: float = Field(0.25, gt=0)
    turn_angle_deg: float = Field(30.0, gt=0, lt=180)
    agent_radius: float = Field(AGENT_RADIUS, gt=0)
    # obstacle map
    cells_per_metre: float = Field(20.0, gt=0, le=MAX_CELLS_PER_METRE)
    map_size_m: float = Field(64.0, gt=4)
    obstacle_min_height: float = Field(0.15, ge=0)
    obstacle_max_height: float = Field(AGENT_HEIGHT, gt=0)
    depth_stride: int = Field(4, ge=1, le=16)
    explore_range_m: float = Field(4.5, gt=0)
    # value map (paper Eq. 1, Eq. 2, Algorithm 1)
    value_decay: float = Field(0.25, ge=0, description="lambda of Eq. 1, per metre")
    value_init: float = 0.5
    fuse_eps: float = Field(1e-6, gt=0)
    score_projection: Projection = "fov_blend"
    out_of_view_conf: float = Field(0.2, ge=0, le=1)
    value_range_m: float = Field(4.5, gt=0)
    vlm_every_n_steps: int = Field(1, ge=1)
    # frontiers and waypoint selection
    min_frontier_cells: int = Field(6, ge=1)
    frontier_query_radius_cells: int = Field(2, ge=0)
    value_tie_margin: float = Field(0.12, ge=0)
    hysteresis_margin: float = Field(0.06, ge=0)
    waypoint_reached_m: float = Field(0.4, gt=0)
    waypoint_switch_m: float = Field(
        0.5, ge=0, description="a new waypoint this far from the old one counts as a switch"
    )
    blacklist_radius_m: float = Field(0.6, gt=0)
    patrol_when_explored: bool = True
    patrol_min_distance_m: float = Field(
        2.0, ge=0, description="patrol targets are at least this far (geodesic) from the agent"
    )
    patrol_reached_m: float = Field(0.5, gt=0, description="a patrol target this close is done")
    # planner
    plan_cell_m: float = Field(0.1, gt=0)
    plan_window_m: float = Field(24.0, gt=2)
    replan_every: int = Field(4, ge=1)
    lookahead_m: float = Field(0.6, gt=0)
    turn_threshold_deg: float = Field(20.0, gt=0, lt=180)
    path_end_reached_m: float = Field(
        0.15, gt=0, description="the end of a path this close is reached (goal approach)"
    )
    path_check_skip_points: int = Field(
        3, ge=0, description="path points next to the agent not checked for new obstacles"
    )
    path_check_points: int = Field(
        20, ge=1, description="path points (0.1 m apart) checked for newly seen obstacles"
    )
    context_half_m: float = Field(
        8.0, gt=0, description="half side of the map crop handed to the VLM client"
    )
    # goal navigation
    stop_radius_m: float = Field(
        0.9, gt=0, description="STOP when the target's near surface is this close and in view"
    )
    approach_min_m: float = Field(
        0.72,
        ge=0,
        description="approach cells keep this far from the object (low objects "
        "are only visible from a little way off: the camera cannot tilt)",
    )
    approach_margin_m: float = Field(
        0.05, ge=0, description="approach cells lie this much inside the stop radius"
    )
    goal_stop_confirm_frames: int = Field(2, ge=1)
    goal_confirm_frames: int = Field(2, ge=1)
    goal_require_vlm: bool = True
    goal_give_up_steps: int = Field(80, ge=1)
    goal_trusted_votes: int = Field(
        4, ge=1, description="a candidate matched in this many frames is trusted (STOP)"
    )
    goal_min_contradictions: int = Field(
        2, ge=1, description="frames of another category on the candidate before giving up"
    )
    goal_near_miss_frames: int = Field(
        3, ge=1, description="frames near and facing the candidate without seeing it"
    )
    goal_face_tolerance_deg: float = Field(
        25.0, gt=0, lt=180, description="near the candidate, turn to it beyond this bearing"
    )
    goal_forget_after_missed: int = Field(
        3, ge=1, description="frames without the candidate before its confirmations reset"
    )
    goal_near_surface_quantile: float = Field(
        0.05, ge=0, le=1, description="quantile of point distances taken as the near surface"
    )
    object_depth_gap_m: float = Field(
        0.5,
        ge=0,
        description="a mask's points split where their distances jump by more than this; the "
        "biggest part is the object (a nearer blob merged into the mask is not); 0 keeps all",
    )
    same_object_m: float = Field(
        0.75, gt=0, description="a detection whose points come this close is the same object"
    )
    goal_blacklist_radius_m: float = Field(
        1.0, gt=0, description="given-up candidates and failed leads exclude this radius"
    )
    contradiction_match_m: float = Field(
        0.12, gt=0, description="another category's point this close to the candidate matches"
    )
    contradiction_min_fraction: float = Field(
        0.5, ge=0, le=1, description="share of matching points that makes a contradiction"
    )
    object_max_points: int = Field(
        400, ge=1, le=100_000, description="points kept per detection (subsampled evenly)"
    )
    near_object_min_mask_fraction: float = Field(
        0.15,
        ge=0,
        le=1,
        description="a mask without valid depth covering this share of the image is an "
        "object nearer than min_depth",
    )
    near_object_distance_m: float = Field(
        0.45, gt=0, description="where such a too-near object is put along its central ray"
    )
    investigate_leads: bool = True
    lead_radius_m: float = Field(1.6, gt=0)
    lead_approach_margin_m: float = Field(
        0.2, ge=0, description="lead approach cells lie this much inside lead_radius_m"
    )
    lead_timeout_steps: int = Field(40, ge=1)
    # stuck detection and backup plan (paper Section 4)
    blocked_move_m: float = Field(0.05, ge=0)
    blocked_steps: int = Field(3, ge=1, description="blocked forward steps in a row: stuck")
    no_progress_steps: int = Field(20, ge=2)
    no_progress_m: float = Field(0.3, ge=0)
    oscillation_switches: int = Field(3, ge=2)
    oscillation_window: int = Field(20, ge=2)
    turn_pattern_len: int = Field(10, ge=2)
    backup_steps: int = Field(3, ge=1)
    # storeys and stairs (docs/agent.md, Storeys)
    storey_awareness: bool = Field(
        True,
        description="one map per storey, switched by elevation (needs a 3-D GPS; without "
        "a z component the agent assumes it stays on its start storey)",
    )
    storey_height_m: float = Field(STOREY_HEIGHT, gt=0, description="floor-to-floor height")
    storey_snap_m: float = Field(
        1.0, gt=0, description="elevation this close to another storey's floor switches maps"
    )
    goal_other_storey_margin_m: float = Field(
        0.5,
        gt=0,
        description="a target detection whose median point lies this far below the storey's "
        "floor, or this close to its ceiling (storey_height_m), is on another storey (seen "
        "down the stairwell or from the stairs) and is not a candidate; needs a 3-D GPS",
    )
    stairs_from_depth: bool = Field(
        True, description="classify regular rises in depth as stairs (walkable, not obstacles)"
    )
    stair_max_rise_m: float = Field(
        MAX_STEP_UP, gt=0, description="largest rise between neighbouring profile bins"
    )
    stair_min_rise_m: float = Field(0.08, gt=0, description="smallest change counted as a step")
    stair_min_steps: int = Field(2, ge=1, description="steps that make a regular rise pattern")
    stair_bin_m: float = Field(0.05, gt=0, description="distance bin of the column profiles")
    stair_min_run_m: float = Field(
        0.2, gt=0, description="shortest tread: bounds how many steps a blind gap can hide"
    )
    stair_close_m: float = Field(
        0.15, gt=0, description="gaps this wide between stair cells are closed (far treads)"
    )
    stair_max_height_m: float = Field(
        1.5, gt=0, description="points higher than this above the agent's feet are ignored"
    )
    drop_floor_tol_m: float = Field(
        0.05, gt=0, description="floor points are within this height of the agent's floor"
    )
    drop_max_m: float = Field(
        4.0,
        gt=0,
        description="a floor ending in out-of-range depth nearer than this is a drop (the "
        "top of a flight down); the open floor ends at the depth range",
    )
    drop_min_columns: int = Field(
        3, ge=1, description="image columns (strided) that must see a drop in one frame"
    )
    drop_mark_m: float = Field(
        0.6, gt=0, description="depth of the strip past a drop edge marked as stairs down"
    )
    floor_holes: bool = Field(
        True,
        description="points below the floor mark stairs down where their rays crossed the "
        "floor's height (a stairwell too close for its edge to be in view; stairs.floor_holes)",
    )
    hole_min_depth_m: float = Field(
        0.1, gt=0, description="a point this far below the agent's floor proves a hole"
    )
    side_flights: bool = Field(
        True,
        description="find flights seen from the side by their balustrade's climbing top edge "
        "(objnav_mj/agent/side_flights.py; with storeys known: a 3-D GPS)",
    )
    side_flight_edge_gap_m: float = Field(
        0.3, gt=0, description="a point with something this much farther above it is a top edge"
    )
    side_flight_min_height_m: float = Field(
        0.12, description="top edges lower than this above the floor are ignored"
    )
    side_flight_max_height_m: float = Field(
        3.5, description="top edges higher than this above the floor are ignored"
    )
    side_flight_slope: tuple[float, float] = Field(
        (0.45, 0.8),
        description="rise per metre of a balustrade's top (stairs: <= 0.18 m per >= 0.28 m)",
    )
    side_flight_max_residual_m: float = Field(
        0.07, gt=0, description="RMS height error of the climbing line (a sawtooth: ~0.05)"
    )
    side_flight_bin_m: float = Field(
        0.1, gt=0, description="bins along the line whose lowest top edge traces the treads"
    )
    side_flight_outlier_m: float = Field(
        0.15, gt=0, description="bins this far off the line are left out of the refit"
    )
    side_flight_min_inliers: float = Field(
        0.6, gt=0, le=1, description="share of the bins the line must pass through"
    )
    side_flight_min_length_m: float = Field(
        0.8, gt=0, description="shortest stretch of climbing top edge that makes a flight"
    )
    side_flight_max_width_m: float = Field(
        0.4,
        gt=0,
        description="spread across the line (std): a flight's side, or its treads seen from "
        "the side (a 1 m wide flight: 0.29)",
    )
    side_flight_min_cells: int = Field(
        12, ge=3, description="top-edge cells a group needs before a line is fitted"
    )
    side_flight_rail_height_m: float = Field(
        0.95, gt=0, description="handrail height above the nosings: the line's height at the foot"
    )
    side_flight_max_extrapolation_m: float = Field(
        3.0, gt=0, description="the foot may lie at most this far below the seen part"
    )
    side_flight_floor_check_m: float = Field(
        0.5,
        gt=0,
        description="this far in front of the foot the agent must have seen free floor (a "
        "balustrade seen going down through a stairwell has the hole there)",
    )
    side_flight_mark_from_m: float = Field(
        0.25, ge=0, description="the stairs strip starts this far behind the seen side"
    )
    side_flight_mark_width_m: float = Field(
        0.5,
        gt=0,
        description="width of the stairs strip (flights are >= 0.9 m wide: it keeps off the "
        "balustrade and the wall)",
    )
    side_flight_same_m: float = Field(
        0.5, gt=0, description="a flight whose foot is this near one marked before is that one"
    )
    side_flight_mark_max_m: float = Field(
        2.5, gt=0, description="the strip runs at most this far up from the foot"
    )
    stair_commit: bool = Field(
        True,
        description="once on a flight towards a storey not visited yet, walk it to its end "
        "along the flight's axis (treads going down are below the camera's view)",
    )
    stair_commit_m: float = Field(
        0.1, gt=0, description="feet this far off a storey's floor: the agent is on a flight"
    )
    stair_commit_lookahead_m: float = Field(
        0.6, gt=0, description="pure-pursuit look-ahead along the flight's axis"
    )
    stair_axis_snap_deg: float = Field(
        45.0,
        gt=0,
        le=45,
        description="a wall direction this close to the heading is the flight's axis (45: "
        "always the nearest; below it, a run of stair or unknown cells picks one)",
    )
    stair_walls_radius_m: float = Field(
        5.0,
        gt=0,
        description="obstacle cells this near give the wall directions (stair cells: 2/5 "
        "of it place the line)",
    )
    stair_line_shift_m: float = Field(
        0.1, gt=0, description="a blocked step on a flight moves the line this far sideways"
    )
    stair_commit_max_steps: int = Field(
        80, ge=1, description="a flight not finished in this many steps is abandoned"
    )
    # random variant
    random_turn_prob: float = Field(0.1, ge=0, le=1)
    random_turn_steps: int = Field(
        5, ge=1, description="a random turn lasts 1 to this many steps (uniform)"
    )
    random_free_ahead_steps: int = Field(
        2, ge=1, description="the random walk steps forward while this many steps are free"
    )
    detector: DetectorConfig = Field(default_factory=DetectorConfig)

    @model_validator(mode="after")
    def _check(self) -> AgentConfig:
        if self.obstacle_max_height <= self.obstacle_min_height:
            raise ValueError(
                f"obstacle_max_height {self.obstacle_max_height} must exceed "
                f"obstacle_min_height {self.obstacle_min_height}"
            )
        if self.plan_cell_m < 1.0 / self.cells_per_metre:
            raise ValueError("plan_cell_m must be at least one map cell")
        side = math.ceil(self.map_size_m * self.cells_per_metre)
        if side > MAX_MAP_CELLS_PER_SIDE:
            raise ValueError(
                f"map_size_m x cells_per_metre = {side} cells per side; at most "
                f"{MAX_MAP_CELLS_PER_SIDE} (the map is allocated whole)"
            )
        return self

    @property
    def turn_angle(self) -> float:
        """Turn per TURN_LEFT / TURN_RIGHT in radians."""
        return math.radians(self.turn_angle_deg)

    @property
    def cell_m(self) -> float:
        """Side of one map cell in metres."""
        return 1.0 / self.cells_per_metre
