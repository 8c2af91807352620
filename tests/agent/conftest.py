"""Shared fixtures: small intrinsics and the synthetic two-room box world."""

from __future__ import annotations

import math

import pytest

from objnav_mj.agent.synthetic import room_world
from objnav_mj.types import CameraIntrinsics


@pytest.fixture
def small_intr() -> CameraIntrinsics:
    return CameraIntrinsics(160, 120, math.radians(79.0), 0.5, 5.0)


@pytest.fixture
def world(small_intr):
    return room_world(small_intr)
