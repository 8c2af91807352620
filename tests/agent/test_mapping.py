"""Obstacle map from synthetic depth: band, occlusion, inflation, local window."""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.synthetic import Box, BoxWorld
from objnav_mj.types import CameraIntrinsics


def _wall_world(intr: CameraIntrinsics, boxes: list[Box]) -> BoxWorld:
    return BoxWorld(boxes=boxes, intrinsics=intr, pos=np.array([0.0, 0.0]))


def _update(world: BoxWorld, cfg: AgentConfig) -> ObstacleMap:
    m = ObstacleMap(cfg)
    obs = world.observe("bed")
    m.update(obs.depth, obs.intrinsics, obs.camera_height, obs.gps, obs.compass)
    return m


def test_wall_ahead_is_obstacle_and_occludes(small_intr):
    cfg = AgentConfig(map_size_m=16.0, depth_stride=1)
    world = _wall_world(small_intr, [Box(2.0, -3.0, 2.2, 3.0)])
    m = _update(world, cfg)
    f = m.frame
    r, c = f.to_cell(np.array([2.02, 1.0, 3.0]), np.array([0.0, 0.0, 0.0]))
    assert m.obstacle[r[0], c[0]] == 1  # the wall's face
    assert m.explored[r[1], c[1]] == 1 and m.obstacle[r[1], c[1]] == 0  # free floor before it
    assert m.explored[r[2], c[2]] == 0  # behind the wall: occluded
    # inflation by the agent radius makes the cells just before the wall non-navigable
    rr, cc = f.to_cell(np.array([1.9, 1.6]), np.array([0.0, 0.0]))
    assert m.inflated[rr[0], cc[0]] == 1
    assert m.inflated[rr[1], cc[1]] == 0
    # nothing behind the agent was seen
    rb, cb = f.to_cell(-1.0, 0.0)
    assert m.explored[rb, cb] == 0


def test_obstacle_band(small_intr):
    cfg = AgentConfig(map_size_m=16.0, depth_stride=1)
    low = Box(1.5, -0.5, 2.0, 0.5, 0.0, 0.08)  # a rug: below the band, passable
    high = Box(1.5, 1.0, 2.0, 2.0, 1.2, 1.5)  # a shelf above the agent's height
    m = _update(_wall_world(small_intr, [low, high]), cfg)
    f = m.frame
    rows, cols = f.to_cell(np.array([1.52, 1.52]), np.array([0.0, 1.5]))
    assert m.obstacle[rows, cols].sum() == 0
    # raised into the band, the same box is an obstacle
    mid = Box(1.5, -0.5, 2.0, 0.5, 0.0, 0.5)
    m2 = _update(_wall_world(small_intr, [mid]), cfg)
    assert m2.obstacle[f.to_cell(1.52, 0.0)] == 1


def test_update_touches_only_a_local_window(small_intr):
    # the same observation on a small and on a big map changes the same number of cells
    world = _wall_world(small_intr, [Box(2.0, -3.0, 2.2, 3.0)])
    small = _update(world, AgentConfig(map_size_m=20.0))
    big = _update(world, AgentConfig(map_size_m=60.0))
    assert small.explored.sum() == big.explored.sum() > 0
    assert small.obstacle.sum() == big.obstacle.sum() > 0
    # everything it touched lies within max_depth / cos(hfov/2) of the agent
    rows, cols = np.nonzero(big.explored)
    x, y = big.frame.to_xy(rows, cols)
    reach = small_intr.max_depth / math.cos(small_intr.hfov / 2) + 0.3
    assert np.hypot(x, y).max() <= reach


def test_blind_columns_are_not_marked_free(small_intr):
    # a box closer than min_depth fills the view: nothing may be marked explored far ahead
    cfg = AgentConfig(map_size_m=16.0)
    m = _update(_wall_world(small_intr, [Box(0.3, -2.0, 0.5, 2.0)]), cfg)
    r, c = m.frame.to_cell(2.0, 0.0)
    assert m.explored[r, c] == 0


def test_mark_blocked_and_free_ahead(small_intr):
    cfg = AgentConfig(map_size_m=16.0)
    m = ObstacleMap(cfg)
    m.explored[:] = 1
    gps = np.array([0.0, 0.0])
    assert m.is_free_ahead(gps, 0.0, 0.25)
    m.mark_blocked(gps, 0.0, 0.25)
    assert not m.is_free_ahead(gps, 0.0, 0.25)
    assert m.is_free_ahead(gps, math.pi, 0.25)
    grid = m.semantic_grid(0, m.frame.size, 0, m.frame.size)
    assert set(np.unique(grid)) == {1, 2}
