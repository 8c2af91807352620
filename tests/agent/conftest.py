"""Shared fixtures: camera intrinsics and the synthetic two-room box world."""

from __future__ import annotations

import pytest
from agent_testkit import INTR, SMALL_INTR

from objnav_mj.agent.synthetic import BoxWorld, room_world
from objnav_mj.types import CameraIntrinsics


@pytest.fixture
def small_intr() -> CameraIntrinsics:
    """160 x 120: cheap frames for whole episodes."""
    return SMALL_INTR


@pytest.fixture
def intr() -> CameraIntrinsics:
    """320 x 240: enough depth rows for the stairs and side-flight geometry."""
    return INTR


@pytest.fixture
def box_world(small_intr) -> BoxWorld:
    return room_world(small_intr)
