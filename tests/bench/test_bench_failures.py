"""Failure-mode decision list on hand-made trajectories (one per rule, plus precedence)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from objnav_mj.bench.failures import (
    FailureConfig,
    FailureMode,
    GroundTruth,
    Trajectory,
    classify_failure,
)

PIX = 640 * 480
SEEN = int(0.01 * PIX)  # above the default 0.5 % threshold


def info(x: float, y: float, dtg: float, target: int = 0, collided: bool = False) -> dict:
    return {
        "position": (x, y, 0.0),
        "heading": 0.0,
        "collided": collided,
        "distance_to_goal": dtg,
        "target_pixels": target,
        "visible_pixels": {"chair": target} if target else {},
        "num_steps": 0,
    }


def straight_walk(n: int, dtg0: float = 10.0, target_at: int | None = None) -> list[dict]:
    """Walks +x 0.25 m per step through new ground; distance shrinks slowly."""
    out = []
    for k in range(n + 1):
        out.append(info(0.25 * k, 0.0, max(dtg0 - 0.01 * k, 3.0), SEEN if k == target_at else 0))
    return out


def steps(n: int, frontiers: int | None = 3) -> list[dict]:
    return [{"step": k, "action": "MOVE_FORWARD", "num_frontiers": frontiers} for k in range(n)]


def traj(
    infos: list[dict],
    *,
    stop: bool,
    dtg: float,
    success: bool = False,
    agent_steps: list[dict] | None = None,
    near: tuple[str, float] | None = None,
    unannotated: float | None = None,
    goal_zs: tuple[float, ...] = (0.0,),
) -> Trajectory:
    return Trajectory(
        infos=infos,
        agent_steps=agent_steps if agent_steps is not None else steps(len(infos) - 1),
        metrics={"success": float(success), "stop_called": stop, "distance_to_goal": dtg},
        truth=GroundTruth(
            goal_category="chair",
            start_z=0.0,
            goal_floor_zs=list(goal_zs),
            stop_nearest_object=near,
            unannotated_goal_distance=unannotated,
        ),
        image_pixels=PIX,
    )


def mode(t: Trajectory) -> FailureMode | None:
    tag = classify_failure(t)
    return None if tag is None else tag.mode


def test_success_has_no_tag():
    t = traj(straight_walk(10), stop=True, dtg=0.05, success=True)
    assert classify_failure(t) is None


def test_stop_near_unannotated_instance_is_annotation_incompleteness():
    t = traj(straight_walk(10), stop=True, dtg=6.0, near=("chair", 0.3), unannotated=0.3)
    assert mode(t) == FailureMode.ANNOTATION_INCOMPLETENESS


def test_stop_close_to_seen_target_is_stopped_too_far():
    infos = straight_walk(10, target_at=5)
    t = traj(infos, stop=True, dtg=1.4, near=("table", 0.5))
    assert mode(t) == FailureMode.STOPPED_TOO_FAR


def test_stop_next_to_goal_object_but_far_geodesic_is_stopped_too_far():
    # behind a counter: the chair is 0.4 m away, its view points 3 m around
    t = traj(straight_walk(10, target_at=3), stop=True, dtg=3.0, near=("chair", 0.4))
    assert mode(t) == FailureMode.STOPPED_TOO_FAR


def test_stop_near_other_category_is_semantic_misclassification():
    t = traj(straight_walk(10), stop=True, dtg=5.0, near=("sofa", 0.4))
    tag = classify_failure(t)
    assert tag is not None and tag.mode == FailureMode.SEMANTIC_MISCLASSIFICATION
    assert "sofa" in tag.reason


def test_unseen_target_close_stop_is_not_stopped_too_far():
    # within too_far_m but the target never filled a frame: a lucky false positive
    t = traj(straight_walk(10), stop=True, dtg=1.5, near=("sofa", 0.5))
    assert mode(t) == FailureMode.SEMANTIC_MISCLASSIFICATION


def test_stop_in_empty_space_is_false_positive():
    t = traj(straight_walk(10), stop=True, dtg=7.0, near=("bed", 2.5))
    assert mode(t) == FailureMode.FALSE_POSITIVE_STOP


def test_stop_with_no_frontier_left_is_exploration_exhausted():
    # the agent gave up (nothing left to explore), it did not stop on a detection
    agent = steps(150, frontiers=4) + steps(1, frontiers=0)
    t = traj(straight_walk(151), stop=True, dtg=9.0, agent_steps=agent)
    tag = classify_failure(t)
    assert tag.mode == FailureMode.EXPLORATION_EXHAUSTED and "STOP with no frontier" in tag.reason


def test_stop_with_frontiers_left_stays_false_positive():
    agent = steps(150, frontiers=0) + steps(1, frontiers=3)
    t = traj(straight_walk(151), stop=True, dtg=9.0, agent_steps=agent)
    assert mode(t) == FailureMode.FALSE_POSITIVE_STOP


def test_blocked_steps_are_stuck_collisions():
    infos = [info(1.0, 1.0, 6.0, collided=True) for _ in range(150)]
    t = traj(infos, stop=False, dtg=6.0)
    assert mode(t) == FailureMode.STUCK_COLLISIONS


def test_seen_but_never_approached_is_in_view_oversight():
    infos = straight_walk(200, dtg0=8.0, target_at=20)
    t = traj(infos, stop=False, dtg=6.0)
    tag = classify_failure(t)
    assert tag is not None and tag.mode == FailureMode.IN_VIEW_OVERSIGHT
    assert "step 20" in tag.reason


def test_seen_and_approached_without_stop():
    infos = straight_walk(200, dtg0=8.0, target_at=20)
    infos[150]["distance_to_goal"] = 0.3
    t = traj(infos, stop=False, dtg=2.0)
    assert mode(t) == FailureMode.APPROACHED_NO_STOP


def test_seen_before_approaching_only_counts_after_sighting():
    # close to the goal at step 5 (not yet seen), seen at step 50 from far away
    infos = straight_walk(200, dtg0=8.0, target_at=50)
    infos[5]["distance_to_goal"] = 0.2
    t = traj(infos, stop=False, dtg=6.0)
    assert mode(t) == FailureMode.IN_VIEW_OVERSIGHT


def test_no_frontiers_left_is_exploration_exhausted():
    infos = straight_walk(200)
    agent = steps(150, frontiers=4) + steps(50, frontiers=0)
    t = traj(infos, stop=False, dtg=5.0, agent_steps=agent)
    assert mode(t) == FailureMode.EXPLORATION_EXHAUSTED


def test_agent_that_never_maps_frontiers_is_not_exhausted():
    # the random walk reports 0 frontiers on every step: not "exhausted", just exploring
    t = traj(straight_walk(200), stop=False, dtg=5.0, agent_steps=steps(200, frontiers=0))
    assert mode(t) == FailureMode.TIMEOUT_EXPLORING


def test_turning_in_place_with_frontiers_is_loop():
    infos = straight_walk(100)  # explores first
    last = infos[-1]["position"]
    infos += [info(last[0], last[1], 4.0) for _ in range(150)]  # then spins in place
    t = traj(infos, stop=False, dtg=4.0)
    assert mode(t) == FailureMode.PREMATURE_LOOP


def test_a_loop_claims_frontiers_only_when_the_agent_reports_them():
    infos = straight_walk(100)
    last = infos[-1]["position"]
    infos += [info(last[0], last[1], 4.0) for _ in range(150)]
    reported = classify_failure(traj(infos, stop=False, dtg=4.0))
    assert reported.reason.endswith("while frontiers remained")
    silent = classify_failure(
        traj(infos, stop=False, dtg=4.0, agent_steps=steps(len(infos) - 1, frontiers=None))
    )
    assert silent.mode == FailureMode.PREMATURE_LOOP
    assert "frontiers remained" not in silent.reason
    assert silent.reason.endswith("(the agent reports no frontiers)")
    oracle = classify_failure(traj(infos, stop=False, dtg=4.0, agent_steps=[]))
    assert "frontiers remained" not in oracle.reason


def test_a_custom_agent_without_frontiers_records_none():
    from objnav_mj.bench.agent_api import CustomAgentRunner
    from objnav_mj.types import CameraIntrinsics, Observation

    runner = CustomAgentRunner("tests.bench.custom_agents:make_silent_spinner", max_steps=10)
    runner.start("ep")
    intrinsics = CameraIntrinsics(width=4, height=3, hfov=1.4, min_depth=0.1, max_depth=5.0)
    runner.reset("chair", intrinsics, 0.88, 0)
    obs = Observation(
        rgb=np.zeros((3, 4, 3), np.uint8),
        depth=np.zeros((3, 4), np.float32),
        semantic=np.full((3, 4), -1, np.int32),
        gps=np.zeros(2),
        compass=0.0,
        objectgoal="chair",
        intrinsics=intrinsics,
        camera_height=0.88,
    )
    runner.act(obs)
    assert runner.step_records[0].to_dict()["num_frontiers"] is None


def test_oscillating_between_two_places_is_loop():
    infos = straight_walk(60)
    for k in range(200):  # back and forth over 1 m of known corridor
        x = 10.0 + 0.25 * (k % 8 if (k // 8) % 2 == 0 else 8 - k % 8)
        infos.append(info(x, 0.0, 5.0))
    t = traj(infos, stop=False, dtg=5.0)
    assert mode(t) == FailureMode.PREMATURE_LOOP


def test_exploring_new_ground_until_timeout():
    t = traj(straight_walk(500), stop=False, dtg=3.0)
    assert mode(t) == FailureMode.TIMEOUT_EXPLORING


def test_unknown_frontier_counts_do_not_mean_exhausted():
    # random walkers report no frontier count (None): never "exhausted"
    t = traj(straight_walk(300), stop=False, dtg=3.0, agent_steps=steps(300, frontiers=None))
    assert mode(t) == FailureMode.TIMEOUT_EXPLORING


def test_goals_on_another_floor_is_cross_level():
    t = traj(straight_walk(300), stop=False, dtg=math.inf, goal_zs=(3.0,))
    assert mode(t) == FailureMode.CROSS_LEVEL


def test_cross_level_not_when_agent_reaches_goal_floor():
    infos = straight_walk(300)
    for i in infos[100:]:
        i["position"] = (i["position"][0], i["position"][1], 3.0)
    t = traj(infos, stop=False, dtg=4.0, goal_zs=(3.0,))
    assert mode(t) != FailureMode.CROSS_LEVEL


@pytest.mark.parametrize(
    "fraction,expected", [(0.004, None), (0.006, FailureMode.IN_VIEW_OVERSIGHT)]
)
def test_seen_threshold_is_a_fraction_of_the_image(fraction, expected):
    infos = straight_walk(200)
    infos[10]["target_pixels"] = int(fraction * PIX)
    t = traj(infos, stop=False, dtg=6.0)
    got = mode(t)
    if expected is None:
        assert got != FailureMode.IN_VIEW_OVERSIGHT
    else:
        assert got == expected


def test_thresholds_are_configurable():
    t = traj(straight_walk(10, target_at=5), stop=True, dtg=1.4, near=("table", 3.0))
    assert classify_failure(t).mode == FailureMode.STOPPED_TOO_FAR
    tight = FailureConfig(too_far_m=1.0)
    assert classify_failure(t, tight).mode == FailureMode.FALSE_POSITIVE_STOP
