"""Per-episode facts that make an episode easy or hard: shared by the v2 sampler (which
rejects easy starts) and `split-stats` (which reports them), so both measure the same thing.

- `goal_visible_from_start`: rays from the start camera over a full 360 deg turn, at the
  sensor's vertical field of view and up to its range (`max_depth`, or a range given: the
  camera renders farther than it measures depth), with the angular step of `pixel_stride`
  pixels; True when any ray first hits an instance of the goal category.
- `room_at` / `start_room_has_goal`: the metadata room (on the start's storey) holding the
  start, and whether a goal instance stands in it.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import Point, Polygon

from objnav_mj.sim.viewpoints import first_hits
from objnav_mj.sim.world import World

PIXEL_STRIDE = 4
"""Angular step of the visibility rays in pixels: 4 pixels are 4 cm at the 5 m depth range,
smaller than any goal category's objects."""


def _ray_directions(world: World, stride: int) -> np.ndarray:
    cfg = world.config
    step = cfg.hfov / cfg.width * stride
    az = np.arange(0.0, 2.0 * math.pi, step)
    focal = (cfg.height / 2.0) / math.tan(cfg.vfov / 2.0)
    rows = np.arange(stride / 2.0, cfg.height, stride) - cfg.height / 2.0
    el = np.arctan(rows / focal)
    a, e = np.meshgrid(az, el)
    dirs = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1)
    return dirs.reshape(-1, 3)


def goal_visible_from_start(
    world: World,
    start_xyz: tuple[float, float, float],
    instance_ids: list[int],
    stride: int = 0,
    max_range: float | None = None,
) -> bool:
    """Whether any of the instances is the first thing hit by a camera ray from the start over
    a full turn (within `max_range`, by default the sensor's depth range)."""
    scene, cfg = world.scene, world.config
    reach = cfg.max_depth if max_range is None else max_range
    dirs = _ray_directions(world, stride or PIXEL_STRIDE)
    eye = np.array([start_xyz[0], start_xyz[1], start_xyz[2] + cfg.camera_height])
    geomid, dist = first_hits(scene, eye, dirs, reach)
    hit = geomid[(geomid >= 0) & (dist <= reach)]
    return bool(np.isin(scene.geom_instance[hit], list(instance_ids)).any())


def room_at(world: World, xy: tuple[float, float], storey: int) -> int | None:
    """Id of the metadata room on `storey` that contains xy (None: outside every room)."""
    p = Point(float(xy[0]), float(xy[1]))
    for room in world.scene.metadata.rooms:
        if int(getattr(room, "storey", 0) or 0) != storey:
            continue
        if len(room.polygon) >= 3 and Polygon(room.polygon).buffer(1e-6).contains(p):
            return room.id
    return None


def start_room_has_goal(
    world: World, start_xy: tuple[float, float], storey: int, instance_ids: list[int]
) -> bool:
    """Whether a goal instance stands in the room the start lies in (False without rooms)."""
    room = room_at(world, start_xy, storey)
    if room is None:
        return False
    objects = world.scene.metadata.object_by_id()
    return any(i in objects and objects[i].room_id == room for i in instance_ids)
