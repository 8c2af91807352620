"""A tiny box world with a ray-cast RGB-D-semantic camera, for agent tests and benchmarks.

Not a simulator of the benchmark (that is `objnav_mj.sim`): it exists so the agent's mapping,
planning and policy can be exercised on exact, hand-made geometry without MuJoCo.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from objnav_mj.constants import (
    AGENT_HEIGHT,
    AGENT_RADIUS,
    CAMERA_HEIGHT,
    FORWARD_STEP,
    MAX_STEP_UP,
    OBSTACLE_MIN_HEIGHT,
    TURN_ANGLE_DEG,
    wrap_angle,
)
from objnav_mj.types import Action, CameraIntrinsics, Observation


@dataclass(frozen=True)
class Box:
    """Axis-aligned box in world metres; `category` None for walls."""

    x0: float
    y0: float
    x1: float
    y1: float
    z0: float = 0.0
    z1: float = 2.5
    category: str | None = None


@dataclass
class BoxWorld:
    """Boxes, a camera and a disc-shaped agent that moves with Habitat's discrete actions."""

    boxes: list[Box]
    intrinsics: CameraIntrinsics
    camera_height: float = CAMERA_HEIGHT
    radius: float = AGENT_RADIUS
    forward_step: float = FORWARD_STEP
    turn: float = math.radians(TURN_ANGLE_DEG)
    pos: np.ndarray = field(default_factory=lambda: np.zeros(2))
    heading: float = 0.0
    z: float = 0.0  # height of the surface the agent stands on (a box top, or 0)
    gps_3d: bool = False  # observations carry (x, y, z) GPS, z from the start
    start: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        self.start = (float(self.pos[0]), float(self.pos[1]), float(self.heading))
        self.start_z = float(self.z)
        intr = self.intrinsics
        u = np.arange(intr.width, dtype=np.float64)
        v = np.arange(intr.height, dtype=np.float64)
        self._left = -(u - intr.cx) / intr.fx
        self._up = -(v - intr.cy) / intr.fy

    # ------------------------------------------------------------------ rendering
    def render(self) -> tuple[np.ndarray, np.ndarray]:
        """Planar depth (0 outside [min, max]) and instance ids (-1 none) at the pose."""
        intr = self.intrinsics
        h, w = intr.height, intr.width
        left = np.broadcast_to(self._left[None, :], (h, w))
        up = np.broadcast_to(self._up[:, None], (h, w))
        c, s = math.cos(self.heading), math.sin(self.heading)
        dx = c - s * left  # world direction per unit forward distance
        dy = s + c * left
        dz = up
        ox, oy, oz = float(self.pos[0]), float(self.pos[1]), self.z + self.camera_height
        t = np.full((h, w), np.inf)
        ids = np.full((h, w), -1, np.int32)
        with np.errstate(divide="ignore", invalid="ignore"):
            tf = np.where(dz < 0, -oz / dz, np.inf)  # floor z = 0
            t = np.minimum(t, tf)
            for i, b in enumerate(self.boxes):
                tmin = np.zeros((h, w))
                tmax = np.full((h, w), np.inf)
                for o, d, lo, hi in (
                    (ox, dx, b.x0, b.x1),
                    (oy, dy, b.y0, b.y1),
                    (oz, dz, b.z0, b.z1),
                ):
                    t1 = (lo - o) / d
                    t2 = (hi - o) / d
                    lo_t = np.where(
                        d == 0, np.where((o >= lo) & (o <= hi), -np.inf, np.inf), np.minimum(t1, t2)
                    )
                    hi_t = np.where(
                        d == 0, np.where((o >= lo) & (o <= hi), np.inf, -np.inf), np.maximum(t1, t2)
                    )
                    tmin = np.maximum(tmin, lo_t)
                    tmax = np.minimum(tmax, hi_t)
                hit = (tmax >= tmin) & (tmin > 1e-6) & (tmin < t)
                t = np.where(hit, tmin, t)
                ids = np.where(hit, i, ids)
        depth = t.astype(np.float32)  # t is the forward (planar) distance by construction
        out = (depth < intr.min_depth) | (depth > intr.max_depth) | ~np.isfinite(depth)
        depth[out] = 0.0
        return depth, ids

    def observe(self, goal: str) -> Observation:
        """The agent's observation at the current pose (start frame gps / compass)."""
        depth, ids = self.render()
        sem = np.where(ids >= 0, ids, -1).astype(np.int32)
        cats = {i: b.category for i, b in enumerate(self.boxes) if b.category is not None}
        sem = np.where(np.isin(sem, list(cats)), sem, -1).astype(np.int32)
        sx, sy, sh = self.start
        c, s = math.cos(-sh), math.sin(-sh)
        rx, ry = self.pos[0] - sx, self.pos[1] - sy
        gps = np.array([c * rx - s * ry, s * rx + c * ry], np.float32)
        if self.gps_3d:
            gps = np.array([*gps, self.z - self.start_z], np.float32)
        rgb = np.zeros((*depth.shape, 3), np.uint8)
        rgb[..., 0] = np.clip(depth * 50, 0, 255).astype(np.uint8)
        return Observation(
            rgb=rgb,
            depth=depth,
            semantic=sem,
            gps=gps,
            compass=float(wrap_angle(self.heading - sh)),
            objectgoal=goal,
            intrinsics=self.intrinsics,
            camera_height=self.camera_height,
            semantic_categories=cats,
        )

    # ------------------------------------------------------------------ motion
    def support(self, p: np.ndarray) -> float | None:
        """Height of the highest surface under p within `MAX_STEP_UP` of the agent's, up or
        down (0: ground), as the benchmark's simulator; None: a drop (the move is blocked)."""
        tops = [0.0] + [b.z1 for b in self.boxes if b.x0 <= p[0] <= b.x1 and b.y0 <= p[1] <= b.y1]
        near = [t for t in tops if abs(t - self.z) <= MAX_STEP_UP + 1e-9]
        return max(near) if near else None

    def collides(self, p: np.ndarray, z: float | None = None) -> bool:
        """Does the agent's disc at p, standing at height z (default: its own), overlap a box
        that reaches into its height band and is not a step it can climb from there?"""
        z = self.z if z is None else z
        for b in self.boxes:
            if b.z1 < z + OBSTACLE_MIN_HEIGHT or b.z0 > z + AGENT_HEIGHT or b.z1 <= z + MAX_STEP_UP:
                continue
            qx = min(max(p[0], b.x0), b.x1)
            qy = min(max(p[1], b.y0), b.y1)
            if math.hypot(p[0] - qx, p[1] - qy) < self.radius:
                return True
        return False

    def step(self, action: Action) -> bool:
        """Apply an action; returns True when a forward step was blocked."""
        if action == Action.TURN_LEFT:
            self.heading += self.turn
        elif action == Action.TURN_RIGHT:
            self.heading -= self.turn
        elif action == Action.MOVE_FORWARD:
            new = self.pos + self.forward_step * np.array(
                [math.cos(self.heading), math.sin(self.heading)]
            )
            z = self.support(new)  # on stairs the disc spans two treads: judge from the new one
            if z is None or self.collides(new, z):
                return True
            self.pos = new
            self.z = z
        return False


def room_world(intrinsics: CameraIntrinsics, size: float = 8.0, with_goal: bool = True) -> BoxWorld:
    """Two rooms joined by a 1 m door, a few obstacles, a 'bed' in the far room."""
    t = 0.1
    walls = [
        Box(-t, -t, size + t, 0.0),
        Box(-t, size, size + t, size + t),
        Box(-t, -t, 0.0, size + t),
        Box(size, -t, size + t, size + t),
        # dividing wall at x = size/2 with a door in y in [3.0, 4.0]
        Box(size / 2 - t / 2, 0.0, size / 2 + t / 2, 3.0),
        Box(size / 2 - t / 2, 4.0, size / 2 + t / 2, size),
    ]
    furniture = [
        Box(1.0, 5.5, 2.0, 6.5, 0.0, 0.75, "table"),
        Box(2.5, 1.0, 3.0, 1.5, 0.0, 0.9, "chair"),
    ]
    if with_goal:
        furniture.append(Box(6.5, 6.0, 7.8, 7.8, 0.0, 0.6, "bed"))
    world = BoxWorld(boxes=walls + furniture, intrinsics=intrinsics, pos=np.array([1.5, 2.0]))
    return world


def two_storey_world(
    intrinsics: CameraIntrinsics, goal: str = "bed", length: float = 8.0, goal_upstairs: bool = True
) -> BoxWorld:
    """A `length` x 8 m house on two floors 3 m apart: a straight flight of 18 steps (0.167 m
    rise, 0.28 m run) along the north wall rising along +x from x = 2, an upper slab with a
    railed stairwell, the goal object upstairs (or downstairs, `goal_upstairs=False`). The
    agent starts downstairs with a 3-D GPS. A `length` over 8 m leaves floor east of the
    flight's top, from which the flight down can be approached head-on."""
    size, top, n = 8.0, 3.0, 18
    rise, run, x0, y0, y1 = top / n, 0.28, 2.0, 6.8, 7.8
    x_end = x0 + n * run
    walls = [
        Box(-0.1, -0.1, length + 0.1, 0.0, 0.0, 6.0),
        Box(-0.1, size, length + 0.1, size + 0.1, 0.0, 6.0),
        Box(-0.1, -0.1, 0.0, size + 0.1, 0.0, 6.0),
        Box(length, -0.1, length + 0.1, size + 0.1, 0.0, 6.0),
    ]
    stairs = [Box(x0 + i * run, y0, x_end, y1, 0.0, (i + 1) * rise) for i in range(n)]
    slab = [
        Box(0.0, 0.0, length, y0, top - 0.1, top),
        Box(0.0, y0, x0, size, top - 0.1, top),
        Box(x_end, y0, length, size, top - 0.1, top),
        Box(0.0, y1, length, size, top - 0.1, top),
    ]
    rail = [  # along the stairwell's open side and across its lower end, as in the houses
        Box(x0, y0 - 0.1, x_end - 0.9, y0, top, top + 1.0),
        Box(x0 - 0.1, y0 - 0.1, x0, y1, top, top + 1.0),
    ]
    z_goal, z_other = (top, 0.0) if goal_upstairs else (0.0, top)
    furniture = [
        Box(1.0, 1.0, 2.6, 3.0, z_goal, z_goal + 0.6, goal),
        Box(4.0, 2.0, 4.6, 2.6, z_other, z_other + 0.9, "chair"),  # the other floor
    ]
    return BoxWorld(
        boxes=walls + stairs + slab + rail + furniture,
        intrinsics=intrinsics,
        pos=np.array([1.5, 1.5]),
        gps_3d=True,
    )
