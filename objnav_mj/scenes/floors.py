"""Which geoms are the walkable floor, and their footprints: geometry decides, names help.

A floor is a geom named `floor` or `floor_*` (the generator's convention, `floor_s<k>_*` for
storey k) or, whatever its name, a plane facing up: MJCF writers usually give a scene one
`<geom type="plane">` as its ground. A plane is infinite (size 0) or as large as its visual
size, which says nothing about the house, so its footprint is that rectangle cut to the box of
the scene's other finite geoms, the walls around it: an unbounded ground never sizes a grid.
Every layer (derived metadata, validation, the simulator's grid) asks this module.
"""

from __future__ import annotations

import numpy as np
from shapely.geometry import Polygon, box
from shapely.geometry.polygon import orient

from objnav_mj.mj import mujoco
from objnav_mj.scenes.geom_extent import geom_corners

AGENT_GEOM_PREFIX = "objnav_agent"  # the simulator's own agent body, never part of a scene
UP_COSINE = 0.99
"""A plane whose normal is this close to +z is a floor (a tilted or wall plane is not)."""


def is_floor_name(name: str) -> bool:
    """The naming convention: `floor`, `floor_*` (v2 `floor_s<k>_*`)."""
    return name == "floor" or name.startswith("floor_")


def is_plane(model: mujoco.MjModel, g: int) -> bool:
    """Whether geom g is an (infinite or visually sized) plane."""
    return int(model.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_PLANE)


def _is_up_plane(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> bool:
    return is_plane(model, g) and float(data.geom_xmat[g].reshape(3, 3)[2, 2]) > UP_COSINE


def geom_names(model: mujoco.MjModel) -> list[str]:
    """Every geom's name ('' when unnamed)."""
    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]


def floor_geoms(model: mujoco.MjModel, data: mujoco.MjData) -> list[int]:
    """Floor geoms (named by the convention, or planes facing up), after mj_kinematics."""
    names = geom_names(model)
    return [
        g
        for g, name in enumerate(names)
        if not name.startswith(AGENT_GEOM_PREFIX)
        and (is_floor_name(name) or _is_up_plane(model, data, g))
    ]


def finite_box(model: mujoco.MjModel, data: mujoco.MjData) -> Polygon | None:
    """The x/y box of every finite scene geom (planes and the agent left out): what bounds a
    plane floor. None when the scene has no finite geom."""

    names = geom_names(model)
    corners = [
        geom_corners(model, data, g)[:, :2]
        for g in range(model.ngeom)
        if not is_plane(model, g) and not names[g].startswith(AGENT_GEOM_PREFIX)
    ]
    if not corners:
        return None
    pts = np.concatenate(corners)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    return box(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def plane_polygon(
    model: mujoco.MjModel, data: mujoco.MjData, g: int, bounds: Polygon | None
) -> np.ndarray | None:
    """Counter-clockwise x/y polygon (Kx2) of plane floor g: its visual rectangle (all of
    the plane when a half-size is 0) cut to `bounds`; None when nothing is left."""
    half = model.geom_size[g][:2]
    pos, rot = data.geom_xpos[g], data.geom_xmat[g].reshape(3, 3)
    if bounds is None and (half <= 0).any():
        return None  # an infinite plane with nothing around it: no footprint
    shape = bounds
    if (half > 0).all():
        local = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float)
        local[:, :2] *= half
        rect = Polygon((local @ rot.T + pos)[:, :2])
        shape = rect if bounds is None else rect.intersection(bounds)
    if shape is None or shape.is_empty or shape.geom_type != "Polygon" or shape.area <= 0:
        return None
    return np.asarray(orient(shape, 1.0).exterior.coords[:-1], dtype=np.float64)


def plane_height(data: mujoco.MjData, g: int) -> float:
    """The z of a (horizontal) plane floor: where the agent's feet stand."""
    return float(data.geom_xpos[g][2])
