"""Hand-made episode states for the tests of the policy's parts, and the test cameras."""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.agent.config import AgentConfig
from objnav_mj.agent.goal_memory import GoalMemory
from objnav_mj.agent.mapping import ObstacleMap
from objnav_mj.agent.navigation import Navigator
from objnav_mj.agent.state import EpisodeState
from objnav_mj.agent.stuck import StuckDetector
from objnav_mj.agent.value_map import ValueMap
from objnav_mj.constants import HFOV_DEG
from objnav_mj.types import CameraIntrinsics

SMALL_INTR = CameraIntrinsics(160, 120, math.radians(HFOV_DEG), 0.5, 5.0)
"""The benchmark camera's field of view and depth range at 160 x 120 (whole episodes)."""
INTR = CameraIntrinsics(320, 240, math.radians(HFOV_DEG), 0.5, 5.0)
"""The same at 320 x 240 (stairs and side-flight geometry need the depth rows)."""


def episode_state(config: AgentConfig, target: str = "bed", seed: int = 0) -> EpisodeState:
    """A fresh episode state with empty maps."""
    omap = ObstacleMap(config)
    return EpisodeState(
        config=config,
        rng=np.random.default_rng(seed),
        map=omap,
        values=ValueMap(config.value_map, omap.frame),
        navigator=Navigator(config.planner),
        memory=GoalMemory(config, target),
        stuck=StuckDetector(config),
    )


def paint(state: EpisodeState, x0: float, x1: float, y0: float, y1: float, layer: str) -> None:
    """Mark an agent-frame rectangle explored (and, for layer 'obstacle', an obstacle)."""
    omap = state.map
    r0, c0 = omap.frame.to_cell(x0, y0)
    r1, c1 = omap.frame.to_cell(x1, y1)
    omap.explored[r0 : r1 + 1, c0 : c1 + 1] = 1
    if layer == "obstacle":
        omap.obstacle[r0 : r1 + 1, c0 : c1 + 1] = 1
    b = omap.bounds
    b[0], b[1] = min(b[0], int(r0)), max(b[1], int(r1))
    b[2], b[3] = min(b[2], int(c0)), max(b[3], int(c1))
    omap._refresh_inflated(0, omap.frame.size, 0, omap.frame.size)


def corridor(state: EpisodeState, x0: float = -1.0, x1: float = 4.0, half_w: float = 1.0) -> None:
    """An explored corridor along x with walls on both sides and open (unknown) ends."""
    paint(state, x0, x1, -half_w, half_w, "free")
    paint(state, x0, x1, half_w, half_w + 0.1, "obstacle")
    paint(state, x0, x1, -half_w - 0.1, -half_w, "obstacle")


def run_until_stop(agent, world, goal: str, max_steps: int):  # noqa: ANN001, ANN201
    """Step a reset agent in a synthetic world until it calls STOP or `max_steps` pass; the
    last action (None when no step ran)."""
    from objnav_mj.types import Action

    action = None
    for _ in range(max_steps):
        action = agent.act(world.observe(goal))
        if action == Action.STOP:
            break
        world.step(action)
    return action
