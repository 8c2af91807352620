"""Goal mode on hand-made maps: STOP in view, near-miss STOP or give-up, the approach ring."""

from __future__ import annotations

import numpy as np
from agent_testkit import episode_state, paint

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.goal_approach import GoalApproach, approach_cell
from objnav_mj.agent.modes import Mode, Reason
from objnav_mj.agent.planner import build_plan_grid
from objnav_mj.types import Action

ORIGIN = np.zeros(2)


def _approach(distance_m: float, votes_for: int, in_view: bool = False, **cfg):
    """The agent at the origin facing +x, a candidate's front face `distance_m` ahead."""
    state = episode_state(AgentConfig(variant="frontier", **cfg))
    paint(state, -3.0, 5.0, -3.0, 3.0, "free")
    mem = state.memory
    mem.points = np.stack([np.full(20, distance_m), np.linspace(-0.3, 0.3, 20)], axis=1)
    mem.refresh_xy(ORIGIN)
    mem.votes_for = mem.streak = votes_for
    mem.in_view = in_view
    goal = GoalApproach(state)
    goal.start()
    return state, goal


def test_stop_when_the_confirmed_candidate_is_in_view_and_near():
    _, goal = _approach(0.7, votes_for=2, in_view=True)
    d = goal.act(ORIGIN, 0.0)
    assert (d.action, d.mode, d.reason) == (Action.STOP, Mode.GOAL, Reason.GOAL_IN_VIEW_STOP)


def test_in_view_but_one_frame_only_does_not_stop():
    _, goal = _approach(0.7, votes_for=1, in_view=True)
    assert goal.act(ORIGIN, 0.0).action != Action.STOP


def test_near_miss_of_a_trusted_candidate_ends_in_stop():
    cfg = AgentConfig()
    _, goal = _approach(0.7, votes_for=cfg.goal.goal_trusted_votes)
    decisions = [goal.act(ORIGIN, 0.0) for _ in range(cfg.goal.goal_near_miss_frames)]
    assert [d.action for d in decisions] == [Action.TURN_LEFT, Action.TURN_RIGHT, Action.STOP]
    assert decisions[-1].reason == Reason.GOAL_TRUSTED_STOP
    assert {d.reason for d in decisions[:-1]} == {Reason.GOAL_SEARCH}


def test_near_miss_of_a_barely_seen_candidate_gives_it_up():
    state, goal = _approach(0.7, votes_for=1)
    first = [goal.act(ORIGIN, 0.0) for _ in range(2)]
    assert all(d is not None and d.action in (Action.TURN_LEFT, Action.TURN_RIGHT) for d in first)
    assert goal.act(ORIGIN, 0.0) is None  # given up: exploration takes over
    assert state.memory.points is None and len(state.memory.blacklist) == 1
    assert state.navigator.force_replan


def test_near_but_not_facing_it_turns_towards_it():
    _, goal = _approach(0.7, votes_for=1)
    d = goal.act(ORIGIN, np.pi / 2)  # facing +y, the candidate is on the right
    assert (d.action, d.reason) == (Action.TURN_RIGHT, Reason.GOAL_FACE)


def test_a_far_candidate_is_approached_along_a_planned_path():
    state, goal = _approach(3.0, votes_for=2)
    d = goal.act(ORIGIN, 0.0)
    assert (d.action, d.reason) == (Action.MOVE_FORWARD, Reason.GOAL_APPROACH)
    end = state.navigator.path[-1]
    assert (
        3.0 - AgentConfig().goal.stop_radius_m
        <= end[0]
        <= 3.0 - AgentConfig().goal.approach_min_m + 0.1
    )


def test_give_up_after_the_step_budget():
    cfg = AgentConfig()
    state, goal = _approach(3.0, votes_for=2)
    goal.steps = cfg.goal.goal_give_up_steps
    assert goal.act(ORIGIN, 0.0) is None
    assert state.memory.xy is None and len(state.memory.blacklist) == 1


def test_give_up_when_contradicted():
    state, goal = _approach(3.0, votes_for=1)
    state.memory.votes_against = 2
    assert goal.act(ORIGIN, 0.0) is None


def test_give_up_when_no_approach_cell_is_reachable():
    state, goal = _approach(3.0, votes_for=2)
    state.map.explored[:] = 0  # nothing known: the only reachable cells are the agent's
    state.map.bounds[:] = [0, -1, 0, -1]
    paint(state, -0.05, 0.05, -0.05, 0.05, "free")
    state.memory.points = np.array([[40.0, 0.0]])  # outside the planning window
    assert goal.act(ORIGIN, 0.0) is None


def test_approach_cell_keeps_the_documented_distance_ring():
    cfg = AgentConfig(variant="frontier")
    state = episode_state(cfg)
    state.map.explored[:] = 1  # an empty, fully seen floor
    # the object's seen points: a 1 m wide front face 3 m ahead of the agent
    pts = np.stack([np.full(20, 3.0), np.linspace(-0.5, 0.5, 20)], axis=1)
    grid = build_plan_grid(state.map, ORIGIN, cfg.planner)
    lo, hi = cfg.goal.approach_min_m, cfg.goal.stop_radius_m - cfg.goal.approach_margin_m
    cell = approach_cell(grid, pts, lo, hi)
    x, y = grid.to_xy(np.array(cell[0]), np.array(cell[1]))
    d = float(np.min(np.hypot(pts[:, 0] - x, pts[:, 1] - y)))
    assert cfg.goal.approach_min_m - 0.08 <= d <= cfg.goal.stop_radius_m
    assert float(x) < 3.0  # on the agent's side, reached by the shortest path
    assert approach_cell(grid, None, lo, hi) is None


def test_start_resets_the_budget():
    _, goal = _approach(3.0, votes_for=2)
    goal.steps, goal.near_misses = 50, 2
    goal.start()
    assert (goal.steps, goal.near_misses) == (0, 0)
