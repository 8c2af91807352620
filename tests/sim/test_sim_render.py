"""Sensors: shapes, z-depth against known wall distances, depth range encoding, semantics."""

import math

import numpy as np
import pytest

from objnav_mj.sim.config import SimConfig


def _look(env, ep, x, y, heading):
    env.reset(options={"episode": ep})
    env.position = np.array([x, y])
    env.heading = heading
    return env._observe()


def test_shapes_and_dtypes(env, byo_episodes):
    obs, info = env.reset(options={"episode": byo_episodes[0]})
    assert obs["rgb"].shape == (480, 640, 3) and obs["rgb"].dtype == np.uint8
    assert obs["depth"].shape == (480, 640) and obs["depth"].dtype == np.float32
    assert obs["semantic"].shape == (480, 640) and obs["semantic"].dtype == np.int32
    assert obs["gps"].shape == (2,) and obs["compass"].shape == (1,)
    assert env.observation_space.contains(obs)


def test_depth_is_planar_distance_to_a_facing_wall(env, byo_episodes):
    # at (2, 2) facing -x the west wall's inner face (x = 0) is 2 m away along the axis
    obs = _look(env, byo_episodes[0], 2.0, 2.0, math.pi)
    row = obs["depth"][240]
    assert row[320] == pytest.approx(2.0, abs=0.01)
    # z-depth: constant across the wall, not growing towards the image edges
    assert row[100] == pytest.approx(2.0, abs=0.01) and row[540] == pytest.approx(2.0, abs=0.01)


def test_out_of_range_depth_is_zero(env, byo_episodes):
    # through the doorway from x = 0.5 the east wall is 7.5 m away: beyond max_depth 5 m
    obs = _look(env, byo_episodes[0], 0.5, 2.0, 0.0)
    assert obs["depth"][240, 320] == 0.0
    # closer than min_depth 0.5: facing the north wall from 0.3 m
    obs = _look(env, byo_episodes[0], 2.9, 3.7, math.pi / 2)
    assert obs["depth"][240, 320] == 0.0
    valid = obs["depth"][obs["depth"] > 0]
    assert valid.size == 0 or valid.min() >= 0.5


def test_horizontal_fov_is_79_degrees(env, byo_episodes):
    """Facing the west wall from 2 m, the view's half-width there is 2 tan(39.5 deg) = 1.65 m.

    Facing -x, the south wall (y = 0) is on the left: standing 1.60 m from it, the wall shows
    at the left image edge (depth < 2); at 1.70 m it is just outside the view.
    """
    cfg = SimConfig()
    assert env.intrinsics.hfov == pytest.approx(math.radians(79.0))
    assert math.degrees(cfg.vfov) == pytest.approx(63.4, abs=0.1)
    obs = _look(env, byo_episodes[0], 2.0, 1.70, math.pi)
    assert obs["depth"][240, 0] == pytest.approx(2.0, abs=0.02)
    assert obs["depth"][240, -1] == pytest.approx(2.0, abs=0.02)
    obs = _look(env, byo_episodes[0], 2.0, 1.60, math.pi)
    assert obs["depth"][240, 0] < 1.98


def test_semantic_ids_and_category_table(env, byo_episodes):
    # from (3, 2) looking towards the first chair (1, 3.2)
    obs = _look(env, byo_episodes[0], 3.0, 2.0, math.atan2(1.2, -2.0))
    ids = set(np.unique(obs["semantic"]).tolist())
    assert 1 in ids  # chair instance 1
    assert -1 in ids  # walls, floor: no instance
    table = env.agent_observation(obs).semantic_categories
    assert table[1] == "chair" and table[4] == "tv_monitor"
    exact = int((obs["semantic"] == 1).sum()) + int((obs["semantic"] == 7).sum())
    # the info figures count the goal category, from the 1/8-resolution privileged pass
    # (exact at scale 1: tests/sim/test_sim_semantic_on_demand.py)
    assert list(env._info(obs)["visible_pixels"]) == ["tv_monitor"]  # this episode's goal
    chair = next(e for e in byo_episodes if e.object_category == "chair")
    obs = _look(env, chair, 3.0, 2.0, math.atan2(1.2, -2.0))
    info = env._info(obs)
    assert list(info["visible_pixels"]) == ["chair"]
    assert info["visible_pixels"]["chair"] == info["target_pixels"]
    assert info["target_pixels"] == pytest.approx(exact, rel=0.15)
