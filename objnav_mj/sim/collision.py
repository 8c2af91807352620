"""Agent collision checks with MuJoCo's collision detection against the scene geometry.

A blocked MOVE_FORWARD stops short: the step is bisected along its segment and the agent
ends at the furthest collision-free fraction found (no sliding along walls). A contact
counts when its signed distance is negative (penetration); touching is allowed.
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.mj import mujoco
from objnav_mj.sim.scene import SimScene


def agent_collides(scene: SimScene, x: float, y: float, heading: float) -> bool:
    """Whether the agent cylinder at (x, y, heading) penetrates any collidable scene geom."""
    scene.set_agent_pose(x, y, heading)
    mujoco.mj_collision(scene.model, scene.data)
    n = scene.data.ncon
    if n == 0:
        return False
    geoms = scene.data.contact.geom[:n]
    dist = scene.data.contact.dist[:n]
    mine = (geoms[:, 0] == scene.agent_geom) | (geoms[:, 1] == scene.agent_geom)
    return bool(np.any(mine & (dist < -1e-6)))


def move_forward(
    scene: SimScene, x: float, y: float, heading: float, step: float, bisect_iters: int
) -> tuple[float, float, bool]:
    """Try to move `step` metres along `heading`; return (x, y, collided), stopping short."""
    dx, dy = math.cos(heading) * step, math.sin(heading) * step
    if not agent_collides(scene, x + dx, y + dy, heading):
        return x + dx, y + dy, False
    lo, hi = 0.0, 1.0  # lo: known free fraction, hi: known blocked fraction
    for _ in range(bisect_iters):
        mid = (lo + hi) / 2.0
        if agent_collides(scene, x + mid * dx, y + mid * dy, heading):
            hi = mid
        else:
            lo = mid
    return x + lo * dx, y + lo * dy, True
