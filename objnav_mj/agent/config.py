"""Typed configuration of the navigation agent: the variant and its ablation switches, then one
section per part of the agent that reads it (docs/config-reference.md lists every field)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from objnav_mj.constants import (
    AGENT_HEIGHT,
    AGENT_RADIUS,
    FORWARD_STEP,
    MAX_ACTION_HISTORY,
    MAX_CELLS_PER_METRE,
    MAX_MAP_CELLS_PER_SIDE,
    MAX_STEP_UP,
    OBSTACLE_MIN_HEIGHT,
    STOREY_HEIGHT,
    TARGET_CATEGORIES,
    TURN_ANGLE_DEG,
)
from objnav_mj.errors import ObjnavError, short_repr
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

    kind: DetectorKind = Field(
        "learned", description="learned (RGB-D net) | gt_noisy | gt (the semantic sensor)"
    )
    model_path: str | None = Field(None, description="ONNX file of `learned`; None: packaged")
    noise: bool = Field(True, description="apply the noise model (gt_noisy); False: gt")
    min_pixel_area: int = Field(60, ge=1, description="smaller instances are never reported")
    stride: int = Field(2, ge=1, le=8, description="semantic image sampled every this many px")
    miss_base: float = Field(0.05, ge=0, le=1, description="miss probability at any distance")
    miss_per_metre: float = Field(
        0.05, ge=0, le=1, description="miss probability added per metre of median depth"
    )
    miss_small_area: float = Field(
        0.5, ge=0, le=1, description="miss probability added for small masks (A0 / (A0 + A))"
    )
    miss_area_ref_px: float = Field(400.0, gt=0, description="A0: mask area of half that term")
    miss_max: float = Field(0.95, ge=0, le=1, description="miss probability is at most this")
    confusion_prob: float = Field(
        0.08, ge=0, le=1, description="chance a detection is reported as a confused category"
    )
    confusion: dict[str, list[str]] = Field(
        default_factory=lambda: {
            "sofa": ["chair"],
            "chair": ["sofa"],
            "tv_monitor": ["cabinet"],
            "cabinet": ["tv_monitor"],
            "monitor": ["tv_monitor"],
            "screen": ["tv_monitor"],
            "computer": ["tv_monitor"],
        },
        description="category -> the categories it may be reported as (confusion_prob)",
    )
    false_positive_rate: float = Field(
        0.02, ge=0, le=1, description="chance per frame of a made-up detection box"
    )
    false_positive_categories: list[str] = Field(
        default_factory=lambda: list(TARGET_CATEGORIES),
        description="categories a false positive is drawn from",
    )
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


class AgentSection(BaseModel):
    """A group of `AgentConfig` settings read by one part of the agent.

    Every leaf field of a section (and of its sub-sections) has a name unique in the whole
    config, so it may also be given by that flat name at `AgentConfig`'s top level (the form
    older config files have): `flat_key_paths` maps each name to its section."""

    model_config = ConfigDict(extra="forbid")


class EmbodimentConfig(AgentSection):
    """The robot's moves and size (docs/design.md, Constants); in a run, copied from `sim`."""

    forward_step: float = Field(FORWARD_STEP, gt=0, description="metres per MOVE_FORWARD")
    turn_angle_deg: float = Field(
        TURN_ANGLE_DEG, gt=0, lt=180, description="degrees per TURN_LEFT / TURN_RIGHT"
    )
    agent_radius: float = Field(
        AGENT_RADIUS, gt=0, description="radius of the agent's cylinder; the map inflates by it"
    )


class MappingConfig(AgentSection):
    """The egocentric obstacle map built from depth (objnav_mj/agent/mapping.py)."""

    cells_per_metre: float = Field(
        20.0, gt=0, le=MAX_CELLS_PER_METRE, description="map resolution (20: 5 cm cells)"
    )
    map_size_m: float = Field(
        64.0, gt=4, description="side of the square map, centred on the start, pre-allocated"
    )
    obstacle_min_height: float = Field(
        OBSTACLE_MIN_HEIGHT,
        ge=0,
        description="depth points at least this high above the floor are obstacles (the "
        "agent's own choice; it shares its default with sim.obstacle_min_height)",
    )
    obstacle_max_height: float = Field(
        AGENT_HEIGHT, gt=0, description="depth points higher than this are ignored (overhead)"
    )
    depth_stride: int = Field(
        4, ge=1, le=16, description="depth is sampled every this many pixels in both directions"
    )
    explore_range_m: float = Field(
        4.5, gt=0, description="free space is marked at most this far along each image column"
    )

    @property
    def cell_m(self) -> float:
        """Side of one map cell in metres."""
        return 1.0 / self.cells_per_metre

    @model_validator(mode="after")
    def _band(self) -> MappingConfig:
        if self.obstacle_max_height <= self.obstacle_min_height:
            raise ValueError(
                f"obstacle_max_height {self.obstacle_max_height} must exceed "
                f"obstacle_min_height {self.obstacle_min_height}"
            )
        return self


class ValueMapConfig(AgentSection):
    """The semantic value map fused from the VLM's scores (paper Eq. 1, Eq. 2; value_map.py)."""

    value_decay: float = Field(0.25, ge=0, description="lambda of Eq. 1, per metre")
    value_init: float = Field(0.5, description="value of a cell no answer has reached (V0)")
    fuse_eps: float = Field(
        1e-6, gt=0, description="added to the summed confidence of Eq. 2 (no division by 0)"
    )
    score_projection: Projection = Field(
        "fov_blend", description="how the four direction scores are spread over the view's cells"
    )
    out_of_view_conf: float = Field(
        0.2, ge=0, le=1, description="confidence of cells behind or beside the view (four_sectors)"
    )
    value_range_m: float = Field(
        4.5, gt=0, description="cells of the view farther than this are not updated"
    )


class ExplorationConfig(AgentSection):
    """Frontiers, waypoint selection and patrolling (frontiers.py, selection.py, exploration.py)."""

    min_frontier_cells: int = Field(
        6, ge=1, description="frontiers of fewer map cells than this are dropped"
    )
    frontier_query_radius_cells: int = Field(
        2, ge=0, description="a frontier's value is the median within this many cells of it"
    )
    value_tie_margin: float = Field(
        0.12, ge=0, description="frontiers within this of the best value: take the nearest"
    )
    hysteresis_margin: float = Field(
        0.06, ge=0, description="the current waypoint is kept unless another beats it by this"
    )
    waypoint_reached_m: float = Field(
        0.4, gt=0, description="a waypoint this close is reached (and blacklisted)"
    )
    waypoint_switch_m: float = Field(
        0.5, ge=0, description="a new waypoint this far from the old one counts as a switch"
    )
    blacklist_radius_m: float = Field(
        0.6, gt=0, description="frontiers this close to a blacklisted point are excluded"
    )
    patrol_when_explored: bool = Field(
        True, description="with no frontier left, visit far reachable cells instead of stopping"
    )
    patrol_min_distance_m: float = Field(
        2.0, ge=0, description="patrol targets are at least this far (geodesic) from the agent"
    )
    patrol_reached_m: float = Field(0.5, gt=0, description="a patrol target this close is done")
    frontier_prior: Literal["none", "learned"] = Field(
        "learned",
        description="full agent: rank frontiers by path + the learned prior's metres to go",
    )
    prior_model_path: str | None = Field(
        None, description="ONNX file of the learned frontier prior; None: packaged"
    )
    prior_weight: float = Field(
        1.0, ge=0, le=10, description="weight of the prior's predicted metres to go"
    )
    value_weight_m: float = Field(
        0.0, ge=0, le=100, description="metres a value-map value of 1 (vs 0.5) is worth"
    )
    prior_hysteresis_m: float = Field(
        0.5, ge=0, le=20, description="the current waypoint is kept unless beaten by this"
    )


class PlannerConfig(AgentSection):
    """Path planning and following (planner.py, navigation.py)."""

    plan_cell_m: float = Field(
        0.1, gt=0, description="planning cell side (pooled from map cells; >= one map cell)"
    )
    plan_window_m: float = Field(
        24.0, gt=2, description="side of the square planning window around the agent"
    )
    replan_every: int = Field(4, ge=1, description="steps between re-plans and re-selections")
    lookahead_m: float = Field(
        0.6, gt=0, description="pure-pursuit look-ahead distance along the path"
    )
    turn_threshold_deg: float = Field(
        20.0, gt=0, lt=180, description="turn when the look-ahead point's bearing exceeds this"
    )
    path_end_reached_m: float = Field(
        0.15, gt=0, description="the end of a path this close is reached (goal approach)"
    )
    path_check_skip_points: int = Field(
        3, ge=0, description="path points next to the agent not checked for new obstacles"
    )
    path_check_points: int = Field(
        20, ge=1, description="path points (0.1 m apart) checked for newly seen obstacles"
    )


class GoalConfig(AgentSection):
    """Goal memory, leads, approach and stopping (goal_memory.py, goal_approach.py)."""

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
    goal_stop_confirm_frames: int = Field(
        2, ge=1, description="consecutive frames the target must be in view and near to STOP"
    )
    goal_confirm_frames: int = Field(
        2, ge=1, description="frames a candidate must be matched in before it is approached"
    )
    goal_require_vlm: bool = Field(
        True, description="with a VLM, approach only once it also says the target is found"
    )
    goal_give_up_steps: int = Field(
        80, ge=1, description="an approach not done in this many steps gives the candidate up"
    )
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
    investigate_leads: bool = Field(
        True, description="a first, unconfirmed sighting of the target is walked to (a lead)"
    )
    lead_radius_m: float = Field(
        1.6, gt=0, description="a lead is followed until the agent is this close to it"
    )
    lead_approach_margin_m: float = Field(
        0.2, ge=0, description="lead approach cells lie this much inside lead_radius_m"
    )
    lead_timeout_steps: int = Field(
        40, ge=1, description="a lead not confirmed within this many steps is dropped"
    )


class StuckConfig(AgentSection):
    """Stuck detection and the backup plan (paper Section 4; stuck.py)."""

    blocked_move_m: float = Field(
        0.05, ge=0, description="a forward step that moved less than this was blocked"
    )
    blocked_steps: int = Field(3, ge=1, description="blocked forward steps in a row: stuck")
    no_progress_steps: int = Field(
        20, ge=2, description="window of steps checked for progress (no_progress)"
    )
    no_progress_m: float = Field(
        0.3, ge=0, description="all of the window's positions this close to its first: stuck"
    )
    oscillation_switches: int = Field(
        3, ge=2, description="waypoint switches back and forth (minus one) that are stuck"
    )
    oscillation_window: int = Field(
        20, ge=2, description="steps over which waypoint switches are counted"
    )
    turn_pattern_len: int = Field(
        10, ge=2, description="this many turns in a row, nothing else: stuck (turn_loop)"
    )
    backup_steps: int = Field(
        3, ge=1, description="steps of the backup plan (undo the last moves) once stuck"
    )


class SideFlightConfig(AgentSection):
    """Flights seen from the side, by their balustrade's climbing top edge (side_flights.py)."""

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


class StoreysConfig(AgentSection):
    """Storeys and stairs: one map per storey, stairs from depth, drops, holes, side flights and
    walking a flight (docs/agent.md, Storeys; storeys.py, stairs.py, exploration.py)."""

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
        "(side_flight; with storeys known: a 3-D GPS)",
    )
    side_flight: SideFlightConfig = Field(default_factory=SideFlightConfig)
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


class RandomWalkConfig(AgentSection):
    """The `random` variant's walk (exploration.py, RandomWalk)."""

    random_turn_prob: float = Field(
        0.1, ge=0, le=1, description="chance per step of a random turn while the way is free"
    )
    random_turn_steps: int = Field(
        5, ge=1, description="a random turn lasts 1 to this many steps (uniform)"
    )
    random_free_ahead_steps: int = Field(
        2, ge=1, description="the random walk steps forward while this many steps are free"
    )


class AgentConfig(BaseModel):
    """Everything that changes the agent's decisions: the variant and its ablation switches at
    the top, then one section per part of the agent. Flat names (`stop_radius_m`) are accepted
    for every section's field and put into its section (`goal.stop_radius_m`)."""

    model_config = ConfigDict(extra="forbid")

    variant: Variant = Field(
        next(iter(AGENT_VARIANTS)),
        description="the exploration strategy: VLM value map, nearest frontier or random walk "
        "(objnav_mj/variants.py)",
    )
    # ablation switches (paper Tables 2 and 3) and how the VLM is asked
    prompt_level: PromptLevel = Field("full", description="the prompt's chain of thought")
    use_action_history: bool = Field(True, description="pass the last actions in the prompt")
    use_map_image: bool = Field(True, description="pass the top-down map image in the prompt")
    action_history_len: int = Field(
        10, ge=0, le=MAX_ACTION_HISTORY, description="actions in the prompt's history"
    )
    vlm_every_n_steps: int = Field(1, ge=1, description="ask the VLM every this many steps")
    context_half_m: float = Field(
        8.0, gt=0, description="half side of the map crop handed to the VLM client"
    )
    embodiment: EmbodimentConfig = Field(default_factory=EmbodimentConfig)
    mapping: MappingConfig = Field(default_factory=MappingConfig)
    value_map: ValueMapConfig = Field(default_factory=ValueMapConfig)
    exploration: ExplorationConfig = Field(default_factory=ExplorationConfig)
    planner: PlannerConfig = Field(default_factory=PlannerConfig)
    goal: GoalConfig = Field(default_factory=GoalConfig)
    stuck: StuckConfig = Field(default_factory=StuckConfig)
    storeys: StoreysConfig = Field(default_factory=StoreysConfig)
    random_walk: RandomWalkConfig = Field(default_factory=RandomWalkConfig)
    detector: DetectorConfig = Field(default_factory=DetectorConfig)

    @model_validator(mode="before")
    @classmethod
    def _flat_into_sections(cls, raw: object) -> object:
        """A flat mapping (`stop_radius_m: 0.9`, as run configs without sections have) loads
        into the sections."""
        return nest_flat_keys(raw) if isinstance(raw, dict) else raw

    @model_validator(mode="after")
    def _check(self) -> AgentConfig:
        if self.planner.plan_cell_m < self.mapping.cell_m:
            raise ValueError("plan_cell_m must be at least one map cell")
        side = math.ceil(self.mapping.map_size_m * self.mapping.cells_per_metre)
        if side > MAX_MAP_CELLS_PER_SIDE:
            raise ValueError(
                f"map_size_m x cells_per_metre = {side} cells per side; at most "
                f"{MAX_MAP_CELLS_PER_SIDE} (the map is allocated whole)"
            )
        return self


def _section_type(annotation: object) -> type[AgentSection] | None:
    ok = isinstance(annotation, type) and issubclass(annotation, AgentSection)
    return annotation if ok else None  # type: ignore[return-value]


def flat_key_paths(
    model: type[BaseModel] = AgentConfig, prefix: tuple[str, ...] = ()
) -> dict[str, tuple[str, ...]]:
    """Flat name of every section leaf -> its section path (`stop_radius_m` -> ("goal",));
    derived from the section models, so a field added to a section is mapped too. Refuses a
    leaf name used twice or shadowing a top-level field (the flat form would be ambiguous)."""
    pairs: list[tuple[str, tuple[str, ...]]] = []
    for name, field in model.model_fields.items():
        section = _section_type(field.annotation)
        if section is not None:
            pairs += flat_key_paths(section, (*prefix, name)).items()
        elif prefix:
            pairs.append((name, prefix))
    out: dict[str, tuple[str, ...]] = {}
    for leaf, path in pairs:
        if leaf in out or leaf in AgentConfig.model_fields:
            raise TypeError(f"agent config field name {leaf!r} is used twice")
        out[leaf] = path
    return out


FLAT_KEY_PATHS: dict[str, tuple[str, ...]] = flat_key_paths()
"""Flat name -> section path of every section leaf of AgentConfig (sub-sections included)."""


def nest_flat_keys(raw: dict[str, object]) -> dict[str, object]:
    """A copy of an agent mapping with flat section keys moved into their sections; a setting
    given both ways with different values is refused (which one was meant is unknown)."""
    out: dict[str, object] = dict(raw)
    for key in [k for k in raw if k in FLAT_KEY_PATHS]:
        value = out.pop(key)
        node = out
        for part in FLAT_KEY_PATHS[key]:
            child = node.get(part, {})
            if isinstance(child, BaseModel):
                child = child.model_dump(exclude_unset=True)
            if not isinstance(child, dict):
                raise ValueError(f"{part} must be a mapping, got {type(child).__name__}")
            node[part] = child = dict(child)
            node = child
        dotted = ".".join((*FLAT_KEY_PATHS[key], key))
        if key in node and node[key] != value:
            raise ValueError(
                f"sets both {key} = {short_repr(value)} and {dotted} = {short_repr(node[key])}; "
                f"give it once, as {dotted}"
            )
        node[key] = value
    return out
