"""Shared fixtures: the hand-written two-room scene, a world and an env on it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from objnav_mj.episodes.sampling_v1 import sample_scene_episodes
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.env import ObjectNavEnv
from objnav_mj.sim.world import World

DATA = Path(__file__).parent / "data"
SCENE_ID = "data/two_rooms.xml"


@pytest.fixture(scope="session")
def sim_config() -> SimConfig:
    return SimConfig()


@pytest.fixture(scope="session")
def world(sim_config) -> World:
    return World(DATA / "two_rooms.xml", sim_config)


@pytest.fixture(scope="session")
def byo_episodes(world):
    return sample_scene_episodes(world, SCENE_ID, 12, np.random.default_rng(7))


@pytest.fixture(scope="session")
def env(sim_config):
    e = ObjectNavEnv(sim_config, scenes_root=DATA.parent)
    yield e
    e.close()
