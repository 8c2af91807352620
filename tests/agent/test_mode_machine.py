"""The mode machine: init turn, goal entry, give-up back to explore, stuck -> backup."""

from __future__ import annotations

import math

import numpy as np
import pytest
from agent_testkit import corridor, episode_state, paint

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.exploration import make_strategy
from objnav_mj.agent.goal_approach import GoalApproach
from objnav_mj.agent.mode_machine import ModeMachine
from objnav_mj.agent.modes import Mode, Reason
from objnav_mj.types import Action

ORIGIN = np.zeros(2)


def _machine(cfg: AgentConfig, needs_vlm: bool = False):
    state = episode_state(cfg)
    corridor(state, x0=-1.0, x1=6.0)
    machine = ModeMachine(state, make_strategy(cfg.variant, state), GoalApproach(state), needs_vlm)
    return state, machine


def _step(state, machine, gps=ORIGIN, heading=0.0, blocked=False):
    d = machine.decide(gps, heading, blocked)
    state.stuck.record_action(d.action)
    state.step += 1
    return d


@pytest.mark.parametrize("turn_deg, turns", [(30.0, 12), (15.0, 24), (45.0, 8)])
def test_init_turns_a_full_circle_then_explores(turn_deg, turns):
    state, machine = _machine(AgentConfig(variant="frontier", turn_angle_deg=turn_deg))
    ds = [_step(state, machine) for _ in range(turns + 1)]
    assert [d.reason for d in ds[:turns]] == [Reason.INIT_TURN] * turns
    assert all(d.action == Action.TURN_LEFT and d.mode == Mode.INIT for d in ds[:turns])
    assert ds[-1].mode == Mode.EXPLORE and machine.mode == Mode.EXPLORE


def test_a_confirmed_candidate_ends_the_init_turn_and_a_give_up_returns_to_explore():
    state, machine = _machine(AgentConfig(variant="frontier"))
    _step(state, machine)
    mem = state.memory
    mem.points = np.stack([np.full(10, 3.0), np.linspace(-0.3, 0.3, 10)], axis=1)
    mem.refresh_xy(ORIGIN)
    mem.confirm = mem.streak = mem.votes_for = 2
    mem.lead_xy = (3.0, 0.0)
    d = _step(state, machine)
    assert d.mode == Mode.GOAL and machine.mode == Mode.GOAL
    assert mem.lead_xy is None  # the lead became the goal
    mem.votes_against = 3  # contradicted: give up within the same step
    d = _step(state, machine)
    assert d.mode == Mode.EXPLORE and machine.mode == Mode.EXPLORE
    assert mem.points is None and len(mem.blacklist) == 1
    assert machine.init_left > 0  # the interrupted init turn does not resume


def test_goal_mode_waits_for_the_vlm_when_the_variant_uses_one():
    state, machine = _machine(AgentConfig(variant="frontier"), needs_vlm=True)
    mem = state.memory
    mem.points = np.array([[3.0, 0.0], [3.0, 0.1]])
    mem.refresh_xy(ORIGIN)
    mem.confirm = 2
    assert _step(state, machine).mode == Mode.INIT
    mem.vlm_agree = True
    assert _step(state, machine).mode == Mode.GOAL


def test_stuck_starts_a_backup_that_repeats_the_last_success():
    cfg = AgentConfig(variant="frontier")
    state, machine = _machine(cfg)
    machine.mode = Mode.EXPLORE
    machine.last_success = Action.MOVE_FORWARD
    state.navigator.waypoint = (5.0, 0.0)
    for _ in range(cfg.stuck.blocked_steps):
        state.stuck.observe(state.step, ORIGIN, blocked=True)
    d = _step(state, machine)
    assert (d.mode, d.reason, d.stuck) == (Mode.BACKUP, Reason.STUCK, "blocked")
    assert d.action == Action.MOVE_FORWARD  # the way ahead is free on the map
    assert (5.0, 0.0) in state.navigator.blacklist and state.navigator.waypoint is None
    rest = [_step(state, machine) for _ in range(cfg.stuck.backup_steps - 1)]
    assert all(r.mode == Mode.BACKUP and r.reason == Reason.BACKUP for r in rest)
    after = _step(state, machine)
    assert after.mode == Mode.EXPLORE and after.stuck is None


def test_a_backup_forward_into_a_known_wall_becomes_a_turn():
    cfg = AgentConfig(variant="frontier")
    state, machine = _machine(cfg)
    paint(state, 0.3, 0.4, -1.0, 1.0, "obstacle")
    machine.mode = Mode.EXPLORE
    machine.last_success = Action.MOVE_FORWARD
    for _ in range(cfg.stuck.blocked_steps):
        state.stuck.observe(state.step, ORIGIN, blocked=True)
    d = _step(state, machine)
    assert d.stuck == "blocked" and d.action == state.turn_dir
    assert d.action in (Action.TURN_LEFT, Action.TURN_RIGHT)


def test_the_init_turn_is_not_a_turn_loop():
    cfg = AgentConfig(variant="frontier")
    state, machine = _machine(cfg)
    turns = math.ceil(360 / cfg.embodiment.turn_angle_deg)
    ds = [_step(state, machine) for _ in range(turns + 2)]
    assert all(d.stuck is None for d in ds)


def _confirmed_candidate(state, x: float) -> None:
    mem = state.memory
    mem.points = np.stack([np.full(10, x), np.linspace(-0.3, 0.3, 10)], axis=1)
    mem.refresh_xy(ORIGIN)
    mem.confirm = mem.streak = mem.votes_for = 3
    mem.in_view = True


@pytest.mark.parametrize("standing", [0.5, -0.5])
def test_no_goal_mode_and_no_stop_on_a_flight_of_stairs(standing):
    """Off the storey's floor (3-D GPS: on stairs), a candidate does not start goal mode, and
    a STOP in goal mode becomes exploration; back on a floor both work again."""
    cfg = AgentConfig(variant="frontier")
    state, machine = _machine(cfg)
    machine.init_left = 0
    _confirmed_candidate(state, 3.0)
    state.standing = standing
    d = _step(state, machine)
    assert d.mode != Mode.GOAL and machine.mode == Mode.EXPLORE
    state.standing = 0.0
    assert _step(state, machine).mode == Mode.GOAL
    _confirmed_candidate(state, 0.5)  # within the stop radius and in view: STOP on a floor
    assert _step(state, machine).action == Action.STOP
    state.standing = standing
    d = _step(state, machine)
    assert d.action != Action.STOP and d.mode == Mode.EXPLORE
    assert state.memory.points is not None  # not given up: it may be met again on a floor
