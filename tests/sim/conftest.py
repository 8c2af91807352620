"""Shared fixtures: episodes and an env on the hand-written two-room scene (its world: the
root conftest)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from objnav_mj.episodes.sampling_v1 import sample_scene_episodes
from objnav_mj.sim.env import ObjectNavEnv

DATA = Path(__file__).parent / "data"
SCENE_ID = "data/two_rooms.xml"


@pytest.fixture(scope="session")
def byo_episodes(world):
    return sample_scene_episodes(world, SCENE_ID, 12, np.random.default_rng(7))


@pytest.fixture(scope="session")
def env(sim_config):
    e = ObjectNavEnv(sim_config, scenes_root=DATA.parent)
    yield e
    e.close()
