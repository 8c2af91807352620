"""The policy end to end in the synthetic two-room world (160x120 camera).

The world's boxes come with a semantic image and look like nothing the learned detector was
trained on, so the agent perceives them through `gt_noisy` (`SYNTHETIC`)."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from objnav_mj.agent import AgentConfig, make_agent
from objnav_mj.agent.synthetic import room_world
from objnav_mj.types import Action
from objnav_mj.vlm.config import VLMConfig
from objnav_mj.vlm.factory import make_backend

SYNTHETIC = {"detector": "gt_noisy"}


def _run(world, agent, goal: str, max_steps: int):
    agent.reset(goal, world.intrinsics, world.camera_height, seed=3)
    actions, blocked = [], 0
    for _ in range(max_steps):
        a = agent.act(world.observe(goal))
        actions.append(a)
        if a == Action.STOP:
            break
        blocked += world.step(a)
    return actions, blocked


def _dist_to_box(world, box) -> float:
    qx = min(max(world.pos[0], box.x0), box.x1)
    qy = min(max(world.pos[1], box.y0), box.y1)
    return math.hypot(world.pos[0] - qx, world.pos[1] - qy)


def test_init_turn_is_a_full_circle(small_intr):
    world = room_world(small_intr, with_goal=False)
    agent = make_agent(AgentConfig(**SYNTHETIC, variant="frontier"))
    actions, _ = _run(world, agent, "bed", 12)
    assert actions == [Action.TURN_LEFT] * 12
    assert [r.mode for r in agent.step_records] == ["init"] * 12


def test_frontier_agent_finds_the_bed_and_stops_near_it(box_world):
    cfg = AgentConfig(**SYNTHETIC, variant="frontier")
    agent = make_agent(cfg)
    actions, _ = _run(box_world, agent, "bed", 300)
    assert actions[-1] == Action.STOP
    bed = box_world.boxes[-1]
    assert _dist_to_box(box_world, bed) <= cfg.goal.stop_radius_m + 0.1
    assert (box_world.observe("bed").semantic == len(box_world.boxes) - 1).any()  # in view at STOP
    modes = [r.mode for r in agent.step_records]
    assert modes[0] == "init" and "explore" in modes and modes[-1] == "goal"
    reasons = [r.reason for r in agent.step_records]
    assert reasons[0] == "init_turn" and reasons[-1] == "goal_in_view_stop"
    assert "frontier" in reasons
    json.dumps([r.to_dict() for r in agent.step_records])


def test_full_agent_uses_the_vlm_value_map(box_world):
    agent = make_agent(
        AgentConfig(**SYNTHETIC, variant="full"), make_backend(VLMConfig(backend="prior"))
    )
    actions, _ = _run(box_world, agent, "bed", 300)
    recs = agent.step_records
    assert len(agent.exchanges) == len(recs)
    assert [r.vlm_exchange_id for r in recs] == list(range(len(recs)))
    snap = agent.map_snapshot()
    assert set(snap) >= {
        "obstacle",
        "explored",
        "value",
        "confidence",
        "origin_xy",
        "cells_per_metre",
    }
    assert snap["confidence"].max() > 0 and np.abs(snap["value"] - 0.5).max() > 0.05
    assert any(r.waypoint_value is not None for r in recs)
    st = agent.stats()
    assert st["vlm_calls"] == len(recs) and st["vlm_tokens"] > 0
    assert actions[-1] == Action.STOP


def test_ablation_switches_reach_the_prompt(box_world):
    cfg = AgentConfig(
        variant="full", use_action_history=False, use_map_image=False, prompt_level="none"
    )
    agent = make_agent(cfg, make_backend(VLMConfig(backend="uniform")))
    _run(box_world, agent, "bed", 15)
    ex = agent.exchanges[-1]
    assert ex["prompt_level"] == "none" and not ex["with_map"] and not ex["with_history"]
    assert ex["not_built"] == ["rgb_image", "image_sha256"]  # uniform reads no images


def test_random_walk_avoids_walls_and_moves(small_intr):
    world = room_world(small_intr, with_goal=False)
    agent = make_agent(AgentConfig(**SYNTHETIC, variant="random"))
    actions, blocked = _run(world, agent, "bed", 150)
    forwards = sum(a == Action.MOVE_FORWARD for a in actions)
    assert forwards > 30
    assert blocked <= 0.1 * forwards
    # it goes places: many distinct positions, not a spin on the spot
    assert len({tuple(np.round(r.gps, 2)) for r in agent.step_records}) > 20


def test_exploration_reaches_the_second_room(small_intr):
    world = room_world(small_intr, with_goal=False)
    agent = make_agent(AgentConfig(**SYNTHETIC, variant="frontier"))
    _run(world, agent, "bed", 120)
    snap = agent.map_snapshot()
    rows, cols = np.nonzero(snap["explored"])
    x = snap["origin_xy"][0] + (cols + 0.5) / snap["cells_per_metre"]
    # the start is world x = 1.5, so the far room (world x > 4.05) begins 2.55 m ahead
    assert (x > 3.0).sum() > 400


def test_same_seed_same_episode(box_world, small_intr):
    a1, _ = _run(
        room_world(small_intr), make_agent(AgentConfig(**SYNTHETIC, variant="frontier")), "bed", 80
    )
    a2, _ = _run(
        room_world(small_intr), make_agent(AgentConfig(**SYNTHETIC, variant="frontier")), "bed", 80
    )
    assert a1 == a2


def test_full_needs_a_vlm():
    with pytest.raises(ValueError, match="full"):
        make_agent(AgentConfig(**SYNTHETIC, variant="full"), None)


def test_agent_never_imports_the_simulator_side():
    root = Path(__file__).resolve().parents[2] / "objnav_mj" / "agent"
    bad = re.compile(r"^\s*(from|import)\s+objnav_mj\.(sim|scenes|episodes|bench)\b", re.M)
    offenders = [p.name for p in root.glob("*.py") if bad.search(p.read_text())]
    assert offenders == []
