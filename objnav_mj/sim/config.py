"""Typed simulator configuration; defaults are Habitat's ObjectNav constants (docs/design.md)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from objnav_mj.constants import (
    AGENT_HEIGHT,
    AGENT_RADIUS,
    CAMERA_HEIGHT,
    FORWARD_STEP,
    HFOV_DEG,
    IMAGE_HEIGHT,
    IMAGE_WIDTH,
    MAX_IMAGE_SIDE,
    OBSTACLE_MIN_HEIGHT,
    TARGET_CATEGORIES,
    TURN_ANGLE_DEG,
    vertical_fov,
)
from objnav_mj.errors import ObjnavError
from objnav_mj.sim.reward import RewardConfig
from objnav_mj.types import CameraIntrinsics

MAX_EPISODE_STEPS = 100_000
"""Most steps an episode may be given (every step is recorded; ObjectNav's budget is 500)."""


class SimConfigError(ObjnavError, ValueError):
    """A simulator configuration value is invalid; the message names the key."""


class SimConfig(BaseModel):
    """Everything that changes what the simulator computes (sensor, agent, task rules)."""

    model_config = ConfigDict(extra="forbid")

    # sensors
    width: int = Field(IMAGE_WIDTH, gt=0, le=MAX_IMAGE_SIDE)
    height: int = Field(IMAGE_HEIGHT, gt=0, le=MAX_IMAGE_SIDE)
    hfov_deg: float = Field(HFOV_DEG, gt=0.0, lt=180.0)
    min_depth: float = Field(0.5, ge=0.0)
    max_depth: float = Field(5.0, gt=0.0)
    semantic: bool = Field(
        True,
        description="observations carry the full-resolution semantic image unless the runner "
        "says no consumer reads it this step (ObjectNavEnv.semantic_needed)",
    )
    privileged_semantic_scale: int = Field(
        8,
        ge=1,
        description="info target_pixels/visible_pixels come from a semantic pass at "
        "(width/s)x(height/s), counts scaled back to full-resolution pixels; 1 = exact",
    )
    gps_dimensionality: Literal[2, 3] = Field(
        2, description="GPS components: 2 (x forward, y left) or 3 (+ z up), as Habitat's GPS"
    )
    # agent and actions
    forward_step: float = Field(FORWARD_STEP, gt=0.0)
    turn_angle_deg: float = Field(TURN_ANGLE_DEG, gt=0.0, lt=180.0)
    agent_radius: float = Field(AGENT_RADIUS, gt=0.0)
    agent_height: float = Field(AGENT_HEIGHT, gt=0.0)
    camera_height: float = Field(CAMERA_HEIGHT, gt=0.0)
    obstacle_min_height: float = Field(
        OBSTACLE_MIN_HEIGHT,
        ge=0.0,
        description="bottom of the agent body's collision band and of the ground-truth grid's "
        "obstacles: lower floor objects are passable (the agent's map has its own setting)",
    )
    collision_bisect_iters: int = Field(6, ge=0, le=20)
    look_actions: bool = Field(False, description="add Habitat's LOOK_UP / LOOK_DOWN actions")
    look_angle_deg: float = Field(30.0, gt=0.0, lt=90.0)
    max_pitch_deg: float = Field(60.0, ge=0.0, lt=90.0, description="camera tilt limit")
    # task
    max_steps: int = Field(500, gt=0, le=MAX_EPISODE_STEPS)
    success_distance: float = Field(0.1, gt=0.0)
    view_point_radius: float = Field(1.0, gt=0.0)
    view_point_spacing: float = Field(0.1, gt=0.0)
    grid_cell_size: float = Field(0.05, gt=0.0, le=0.05)
    goal_categories: list[str] = Field(default_factory=lambda: list(TARGET_CATEGORIES))
    reward: RewardConfig = Field(default_factory=RewardConfig)

    @model_validator(mode="after")
    def _check_ranges(self) -> SimConfig:
        if self.max_depth <= self.min_depth:
            raise ValueError(f"max_depth {self.max_depth} must exceed min_depth {self.min_depth}")
        if self.obstacle_min_height >= self.agent_height:
            raise ValueError("obstacle_min_height must be below agent_height")
        s = self.privileged_semantic_scale
        if self.width % s or self.height % s:
            raise ValueError(
                f"privileged_semantic_scale {s} must divide width {self.width} and "
                f"height {self.height}"
            )
        return self

    def agent_sensors(self) -> dict[str, list[int]]:
        """Sensor name -> shape of what the agent observes (recorded in every run's config)."""
        return {
            "rgb": [self.height, self.width, 3],
            "depth": [self.height, self.width],
            **({"semantic": [self.height, self.width]} if self.semantic else {}),
            "gps": [self.gps_dimensionality],
            "compass": [1],
            "objectgoal": [1],
        }

    @property
    def hfov(self) -> float:
        """Horizontal field of view in radians."""
        return math.radians(self.hfov_deg)

    @property
    def vfov(self) -> float:
        """Vertical field of view (MuJoCo's fovy) implied by hfov and the aspect ratio."""
        return vertical_fov(self.hfov, self.width, self.height)

    @property
    def intrinsics(self) -> CameraIntrinsics:
        """The agent camera's pinhole model (what `Observation.intrinsics` carries)."""
        return CameraIntrinsics(self.width, self.height, self.hfov, self.min_depth, self.max_depth)

    @property
    def turn_angle(self) -> float:
        """Turn per TURN_LEFT / TURN_RIGHT in radians."""
        return math.radians(self.turn_angle_deg)
