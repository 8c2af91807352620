"""Where a compiled geom is in the world: the points that bound it, for the readers that measure
scenes from their geometry (derived metadata, floors, plan drawings)."""

from __future__ import annotations

import numpy as np

from objnav_mj.mj import mujoco

_UNIT_CORNERS = np.array(
    [[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64
)


def geom_corners(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> np.ndarray:
    """World-frame points (Nx3) bounding geom g (after mj_kinematics): a mesh's vertices, else
    the 8 corners of its local bounding box (MuJoCo aligns a mesh's box with its inertia axes,
    which can be far from tight, so meshes use their vertices)."""
    if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH and model.geom_dataid[g] >= 0:
        mesh = int(model.geom_dataid[g])
        start, count = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
        local = model.mesh_vert[start : start + count].astype(np.float64)
    else:
        aabb = model.geom_aabb[g]
        local = aabb[:3] + _UNIT_CORNERS * aabb[3:]
    return local @ data.geom_xmat[g].reshape(3, 3).T + data.geom_xpos[g]
