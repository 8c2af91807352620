"""Plain data types shared by the simulator side and the agent side.

This module is the only thing `objnav_mj.agent` and `objnav_mj.vlm` share with the simulator:
it holds what an agent may observe, never ground truth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum

import numpy as np

from objnav_mj.constants import TARGET_CATEGORIES, vertical_fov

__all__ = [
    "TARGET_CATEGORIES",  # re-exported: defined in objnav_mj.constants
    "Action",
    "CameraIntrinsics",
    "Detection",
    "Observation",
]


class Action(IntEnum):
    """Discrete ObjectNav actions, numbered as in Habitat."""

    STOP = 0
    MOVE_FORWARD = 1
    TURN_LEFT = 2
    TURN_RIGHT = 3
    LOOK_UP = 4  # only with SimConfig.look_actions
    LOOK_DOWN = 5


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics of the egocentric RGB-D camera (pixels, metres, radians)."""

    width: int
    height: int
    hfov: float
    min_depth: float
    max_depth: float

    @property
    def fx(self) -> float:
        """Focal length in pixels along x."""
        return self.width / (2.0 * math.tan(self.hfov / 2.0))

    @property
    def fy(self) -> float:
        """Square pixels: same focal length along y."""
        return self.fx

    @property
    def cx(self) -> float:
        """Principal point x (image centre)."""
        return (self.width - 1) / 2.0

    @property
    def cy(self) -> float:
        """Principal point y (image centre)."""
        return (self.height - 1) / 2.0

    @property
    def vfov(self) -> float:
        """Vertical field of view implied by hfov and the aspect ratio."""
        return vertical_fov(self.hfov, self.width, self.height)


@dataclass
class Observation:
    """One egocentric observation, everything the agent is allowed to see.

    - rgb: uint8 HxWx3; depth: float32 HxW metres, 0.0 where out of [min_depth, max_depth];
    - semantic: int32 HxW instance id, -1 for none; semantic_categories maps id -> category
      (the agent reads it only through its detector);
    - gps: (x, y) metres of the agent relative to its start pose, in the start frame
      (x forward at start, y left); compass: heading relative to start, radians, CCW positive;
    - camera_height: metres above the floor; camera_pitch: radians, positive up (0 unless
      the LOOK_UP / LOOK_DOWN actions are enabled).
    """

    rgb: np.ndarray
    depth: np.ndarray
    semantic: np.ndarray
    gps: np.ndarray
    compass: float
    objectgoal: str
    intrinsics: CameraIntrinsics
    camera_height: float
    semantic_categories: dict[int, str] = field(default_factory=dict)
    camera_pitch: float = 0.0


def needs_semantic(consumer: object) -> bool:
    """Whether an agent or detector reads `Observation.semantic` in its next step.

    Rendering the semantic image costs as much as the RGB-D frame, so the runner asks before
    every step and the simulator renders it only when this is True. A consumer declares it
    with a `needs_semantic` attribute or property (it may change from step to step); one that
    declares nothing is assumed to read it.
    """
    return bool(getattr(consumer, "needs_semantic", True))


@dataclass(frozen=True)
class Detection:
    """An object detection in the current frame, as the agent's detector reports it."""

    category: str
    confidence: float
    mask: np.ndarray  # bool HxW
    box: tuple[int, int, int, int] | None = None
    """(row0, row1, col0, col1), half-open: pixels that hold every True pixel of `mask`, when
    the detector knows them (readers then look inside it only); None: the whole frame."""
