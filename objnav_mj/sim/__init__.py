"""Simulator: gymnasium ObjectNav env, renderer, navigable grid, geodesics, metrics, oracle.

Importing this package registers the gymnasium id `objnav_mj/ObjectNav-v0` (the env module
itself, with MuJoCo and GL, loads only when the env is made).
"""

from __future__ import annotations

import gymnasium as gym

ENV_ID = "objnav_mj/ObjectNav-v0"

if ENV_ID not in gym.registry:
    gym.register(id=ENV_ID, entry_point="objnav_mj.sim.env:ObjectNavEnv")
