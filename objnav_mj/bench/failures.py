"""Automatic failure-mode tags: one primary tag per failed episode, from ground truth + trajectory.

The rules are an ordered decision list (first match wins), documented in docs/benchmark.md and
unit-tested on hand-made trajectories in tests/bench/test_bench_failures.py. Inputs are only
what the runner records anyway: the simulator's privileged per-step info dicts (CONTRACTS.md), the
agent's step records, the episode metrics and a few ground-truth facts the runner looks up once
at the end of the episode (`GroundTruth`). The agent never sees any of this.

Decision list for an episode with success = False:

0. cross_level: the agent never stood on a storey that holds a goal. With storeys known (v2:
   the simulator's per-step `info["storey"]` and each goal object's `storey` in the scene
   metadata) that is the rule itself; standing counts only within `on_floor_m` of the storey's
   floor when the floor heights are known (on a flight of stairs the simulator reports the
   nearer end, and a few treads down is not the floor below). Without storeys (v1
   trajectories) every goal's view points lie `level_height_m` or more above or below every
   position the agent reached.
With STOP called:
1. annotation_incompleteness: stopped within `near_object_m` of a goal-category instance that is
   not among the episode's goals (an unannotated instance).
2. stopped_too_far: the target was seen and the agent stopped within `too_far_m` (geodesic) of a
   goal view point, or next to a goal-category object, but outside the success radius.
3. semantic_misclassification: stopped within `near_object_m` of an object of another category.
4. exploration_exhausted: any other STOP that the agent made with no frontier left (it
   reported frontiers earlier and none on its last step): it gave up, it did not believe it saw
   the target.
5. false_positive_stop: any other STOP (nothing relevant nearby).
Without STOP (step limit reached):
6. stuck_collisions: at least `stuck_fraction` of the last `window` steps were blocked.
7. approached_no_stop: the agent came within `approach_m` of a goal view point but never
   stopped.
8. in_view_target_oversight: the target filled at least `seen_fraction` of a frame but the agent
   never came within `approach_m` of it.
9. exploration_exhausted: the agent reported frontiers earlier but none over its last
   `exhausted_steps` steps (agents that never report any, like the random walk, are skipped).
10. premature_termination_loop: in the last `window` steps the agent entered at most
   `loop_max_new_cells` grid cells (`loop_cell_m`) it had not visited before, although frontiers
   remained: it oscillated or turned in place until time ran out. The reason claims frontiers
   only for an agent whose step records carry frontier counts (not for one that reports none).
11. timeout_exploring: it kept exploring new ground, never saw the target, time ran out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from objnav_mj.constants import IMAGE_HEIGHT, IMAGE_WIDTH


class FailureMode(StrEnum):
    """Primary failure tags; the first five are the reference paper's, the rest classic ones."""

    PREMATURE_LOOP = "premature_termination_loop"
    IN_VIEW_OVERSIGHT = "in_view_target_oversight"
    SEMANTIC_MISCLASSIFICATION = "semantic_misclassification"
    CROSS_LEVEL = "cross_level"
    ANNOTATION_INCOMPLETENESS = "annotation_incompleteness"
    TIMEOUT_EXPLORING = "timeout_exploring"
    EXPLORATION_EXHAUSTED = "exploration_exhausted"
    STOPPED_TOO_FAR = "stopped_too_far"
    APPROACHED_NO_STOP = "approached_no_stop"
    STUCK_COLLISIONS = "stuck_collisions"
    FALSE_POSITIVE_STOP = "false_positive_stop"


PAPER_MODES: tuple[FailureMode, ...] = (
    FailureMode.ANNOTATION_INCOMPLETENESS,
    FailureMode.PREMATURE_LOOP,
    FailureMode.IN_VIEW_OVERSIGHT,
    FailureMode.CROSS_LEVEL,
    FailureMode.SEMANTIC_MISCLASSIFICATION,
)


class FailureConfig(BaseModel):
    """Thresholds of the decision list (see the module docstring)."""

    model_config = ConfigDict(extra="forbid")

    seen_fraction: float = Field(0.005, gt=0, le=1, description="target pixels / image pixels")
    approach_m: float = Field(
        1.0, ge=0, description="geodesic to a view point that is 'approached'"
    )
    too_far_m: float = Field(2.0, ge=0, description="STOP this close to a view point: too far")
    near_object_m: float = Field(1.0, ge=0, description="STOP this close to an object: 'near' it")
    window: int = Field(100, ge=1, description="steps examined at the end of a timed-out episode")
    stuck_fraction: float = Field(0.5, gt=0, le=1)
    loop_cell_m: float = Field(0.5, gt=0)
    loop_max_new_cells: int = Field(2, ge=0)
    exhausted_steps: int = Field(20, ge=1)
    level_height_m: float = Field(1.5, gt=0, description="vertical gap that separates floors")
    on_floor_m: float = Field(
        0.25,
        gt=0,
        description="feet within this height of a storey's floor: standing on it (not on stairs)",
    )


@dataclass
class GroundTruth:
    """Facts about the episode the runner looks up from privileged state at its end."""

    goal_category: str
    start_z: float = 0.0
    goal_floor_zs: list[float] = field(default_factory=list)  # floor z of each goal's view points
    stop_nearest_object: tuple[str, float] | None = None  # (category, footprint distance m)
    unannotated_goal_distance: float | None = None  # to the nearest unlisted goal-category object
    goal_storeys: list[int] = field(default_factory=list)  # storey of each goal object (v2)
    storey_floor_z: dict[int, float] = field(default_factory=dict)  # floor height per storey


@dataclass
class Trajectory:
    """One finished episode as the classifier needs it."""

    infos: list[dict[str, Any]]  # env info dicts, reset info first, then one per step
    agent_steps: list[dict[str, Any]]  # StepRecord.to_dict() per step (may be empty: oracle)
    metrics: dict[str, Any]  # env.episode_metrics()
    truth: GroundTruth
    image_pixels: int = IMAGE_WIDTH * IMAGE_HEIGHT


@dataclass(frozen=True)
class FailureTag:
    """The primary mode and a one-line human reason with the numbers that triggered it."""

    mode: FailureMode
    reason: str


def _max_target_fraction(traj: Trajectory) -> float:
    px = [float(i.get("target_pixels", 0) or 0) for i in traj.infos]
    return max(px, default=0.0) / max(traj.image_pixels, 1)


def _first_seen_index(traj: Trajectory, cfg: FailureConfig) -> int | None:
    need = cfg.seen_fraction * traj.image_pixels
    for k, info in enumerate(traj.infos):
        if float(info.get("target_pixels", 0) or 0) >= need:
            return k
    return None


def _min_distance_from(traj: Trajectory, start: int) -> float:
    ds = [
        float(i["distance_to_goal"])
        for i in traj.infos[start:]
        if i.get("distance_to_goal") is not None and math.isfinite(float(i["distance_to_goal"]))
    ]
    return min(ds, default=math.inf)


def _cell(info: dict[str, Any], size: float) -> tuple[int, int]:
    x, y = info["position"][0], info["position"][1]
    return (math.floor(x / size), math.floor(y / size))


def _new_cells_in_window(traj: Trajectory, cfg: FailureConfig) -> int:
    infos = [i for i in traj.infos if i.get("position") is not None]
    cut = max(len(infos) - cfg.window, 0)
    before = {_cell(i, cfg.loop_cell_m) for i in infos[:cut]}
    after = {_cell(i, cfg.loop_cell_m) for i in infos[cut:]}
    return len(after - before)


def _collided_fraction(traj: Trajectory, cfg: FailureConfig) -> float:
    tail = traj.infos[1:][-cfg.window :]
    if not tail:
        return 0.0
    return sum(bool(i.get("collided", False)) for i in tail) / len(tail)


def _frontiers_exhausted(traj: Trajectory, cfg: FailureConfig) -> bool:
    tail = traj.agent_steps[-cfg.exhausted_steps :]
    head = traj.agent_steps[: -cfg.exhausted_steps]
    if len(tail) < cfg.exhausted_steps:
        return False
    # an agent that never reported a frontier (random walk) does not map frontiers at all
    had_frontiers = any(int(s.get("num_frontiers") or 0) > 0 for s in head)
    counts = [s.get("num_frontiers") for s in tail]
    return had_frontiers and all(c is not None and int(c) == 0 for c in counts)


def _reports_frontiers(traj: Trajectory) -> bool:
    """Whether the agent's step records carry frontier counts at all (a custom agent without
    `num_frontiers` in its step_info has null there, the oracle no step records)."""
    return any(s.get("num_frontiers") is not None for s in traj.agent_steps)


def _stopped_without_frontiers(traj: Trajectory) -> bool:
    """The agent's STOP step reports no frontier after earlier steps reported some."""
    if not traj.agent_steps:
        return False
    last = traj.agent_steps[-1].get("num_frontiers")
    had = any(int(s.get("num_frontiers") or 0) > 0 for s in traj.agent_steps[:-1])
    return had and last is not None and int(last) == 0


def _nearest_approach(traj: Trajectory, truth: GroundTruth) -> str:
    """', it came within H m of their floor' for the closest height the agent reached."""
    zs = [truth.storey_floor_z[k] for k in set(truth.goal_storeys) if k in truth.storey_floor_z]
    feet = [float(i["position"][2]) for i in traj.infos if len(i.get("position") or ()) >= 3]
    if not zs or not feet:
        return ""
    gap = min(abs(z - g) for z in feet for g in zs)
    return f"; it came within {gap:.2f} m of their floor (on the stairs)" if gap < 2.0 else ""


def _on_goal_level(z: float, traj: Trajectory, cfg: FailureConfig) -> bool:
    return any(abs(z - gz) < cfg.level_height_m for gz in traj.truth.goal_floor_zs)


def _stood_on(info: dict[str, Any], floors: dict[int, float], cfg: FailureConfig) -> bool:
    """Whether a step's feet were on its storey's floor (unknown floor heights: trusted)."""
    floor = floors.get(int(info["storey"]))
    pos = info.get("position")
    if floor is None or pos is None or len(pos) < 3:
        return True
    return abs(float(pos[2]) - floor) <= cfg.on_floor_m


def _storeys_reached(traj: Trajectory, cfg: FailureConfig) -> set[int] | None:
    """Storeys the agent stood on the floor of (the simulator's info["storey"], not counting
    steps on a flight), None when no storey is reported."""
    reported = [i for i in traj.infos if i.get("storey") is not None]
    if not reported:
        return None
    floors = traj.truth.storey_floor_z
    return {int(i["storey"]) for i in reported if _stood_on(i, floors, cfg)}


def _cross_level(traj: Trajectory, cfg: FailureConfig) -> bool:
    truth = traj.truth
    reached = _storeys_reached(traj, cfg)
    if truth.goal_storeys and reached is not None:
        return not reached & set(truth.goal_storeys)
    if not truth.goal_floor_zs or _on_goal_level(truth.start_z, traj, cfg):
        return False
    positions = [i["position"] for i in traj.infos if i.get("position") is not None]
    if not positions:
        return True
    z0 = float(positions[0][2])
    # info z may be the agent body's height: compare displacements from the start's floor.
    return not any(_on_goal_level(truth.start_z + float(p[2]) - z0, traj, cfg) for p in positions)


def classify_failure(traj: Trajectory, cfg: FailureConfig | None = None) -> FailureTag | None:
    """Primary failure tag of an episode, or None when it succeeded (decision list above)."""
    cfg = cfg or FailureConfig()
    m = traj.metrics
    if bool(m.get("success")):
        return None
    dtg = float(m.get("distance_to_goal", math.inf))
    seen_at = _first_seen_index(traj, cfg)
    seen_frac = _max_target_fraction(traj)
    truth = traj.truth

    if _cross_level(traj, cfg):
        reached = _storeys_reached(traj, cfg)
        if truth.goal_storeys and reached is not None:
            return FailureTag(
                FailureMode.CROSS_LEVEL,
                f"goals on storey {sorted(set(truth.goal_storeys))}, the agent only stood on "
                f"storey {sorted(reached)}{_nearest_approach(traj, truth)}",
            )
        return FailureTag(
            FailureMode.CROSS_LEVEL,
            f"all goals on another floor than the start (start z={truth.start_z:.2f}); "
            "agent never reached a goal floor",
        )

    if bool(m.get("stop_called")):
        ua = truth.unannotated_goal_distance
        if ua is not None and ua <= cfg.near_object_m:
            return FailureTag(
                FailureMode.ANNOTATION_INCOMPLETENESS,
                f"stopped {ua:.2f} m from a {truth.goal_category} that is not an episode goal",
            )
        near = truth.stop_nearest_object
        near_goal_obj = (
            near is not None and near[0] == truth.goal_category and near[1] <= cfg.near_object_m
        )
        if seen_at is not None and (dtg <= cfg.too_far_m or near_goal_obj):
            return FailureTag(
                FailureMode.STOPPED_TOO_FAR,
                f"target seen, STOP {dtg:.2f} m (geodesic) from the nearest view point",
            )
        if near is not None and near[0] != truth.goal_category and near[1] <= cfg.near_object_m:
            return FailureTag(
                FailureMode.SEMANTIC_MISCLASSIFICATION,
                f"STOP {near[1]:.2f} m from a {near[0]} (goal {truth.goal_category}), "
                f"{dtg:.2f} m from the goal",
            )
        if _stopped_without_frontiers(traj):
            return FailureTag(
                FailureMode.EXPLORATION_EXHAUSTED,
                f"STOP with no frontier left, {dtg:.2f} m from the goal (nothing relevant nearby)",
            )
        return FailureTag(
            FailureMode.FALSE_POSITIVE_STOP,
            f"STOP {dtg:.2f} m from the goal with no goal or other object nearby",
        )

    collided = _collided_fraction(traj, cfg)
    if collided >= cfg.stuck_fraction:
        return FailureTag(
            FailureMode.STUCK_COLLISIONS,
            f"{collided:.0%} of the last {cfg.window} steps were blocked",
        )
    if seen_at is not None:
        closest = _min_distance_from(traj, seen_at)
        if closest <= cfg.approach_m:
            return FailureTag(
                FailureMode.APPROACHED_NO_STOP,
                f"came within {closest:.2f} m of a view point but never called STOP",
            )
        return FailureTag(
            FailureMode.IN_VIEW_OVERSIGHT,
            f"target filled {seen_frac:.1%} of a frame at step {seen_at} but the agent never "
            f"came closer than {closest:.2f} m",
        )
    if _frontiers_exhausted(traj, cfg):
        return FailureTag(
            FailureMode.EXPLORATION_EXHAUSTED,
            f"no frontiers left over the last {cfg.exhausted_steps} steps, target never seen",
        )
    new_cells = _new_cells_in_window(traj, cfg)
    if new_cells <= cfg.loop_max_new_cells:
        why = (
            "while frontiers remained"
            if _reports_frontiers(traj)
            else "(the agent reports no frontiers)"
        )
        return FailureTag(
            FailureMode.PREMATURE_LOOP,
            f"only {new_cells} new {cfg.loop_cell_m} m cells in the last {cfg.window} steps {why}",
        )
    return FailureTag(
        FailureMode.TIMEOUT_EXPLORING,
        f"target never seen; still exploring ({new_cells} new cells in the last "
        f"{cfg.window} steps) when time ran out",
    )
