"""Exploration strategies on hand-made maps: ranking, patrol, leads, the random walk."""

from __future__ import annotations

import math
import typing

import numpy as np
import pytest
from agent_testkit import corridor, episode_state, paint

from objnav_mj.agent.config import AgentConfig, AgentConfigError, Variant
from objnav_mj.agent.exploration import (
    STRATEGIES,
    NearestFrontier,
    RandomWalk,
    ValueMapFrontier,
    make_strategy,
)
from objnav_mj.agent.modes import Mode, Reason
from objnav_mj.types import Action

ORIGIN = np.zeros(2)


def test_every_variant_has_a_strategy_and_unknown_ones_are_refused():
    assert set(STRATEGIES) == set(typing.get_args(Variant))
    state = episode_state(AgentConfig())
    assert isinstance(make_strategy("full", state), ValueMapFrontier)
    assert isinstance(make_strategy("frontier", state), NearestFrontier)
    assert isinstance(make_strategy("random", state), RandomWalk)
    with pytest.raises(AgentConfigError, match="walk"):
        make_strategy("walk", state)


def test_nearest_frontier_takes_the_near_end_of_a_corridor():
    state = episode_state(AgentConfig(variant="frontier"))
    corridor(state, x0=-1.0, x1=4.0)
    d = NearestFrontier(state).act(ORIGIN, 0.0, blocked=False)
    assert (d.mode, d.reason) == (Mode.EXPLORE, Reason.FRONTIER)
    assert state.navigator.num_frontiers == 2
    assert state.navigator.waypoint[0] < 0  # the x = -1 end, 1 m away
    assert d.action in (Action.TURN_LEFT, Action.TURN_RIGHT)  # it is behind the agent


def test_value_map_frontier_takes_the_valued_far_end():
    state = episode_state(AgentConfig(variant="full"))
    corridor(state, x0=-1.0, x1=4.0)
    r, c = state.map.frame.to_cell(np.array([3.0, 4.5]), np.array([-1.5, 1.5]))
    state.values.value[r[0] : r[1], c[0] : c[1]] = 0.9  # the VLM liked the far end
    d = ValueMapFrontier(state).act(ORIGIN, 0.0, blocked=False)
    assert state.navigator.waypoint[0] > 3.0
    assert state.navigator.waypoint_value == pytest.approx(0.9, abs=0.05)
    assert d.action == Action.MOVE_FORWARD


def test_nothing_left_to_explore_starts_a_patrol():
    cfg = AgentConfig(variant="frontier")
    state = episode_state(cfg)
    paint(state, -3.0, 3.0, -3.0, 3.0, "free")  # a seen room, closed by walls
    for x0, x1, y0, y1 in ((-3.2, 3.2, 3.0, 3.2), (-3.2, 3.2, -3.2, -3.0)):
        paint(state, x0, x1, y0, y1, "obstacle")
    for x0, x1, y0, y1 in ((3.0, 3.2, -3.2, 3.2), (-3.2, -3.0, -3.2, 3.2)):
        paint(state, x0, x1, y0, y1, "obstacle")
    state.memory.blacklist.append((1.0, 1.0))
    strategy = NearestFrontier(state)
    d = strategy.act(ORIGIN, 0.0, blocked=False)
    assert d.reason == Reason.PATROL and d.action != Action.STOP
    assert state.navigator.num_frontiers == 0 and state.navigator.blacklist_cleared
    assert math.dist(ORIGIN, strategy.patrol_xy) >= cfg.exploration.patrol_min_distance_m - 0.1
    assert state.memory.blacklist == []  # a second pass gives every place another chance
    # the patrol target is kept while it is far away
    target = strategy.patrol_xy
    strategy.act(ORIGIN, 0.0, blocked=False)
    assert strategy.patrol_xy == target


def test_without_patrol_an_explored_house_ends_in_stop():
    state = episode_state(AgentConfig(variant="frontier", patrol_when_explored=False))
    paint(state, -3.0, 3.0, -3.0, 3.0, "free")
    for box in ((-3.2, 3.2, 3.0, 3.2), (-3.2, 3.2, -3.2, -3.0)):
        paint(state, *box, "obstacle")
    for box in ((3.0, 3.2, -3.2, 3.2), (-3.2, -3.0, -3.2, 3.2)):
        paint(state, *box, "obstacle")
    d = NearestFrontier(state).act(ORIGIN, 0.0, blocked=False)
    assert (d.action, d.reason) == (Action.STOP, Reason.EXPLORED)


def test_a_lead_is_followed_then_dropped_when_faced_without_confirmation():
    cfg = AgentConfig(variant="frontier")
    state = episode_state(cfg)
    corridor(state, x0=-1.0, x1=6.0)
    state.memory.lead_xy, state.memory.lead_until = (4.0, 0.0), 100
    strategy = NearestFrontier(state)
    d = strategy.act(ORIGIN, 0.0, blocked=False)
    assert (d.action, d.reason) == (Action.MOVE_FORWARD, Reason.LEAD)
    assert math.dist(state.navigator.waypoint, (4.0, 0.0)) <= cfg.goal.lead_radius_m
    # standing close and facing it: the unconfirmed lead is blacklisted
    here = np.array([3.0, 0.0])
    state.navigator.path = np.array([[2.9, 0.0], [3.0, 0.0]])
    d = strategy.act(here, 0.0, blocked=False)
    assert state.memory.lead_xy is None and state.memory.is_blacklisted((4.0, 0.0))
    assert d.reason in (Reason.FRONTIER, Reason.PATROL)


def test_an_expired_lead_is_dropped_without_blacklisting():
    state = episode_state(AgentConfig(variant="frontier"))
    corridor(state)
    state.step = 50
    state.memory.lead_xy, state.memory.lead_until = (3.0, 0.0), 50
    d = NearestFrontier(state).act(ORIGIN, 0.0, blocked=False)
    assert state.memory.lead_xy is None and state.memory.blacklist == []
    assert d.reason == Reason.FRONTIER


def test_random_walk_turns_when_blocked_and_keeps_turning_the_same_way():
    cfg = AgentConfig(variant="random")
    state = episode_state(cfg, seed=1)
    paint(state, -3.0, 3.0, -3.0, 3.0, "free")
    walk = RandomWalk(state)
    d = walk.act(ORIGIN, 0.0, blocked=True)
    assert d.reason == Reason.RANDOM_TURN and d.action == state.turn_dir
    assert 0 <= walk.turns_left < cfg.random_walk.random_turn_steps
    for _ in range(walk.turns_left):
        assert walk.act(ORIGIN, 0.0, blocked=False).action == d.action
    forwards = [walk.act(ORIGIN, 0.0, blocked=False).action for _ in range(200)]
    share = forwards.count(Action.MOVE_FORWARD) / len(forwards)
    assert 0.3 < share < 0.95  # mostly forward on a free floor, random turns now and then


def test_random_walk_does_not_walk_into_a_known_wall():
    state = episode_state(AgentConfig(variant="random"))
    paint(state, -3.0, 3.0, -3.0, 3.0, "free")
    paint(state, 0.3, 0.4, -1.0, 1.0, "obstacle")  # a wall 0.3 m ahead
    walk = RandomWalk(state)
    assert walk.act(ORIGIN, 0.0, blocked=False).reason == Reason.RANDOM_TURN
