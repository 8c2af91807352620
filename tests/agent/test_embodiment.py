"""One source for step, turn and radius: the run config copies the simulator's into the agent."""

from __future__ import annotations

import math

import numpy as np
import pytest
from agent_testkit import episode_state, paint

from objnav_mj.agent import make_agent
from objnav_mj.agent.exploration import RandomWalk
from objnav_mj.agent.modes import Reason
from objnav_mj.agent.synthetic import room_world
from objnav_mj.bench.config import EMBODIMENT_FIELDS, ConfigError, build_run_config
from objnav_mj.types import Action


def test_defaults_agree():
    config = build_run_config()
    for key in EMBODIMENT_FIELDS:
        assert getattr(config.agent.embodiment, key) == getattr(config.sim, key)


def test_sim_turn_angle_sets_the_agents_start_turn(small_intr):
    config = build_run_config(overrides=["sim.turn_angle_deg=15", "agent.variant=frontier"])
    assert config.agent.embodiment.turn_angle_deg == 15.0
    world = room_world(small_intr, with_goal=False)
    world.turn = math.radians(config.sim.turn_angle_deg)
    agent = make_agent(config.agent)
    agent.reset("bed", small_intr, world.camera_height, seed=0)
    actions = []
    for _ in range(26):
        a = agent.act(world.observe("bed"))
        actions.append(a)
        world.step(a)
    modes = [r.mode for r in agent.step_records]
    assert modes[:24] == ["init"] * 24 and modes[24] == "explore"  # 360 / 15 turns
    assert actions[:24] == [Action.TURN_LEFT] * 24


def test_sim_forward_step_sets_how_far_ahead_the_agent_checks():
    wall_at = 0.8  # free for two 0.25 m steps, not for two 0.5 m steps
    decisions = {}
    for step in (0.25, 0.5):
        config = build_run_config(overrides=[f"sim.forward_step={step}", "agent.variant=random"])
        assert config.agent.embodiment.forward_step == step
        state = episode_state(config.agent, seed=0)
        paint(state, -2.0, 2.0, -2.0, 2.0, "free")
        paint(state, wall_at + 0.2, wall_at + 0.3, -1.0, 1.0, "obstacle")  # inflated by 0.2
        decisions[step] = RandomWalk(state).act(np.zeros(2), 0.0, blocked=False).reason
    assert decisions == {0.25: Reason.RANDOM_WALK, 0.5: Reason.RANDOM_TURN}


def test_sim_radius_sets_the_agents_inflation():
    config = build_run_config(overrides=["sim.agent_radius=0.3"])
    assert episode_state(config.agent).map.inflate_cells == 6


def test_a_contradicting_agent_value_is_an_error():
    for key in ("agent.forward_step", "agent.embodiment.forward_step"):  # flat or sectioned
        with pytest.raises(ConfigError, match=r"agent\.embodiment\.forward_step.*sim\.forward"):
            build_run_config(overrides=["sim.forward_step=0.5", f"{key}=0.25"])
    # the same value twice is fine (a config.yaml written by a run has both)
    config = build_run_config(overrides=["sim.forward_step=0.5", "agent.forward_step=0.5"])
    assert config.agent.embodiment.forward_step == 0.5
