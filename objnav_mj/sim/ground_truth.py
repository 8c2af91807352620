"""Ground truth of the running episode in the agent's own frame, for the privileged tools.

The privileged ceilings (the `oracle_ranked` agent's frontier costs, the `oracle` and
`oracle_rooms` VLM backends) need the true geodesic to the goal, or to the rooms where the
goal's category is usually kept. They get it through an `EpisodeTruth` that the bench binds to
its env: it reads the env's live state, so one object serves every episode the env runs, and
it turns the agent's start-relative points (its GPS frame) into world points itself, so the
agent layer only ever sees plain arrays in its own frame.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path

import numpy as np
import shapely

from objnav_mj.sim.env import ObjectNavEnv

TYPICAL_ROOM_PROBABILITY = 0.5
"""A room type is one of a category's when the scene priors put at least one instance of the
category in a room of that type with this probability or more."""


@cache
def typical_room_types(category: str, priors_file: Path) -> tuple[str, ...]:
    """Room types where the priors place `category` with probability >= TYPICAL_ROOM_PROBABILITY
    (P(at least one) over the entries of that category in the room type's object list)."""
    from objnav_mj.scenes.priors import load_priors

    out = []
    for room, prior in load_priors(priors_file).items():
        none = math.prod(1.0 - e.prob for e in prior.objects if e.category == category)
        if 1.0 - none >= TYPICAL_ROOM_PROBABILITY:
            out.append(room)
    return tuple(sorted(out))


def _priors_file(multi_storey_metadata: bool) -> Path:
    from objnav_mj.scenes.priors import PRIORS_PATH, PRIORS_V2_PATH

    return PRIORS_V2_PATH if multi_storey_metadata else PRIORS_PATH


class EpisodeTruth:
    """Live ground truth of `env`'s current episode, in the agent's start frame."""

    def __init__(self, env: ObjectNavEnv) -> None:
        self.env = env
        self._room_key: tuple | None = None  # (world, field key) of the cached room field
        self._room_field = np.zeros(0)

    # ---- frames -------------------------------------------------------------------------
    def to_world(self, points: np.ndarray) -> np.ndarray:
        """(N, 2) agent-frame points (GPS x, y) -> (N, 2) world x, y."""
        env = self.env
        pts = np.asarray(points, np.float64).reshape(-1, 2)
        cs, sn = math.cos(env.start_heading), math.sin(env.start_heading)
        x = env.start_position[0] + cs * pts[:, 0] - sn * pts[:, 1]
        y = env.start_position[1] + sn * pts[:, 0] + cs * pts[:, 1]
        return np.column_stack([x, y])

    @property
    def storey(self) -> int:
        """The storey the agent stands on (on stairs: the nearer end)."""
        return self.env.world.storey_of(self.env.z)

    # ---- geodesics ----------------------------------------------------------------------
    def geodesic(self, field: np.ndarray, world_xy: np.ndarray) -> np.ndarray:
        """Field values at world points on the agent's storey (metres; inf: no path)."""
        world = self.env.world
        z = world.storey_z(self.storey)
        pts = np.asarray(world_xy, np.float64).reshape(-1, 2)
        return np.array([world.geodesic(field, p, z) for p in pts], np.float64)

    def goal_cost(self, points: np.ndarray) -> np.ndarray:
        """`FrontierCost` of the oracle_ranked agent: metres from agent-frame points to the
        nearest goal view point."""
        return self.geodesic(self.env.goal_field, self.to_world(points))

    def room_field(self) -> np.ndarray:
        """Geodesic field to the navigable cells of every room of a type the episode's
        category is typical of (scene metadata rooms, scene priors)."""
        env = self.env
        world, meta = env.world, env.scene_metadata
        category = env.episode.object_category
        key = ("typical_rooms", category)
        if self._room_key == (id(world), key):
            return self._room_field
        types = set(typical_room_types(category, _priors_file(meta.storeys is not None)))
        pts = []
        for room in meta.rooms:
            if room.type not in types:
                continue
            k = min(int(room.storey or 0), world.num_storeys - 1)
            grid = world.grids[k]
            rows, cols = np.nonzero(grid.navigable)
            xy = grid.cell_to_world(np.column_stack([rows, cols]))
            inside = shapely.contains_xy(shapely.Polygon(room.polygon), xy[:, 0], xy[:, 1])
            xy = xy[inside]
            pts.append(np.column_stack([xy, np.full(len(xy), world.storey_z(k))]))
        cloud = np.concatenate(pts) if pts else np.zeros((0, 3))
        field = world.field_to_points(key, cloud if world.num_storeys > 1 else cloud[:, :2])
        self._room_key, self._room_field = (id(world), key), field
        return field

    # ---- the agent's true pose and free space ----------------------------------------------
    def pose(self) -> tuple[np.ndarray, float]:
        """(world x, y) and heading of the agent now."""
        return np.asarray(self.env.position, np.float64).copy(), float(self.env.heading)

    def free_run(self, origin: np.ndarray, bearing: float, max_m: float) -> np.ndarray:
        """The farthest point along a ray from `origin` that stays on navigable cells of the
        agent's storey (at most `max_m`); the origin itself when the first step is blocked."""
        grid = self.env.world.grids[self.storey]
        step = grid.cell_size / 2.0
        t = np.arange(step, max_m + 1e-9, step)
        pts = origin[None, :] + t[:, None] * np.array([math.cos(bearing), math.sin(bearing)])
        cells = grid.world_to_cell(pts)
        ok = grid.in_bounds(cells)
        free = np.zeros(len(t), bool)
        free[ok] = grid.navigable[cells[ok, 0], cells[ok, 1]]
        blocked = np.flatnonzero(~free)
        n = int(blocked[0]) if blocked.size else len(t)
        return pts[n - 1] if n > 0 else np.asarray(origin, np.float64)
