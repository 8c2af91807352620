"""Frontiers, ranking with tie-break and hysteresis, and the planner on hand-made maps."""

from __future__ import annotations

import math

import numpy as np
import pytest

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.frontiers import Frontier, frontier_mask, group_frontiers
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.planner import build_plan_grid, find_frontiers, next_action
from objnav_mj.agent.selection import query_value_map, select_waypoint
from objnav_mj.types import Action


def _carve(m: ObstacleMap, x0: float, x1: float, y0: float, y1: float) -> None:
    r0, c0 = m.frame.to_cell(x0, y0)
    r1, c1 = m.frame.to_cell(x1, y1)
    m.explored[r0:r1, c0:c1] = 1


def _wall(m: ObstacleMap, x0: float, x1: float, y0: float, y1: float) -> None:
    r0, c0 = m.frame.to_cell(x0, y0)
    r1, c1 = m.frame.to_cell(x1, y1)
    m.obstacle[r0:r1, c0:c1] = 1
    m.explored[r0:r1, c0:c1] = 1
    n = m.frame.size
    m._refresh_inflated(0, n, 0, n)


def test_frontier_mask_and_grouping():
    nav = np.zeros((20, 20), bool)
    nav[5:15, 2:10] = True
    unknown = ~nav
    unknown[:, :2] = False  # the left side is a wall, not unknown
    unknown[0:5, :] = False
    unknown[15:, :] = False
    mask = frontier_mask(nav, unknown)
    groups = group_frontiers(mask, min_cells=3)
    assert len(groups) == 1
    assert set(groups[0].cols.tolist()) == {9}  # the right edge only
    assert group_frontiers(mask, min_cells=50) == []  # tiny ones are dropped


def test_frontiers_in_a_room_with_an_open_side():
    cfg = AgentConfig(map_size_m=20.0)
    m = ObstacleMap(cfg)
    _carve(m, -2.0, 2.0, -2.0, 2.0)
    _wall(m, -2.0, 2.0, -2.1, -2.0)
    _wall(m, -2.0, 2.0, 2.0, 2.1)
    _wall(m, -2.1, -2.0, -2.1, 2.1)  # only the +x side is open
    grid = build_plan_grid(m, np.array([0.0, 0.0]), cfg.planner)
    fr = find_frontiers(grid, cfg.exploration.min_frontier_cells)
    assert len(fr) == 1
    f = fr[0]
    assert f.xy[0] == pytest.approx(1.95, abs=0.1)
    assert abs(f.xy[1]) < 0.5  # waypoint near the frontier's midpoint
    assert f.distance == pytest.approx(math.hypot(*f.xy), rel=0.15)


def test_plan_goes_through_the_door():
    cfg = AgentConfig(map_size_m=20.0)
    m = ObstacleMap(cfg)
    _carve(m, -3.0, 3.0, -3.0, 3.0)
    _wall(m, 0.0, 0.1, -3.0, 1.0)  # a wall at x = 0 with a door y in [1, 2]
    _wall(m, 0.0, 0.1, 2.0, 3.0)
    start = np.array([-1.5, -1.5])
    grid = build_plan_grid(m, start, cfg.planner)
    goal = grid.to_cell(1.5, -1.5)
    assert np.isfinite(grid.dist[goal])
    path = grid.path_to(goal)
    crossing = path[np.argmin(np.abs(path[:, 0] - 0.05))]
    assert 1.0 < crossing[1] < 2.0
    assert grid.dist[goal] > 2 * math.hypot(1.5, 1.0)  # the detour, not the straight line
    # pure pursuit: facing away from the path's first leg turns; facing along it goes forward
    a_away, _ = next_action(path, start, math.pi, cfg.planner)
    assert a_away in (Action.TURN_LEFT, Action.TURN_RIGHT)
    d = path[min(8, len(path) - 1)] - start
    a_along, _ = next_action(path, start, math.atan2(d[1], d[0]), cfg.planner)
    assert a_along == Action.MOVE_FORWARD


def _fr(value: float, dist: float, xy: tuple[float, float]) -> Frontier:
    return Frontier(rows=np.array([0]), cols=np.array([0]), xy=xy, distance=dist, value=value)


def test_select_waypoint_value_first_then_distance_then_hysteresis():
    cfg = AgentConfig(value_tie_margin=0.05, hysteresis_margin=0.1)
    far_good = _fr(0.8, 6.0, (6.0, 0.0))
    near_ok = _fr(0.78, 2.0, (0.0, 2.0))
    bad = _fr(0.3, 0.5, (0.5, 0.0))
    # value first; within the tie margin the nearer one wins
    assert select_waypoint([far_good, near_ok, bad], None, cfg.exploration) is near_ok
    cfg2 = AgentConfig(value_tie_margin=0.0, hysteresis_margin=0.1)
    assert select_waypoint([far_good, near_ok, bad], None, cfg2.exploration) is far_good
    # hysteresis: the previous target is kept while the new best is not better by the margin
    assert select_waypoint([far_good, near_ok, bad], (0.05, 2.0), cfg2.exploration) is near_ok
    better = _fr(0.95, 6.0, (6.0, 0.0))
    assert select_waypoint([better, near_ok, bad], (0.05, 2.0), cfg2.exploration) is better
    assert select_waypoint([], None, cfg.exploration) is None


def test_query_value_map_is_the_median_near_the_frontier():
    values = np.full((10, 10), 0.5)
    values[2, 2:7] = [0.1, 0.9, 0.9, 0.9, 0.2]
    f = Frontier(rows=np.full(5, 2), cols=np.arange(2, 7))
    assert query_value_map(f, values, 0) == pytest.approx(0.9)
    assert 0.5 <= query_value_map(f, values, 1) <= 0.9
