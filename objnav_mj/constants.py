"""Shared conventions every layer imports: one definition each.

The scene generator writes these names and heights, the simulator reads them; the agent side
may import this module too (it holds conventions, never ground truth).
"""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np

STOREY_HEIGHT = 3.0
"""Metres between the top surfaces of consecutive storeys' floors (storey k's floor at k * 3.0)."""

MAX_STEP_UP = 0.2
"""Largest rise the agent climbs in one move (Habitat's navmesh max climb)."""

WALKABLE_GEOM_PREFIXES: tuple[str, ...] = ("floor_", "stairs_")
"""Geoms whose top surfaces the agent walks on. `floor_s<k>_...` is a slab piece of storey k
(plain `floor_...` is storey 0); `stairs_<n>_tread_<i>` / `stairs_<n>_landing` are stair
surfaces. Other `stairs_<n>_...` parts (rail, stringer) are obstacles."""

STAIR_WALKABLE_PARTS: tuple[str, ...] = ("tread", "landing")
"""Parts of a `stairs_<n>_<part>...` geom the agent walks on; other parts are obstacles."""

# --- task vocabulary ---------------------------------------------------------------------------

TARGET_CATEGORIES: tuple[str, ...] = ("chair", "sofa", "bed", "toilet", "tv_monitor", "plant")
"""HM3D's six ObjectNav goal categories; scene geoms and episode files spell them like this."""

ROOM_TYPES: tuple[str, ...] = (
    "living_room",
    "kitchen",
    "dining_room",
    "bedroom",
    "bathroom",
    "office",
    "corridor",
)
"""Room types of generated houses as scene metadata spells them (`rooms[].type`). Text meant for a
VLM (prompts, the prior scorer's co-occurrence table) spells them with spaces: `room_words`."""


def room_words(room_type: str) -> str:
    """A room type as words (`living_room` -> `living room`), the spelling prompts use."""
    return room_type.replace("_", " ")


SCORE_KEYS: tuple[str, ...] = ("forward", "backward", "turn_left", "turn_right")
"""The four directions a VLM scores, in the order records, parsers and pictures list them."""

# --- agent body and camera (Habitat ObjectNav defaults; SimConfig's defaults) ------------------

AGENT_RADIUS = 0.18
"""Metres; the agent is a cylinder of this radius (scenes keep passages wider than 2x this)."""

AGENT_HEIGHT = 0.88
"""Metres; top of the agent cylinder and of the obstacle band it collides with."""

CAMERA_HEIGHT = 0.88
"""Metres above the floor of the egocentric RGB-D camera (looks horizontally)."""

IMAGE_WIDTH = 640
IMAGE_HEIGHT = 480
"""Pixels of the egocentric RGB-D frames."""

MAX_IMAGE_SIDE = 4096
"""Largest width or height of the egocentric frames a configuration may ask for (a frame and
its buffers scale with width x height; the renderer's offscreen buffer is twice as wide)."""

HFOV_DEG = 79.0
"""Horizontal field of view of the egocentric camera, degrees."""

MAX_CELLS_PER_METRE = 1000.0
"""Finest obstacle map the agent may build (1 mm cells) and `serve-vlm` accepts: the prior
scorer sizes its rays from it."""

MAX_MAP_CELLS_PER_SIDE = 8192
"""Largest side of the agent's obstacle map in cells (map_size_m x cells_per_metre; the
default is 1280) and of one `serve-vlm` accepts."""

MAX_ACTION_HISTORY = 1000
"""Most past actions the agent puts in a prompt or context, and `serve-vlm` accepts."""

FORWARD_STEP = 0.25
"""Metres one MOVE_FORWARD moves the agent (when nothing blocks it)."""

TURN_ANGLE_DEG = 30.0
"""Degrees one TURN_LEFT / TURN_RIGHT turns the agent."""

OBSTACLE_MIN_HEIGHT = 0.15
"""Metres above the floor where the obstacle band starts: lower things (rugs, thresholds) are
passable. The default of two settings: the simulator's collision body and ground-truth grid
(`SimConfig.obstacle_min_height`) and the agent's depth map (`agent.mapping.obstacle_min_height`,
its own perception choice, which it may tune without changing what blocks it)."""


def vertical_fov(hfov: float, width: int, height: int) -> float:
    """Vertical field of view (radians; MuJoCo's `fovy` in degrees) of a pinhole camera with
    square pixels, from its horizontal one (radians) and the image size."""
    return 2.0 * math.atan(math.tan(hfov / 2.0) * height / width)


AngleT = TypeVar("AngleT", float, np.ndarray)


def wrap_angle(a: AngleT) -> AngleT:
    """Radians wrapped to [-pi, pi); works on floats and numpy arrays alike."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi
