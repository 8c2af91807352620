"""cross_level with storeys: the simulator's per-step storey against the goals' storeys."""

from __future__ import annotations

import math

from objnav_mj.bench.failures import FailureMode, GroundTruth, Trajectory, classify_failure


def _infos(storeys: list[int | None], z: float = 0.0) -> list[dict]:
    out = []
    for k, s in enumerate(storeys):
        i = {"position": (0.25 * k, 0.0, z), "collided": False, "distance_to_goal": 8.0}
        if s is not None:
            i["storey"] = s
        out.append(i)
    return out


def _tag(infos: list[dict], goal_storeys: list[int], success: bool = False, goal_zs=(0.0,)):
    steps = [{"step": k, "num_frontiers": 2} for k in range(len(infos) - 1)]
    t = Trajectory(
        infos=infos,
        agent_steps=steps,
        metrics={"success": success, "stop_called": False, "distance_to_goal": math.inf},
        truth=GroundTruth(
            goal_category="bed", goal_storeys=goal_storeys, goal_floor_zs=list(goal_zs)
        ),
    )
    return classify_failure(t)


def test_goal_upstairs_never_reached_is_cross_level():
    tag = _tag(_infos([0] * 200), goal_storeys=[1])
    assert tag.mode == FailureMode.CROSS_LEVEL
    assert "storey [1]" in tag.reason and "storey [0]" in tag.reason


def test_reaching_the_goal_storey_is_not_cross_level():
    tag = _tag(_infos([0] * 100 + [1] * 100), goal_storeys=[1])
    assert tag.mode != FailureMode.CROSS_LEVEL


def test_a_goal_instance_on_the_start_storey_is_not_cross_level():
    tag = _tag(_infos([0] * 200), goal_storeys=[0, 1])
    assert tag.mode != FailureMode.CROSS_LEVEL


def test_storeys_win_over_elevations():
    # positions never leave z = 0 and the goal's view points are at z = 0, but the storeys say
    # the goal is upstairs (e.g. a split-level start): the storey rule decides
    tag = _tag(_infos([0] * 200), goal_storeys=[1], goal_zs=(0.0,))
    assert tag.mode == FailureMode.CROSS_LEVEL


def test_without_storeys_the_elevation_rule_still_applies():
    assert (
        _tag(_infos([None] * 200), goal_storeys=[], goal_zs=(3.0,)).mode == FailureMode.CROSS_LEVEL
    )
    assert (
        _tag(_infos([None] * 200), goal_storeys=[1], goal_zs=(0.0,)).mode != FailureMode.CROSS_LEVEL
    )


def test_success_has_no_tag():
    assert _tag(_infos([0] * 10), goal_storeys=[1], success=True) is None


def _descent(lowest_z: float, storeys_z: dict[int, float] | None) -> Trajectory:
    """Starts upstairs (z 3), walks down a flight to `lowest_z` (the simulator then reports
    the nearer end, storey 0) and stops there; the goal is downstairs."""
    zs = [3.0] * 50 + [3.0 - 0.17 * k for k in range(1, 18) if 3.0 - 0.17 * k >= lowest_z]
    infos = [
        {
            "position": (0.25 * k, 0.0, z),
            "collided": False,
            "distance_to_goal": 8.0,
            "storey": 1 if z > 1.5 else 0,
        }
        for k, z in enumerate(zs)
    ]
    return Trajectory(
        infos=infos,
        agent_steps=[{"step": k, "num_frontiers": 2} for k in range(len(infos) - 1)],
        metrics={"success": False, "stop_called": False, "distance_to_goal": 8.0},
        truth=GroundTruth(
            goal_category="sofa",
            goal_storeys=[0],
            goal_floor_zs=[0.0],
            storey_floor_z=storeys_z or {},
        ),
    )


def test_a_few_treads_down_is_not_standing_on_the_storey_below():
    tag = classify_failure(_descent(0.4, {0: 0.0, 1: 3.0}))
    assert tag.mode == FailureMode.CROSS_LEVEL
    assert "storey [1]" in tag.reason and "within 0.45 m of their floor" in tag.reason


def test_the_floor_below_reached_is_not_cross_level():
    assert classify_failure(_descent(0.0, {0: 0.0, 1: 3.0})).mode != FailureMode.CROSS_LEVEL


def test_without_floor_heights_the_reported_storey_is_trusted():
    assert classify_failure(_descent(0.4, None)).mode != FailureMode.CROSS_LEVEL


def test_the_floor_margin_is_configurable():
    from objnav_mj.bench.failures import FailureConfig

    tag = classify_failure(_descent(0.4, {0: 0.0, 1: 3.0}), FailureConfig(on_floor_m=0.5))
    assert tag.mode != FailureMode.CROSS_LEVEL
