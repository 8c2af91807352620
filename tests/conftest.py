"""Fixtures shared across test layers: the hand-written MuJoCo scenes of tests/sim/data as worlds
(the simulator's tests and the episode samplers' use the same ones)."""

from __future__ import annotations

from pathlib import Path

import pytest

from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.world import World

SIM_DATA = Path(__file__).parent / "sim" / "data"


@pytest.fixture(scope="session")
def sim_config() -> SimConfig:
    return SimConfig()


@pytest.fixture(scope="session")
def world(sim_config) -> World:
    """The one-storey two-room scene (tests/sim/data/two_rooms.xml)."""
    return World(SIM_DATA / "two_rooms.xml", sim_config)


@pytest.fixture(scope="session")
def two_storey_world(sim_config) -> World:
    """The two-storey house with one staircase (tests/sim/data/house_two_storey.xml)."""
    return World(SIM_DATA / "house_two_storey.xml", sim_config)
