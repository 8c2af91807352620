"""View points: navigable positions near an object from which the camera can actually see it.

For every instance the candidates are navigable cells on a `view_point_spacing` lattice within
`view_point_radius` of the instance's footprint (union of its geoms seen from above). A
candidate is kept when at least one ray from the camera (cell centre, `camera_height` above the
floor) to a sample point of the object first hits one of the object's own geoms, and the point
lies inside the camera's vertical field of view (the agent can turn, not tilt). With a 0.1 m
lattice and a 0.1 m success radius the success disks cover the whole visible area. In a scene
with storeys, an instance's view points lie on its own storey's floor (stairs excluded).
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage

from objnav_mj.mj import mujoco
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.footprint import geom_footprint
from objnav_mj.sim.grid import NavigableGrid
from objnav_mj.sim.scene import SimScene

_MAX_TARGETS = 40


def instance_footprint_mask(scene: SimScene, grid: NavigableGrid, instance_id: int) -> np.ndarray:
    """Cells covered by any geom of the instance, seen from above."""
    fps = [geom_footprint(scene.model, scene.data, g) for g in scene.instance_geoms[instance_id]]
    return grid.rasterise([f for f in fps if f is not None])


def target_points(scene: SimScene, instance_id: int) -> np.ndarray:
    """Sample points on an instance: each geom's centre and four points inside its box."""
    pts = []
    geoms = sorted(
        scene.instance_geoms[instance_id],
        key=lambda g: -float(np.prod(scene.model.geom_aabb[g][3:] + 1e-3)),
    )
    for g in geoms:
        aabb = scene.model.geom_aabb[g]
        rot = scene.data.geom_xmat[g].reshape(3, 3)
        centre = scene.data.geom_xpos[g] + rot @ aabb[:3]
        pts.append(centre)
        for axis in (0, 1):
            for sign in (-1.0, 1.0):
                offset = np.zeros(3)
                offset[axis] = sign * 0.6 * aabb[3 + axis]
                pts.append(centre + rot @ offset)
    return np.array(pts[:_MAX_TARGETS])


def lattice_mask(grid: NavigableGrid, spacing: float) -> np.ndarray:
    """Cells on the view-point lattice (every k-th row and column of the grid)."""
    k = max(1, int(round(spacing / grid.cell_size)))
    mask = np.zeros(grid.shape, dtype=bool)
    mask[::k, ::k] = True
    return mask


def first_hits(
    scene: SimScene, eye: np.ndarray, directions: np.ndarray, cutoff: float
) -> tuple[np.ndarray, np.ndarray]:
    """(geom id, distance) of the first geom each unit ray from `eye` hits within `cutoff`
    (-1 where none), static geoms included and the agent's own body excluded."""
    n = len(directions)
    geomid = np.full(n, -1, dtype=np.int32)
    dist = np.zeros(n, dtype=np.float64)
    mujoco.mj_multiRay(
        scene.model,
        scene.data,
        np.asarray(eye, dtype=np.float64),
        np.ascontiguousarray(directions, dtype=np.float64).reshape(-1),
        None,
        True,
        scene.agent_body,
        geomid,
        dist,
        None,
        n,
        cutoff,
    )
    return geomid, dist


def visible_from(
    scene: SimScene, eye: np.ndarray, targets: np.ndarray, instance_id: int, vfov: float
) -> bool:
    """Whether any target point is the first thing hit from `eye` inside the vertical FOV."""
    vec = targets - eye
    horiz = np.hypot(vec[:, 0], vec[:, 1])
    elev = np.arctan2(vec[:, 2], np.maximum(horiz, 1e-9))
    vec = vec[np.abs(elev) <= vfov / 2.0]
    if len(vec) == 0:
        return False
    vec = vec / np.linalg.norm(vec, axis=1, keepdims=True)
    geomid, _ = first_hits(scene, eye, vec, 50.0)
    hit = geomid[geomid >= 0]
    return bool(np.any(scene.geom_instance[hit] == instance_id))


def compute_view_points(
    scene: SimScene, grid: NavigableGrid, config: SimConfig, instance_ids: list[int] | None = None
) -> dict[int, np.ndarray]:
    """Instance id -> (N, 2) world x, y of its view points (lattice order, deterministic)."""
    ids = sorted(scene.instance_geoms) if instance_ids is None else list(instance_ids)
    lattice = lattice_mask(grid, config.view_point_spacing) & grid.navigable
    if grid.height is not None:  # a storey's grid: view points on its floor, not on stairs
        lattice &= np.abs(grid.height - grid.floor_z) < 1e-3
    eye_z = grid.floor_z + config.camera_height
    vfov = config.vfov
    out: dict[int, np.ndarray] = {}
    reach = config.view_point_radius
    for iid in ids:
        fp = instance_footprint_mask(scene, grid, iid)
        if not fp.any():
            out[iid] = np.zeros((0, 2))
            continue
        near = ndimage.distance_transform_edt(~fp) * grid.cell_size <= reach
        cells = np.argwhere(near & lattice)
        targets = target_points(scene, iid)
        keep = []
        for cell in cells:
            xy = grid.cell_to_world(cell)
            eye = np.array([xy[0], xy[1], eye_z])
            if visible_from(scene, eye, targets, iid, vfov):
                keep.append(xy)
        out[iid] = np.array(keep).reshape(-1, 2)
    return out
