"""Scene metadata derived from the MJCF alone, for bring-your-own scenes without a sidecar.

Objects come from geom names (`obj<instance_id>_<category>[_<part>]`, see metadata.py), their
boxes from the compiled geoms; each walkable `floor_*` geom becomes one room of type `unknown`
(its footprint), and the house bounds are the floors' extent. `objnav-bench scene-metadata`
writes this as a sidecar for the user to edit (room types, names); every command that reads a
scene uses it when the sidecar is missing.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from shapely.geometry import MultiPoint, Point
from shapely.geometry.polygon import orient

from objnav_mj.mj import mujoco
from objnav_mj.scenes.metadata import (
    OBJECT_GEOM_RE,
    Room,
    SceneFileError,
    SceneMetadata,
    SceneObject,
    category_from_name,
    known_categories,
    load_metadata,
    metadata_path_for,
)
from objnav_mj.scenes.scene_model import load_model

UNKNOWN_ROOM = "unknown"
"""Room type of a derived room (the MJCF does not say what a room is)."""

AGENT_GEOM_PREFIX = "objnav_agent"  # the simulator's own agent body, never part of a scene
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


def is_floor_geom(name: str) -> bool:
    """A walkable storey slab (`floor_*`, v2 `floor_s<k>_*`), the rooms of a derived sidecar."""
    return name.startswith("floor_")


def _yaw(matrix: np.ndarray) -> float:
    """Heading (rad, (-pi, pi]) of a 3x3 rotation about z."""
    return float(math.atan2(matrix[1, 0], matrix[0, 0]))


def derive_metadata(model: mujoco.MjModel) -> SceneMetadata:
    """Metadata from geom names and poses; rooms are the floor geoms, of type `unknown`."""
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    names = [model.geom(g).name for g in range(model.ngeom)]
    known = known_categories()
    floors = [g for g, n in enumerate(names) if is_floor_geom(n)]
    scene_geoms = [
        g
        for g, n in enumerate(names)
        if not n.startswith(AGENT_GEOM_PREFIX) and model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE
    ]
    extent = floors or scene_geoms
    if not extent:
        raise SceneFileError("the scene has no geoms with a finite size to derive bounds from")
    pts = np.concatenate([geom_corners(model, data, g) for g in extent])
    rooms = []
    for k, g in enumerate(floors):
        hull = MultiPoint([tuple(p) for p in geom_corners(model, data, g)[:, :2]]).convex_hull
        if hull.geom_type != "Polygon":
            continue
        ring = list(orient(hull, 1.0).exterior.coords)[
            :-1
        ]  # shapely closes the ring; Room does not
        rooms.append(
            Room(id=k, type=UNKNOWN_ROOM, polygon=[(round(x, 4), round(y, 4)) for x, y in ring])
        )
    shapes = {r.id: MultiPoint(r.polygon).convex_hull for r in rooms}
    instances: dict[int, tuple[str, list[int]]] = {}
    for g, name in enumerate(names):
        m = OBJECT_GEOM_RE.match(name)
        if m is None:
            continue
        iid = int(m.group("id"))
        category = category_from_name(m.group("rest"), known)
        instances.setdefault(iid, (category, []))[1].append(g)
    objects = []
    for iid in sorted(instances):
        category, geoms = instances[iid]
        corners = np.concatenate([geom_corners(model, data, g) for g in geoms])
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        body = int(model.geom_bodyid[geoms[0]])
        rot = data.xmat[body] if body != 0 else data.geom_xmat[geoms[0]]
        centre = Point(float(lo[0] + hi[0]) / 2, float(lo[1] + hi[1]) / 2)
        room_id = next((rid for rid, shape in shapes.items() if shape.covers(centre)), -1)
        objects.append(
            SceneObject(
                instance_id=iid,
                category=category,
                room_id=room_id,
                position=tuple(float(v) for v in (lo + hi) / 2.0),
                yaw=_yaw(np.asarray(rot).reshape(3, 3)),
                aabb_min=tuple(float(v) for v in lo),
                aabb_max=tuple(float(v) for v in hi),
            )
        )
    return SceneMetadata(
        generator_version="derived from the MJCF",
        floor_z=float(pts[:, 2].max()) if floors else 0.0,
        bounds_min=(float(pts[:, 0].min()), float(pts[:, 1].min())),
        bounds_max=(float(pts[:, 0].max()), float(pts[:, 1].max())),
        rooms=rooms,
        objects=objects,
    )


def scene_metadata(xml_path: Path, model: mujoco.MjModel | None = None) -> SceneMetadata:
    """The scene's sidecar when it has one, else metadata derived from its MJCF."""
    xml_path = Path(xml_path)
    sidecar = metadata_path_for(xml_path)
    if sidecar.is_file():
        return load_metadata(sidecar)
    if model is None:
        model = load_model(xml_path)
    try:
        return derive_metadata(model)
    except SceneFileError as exc:
        raise SceneFileError(f"{xml_path}: {exc}") from None


def has_sidecar(xml_path: Path) -> bool:
    """Whether the scene carries its own metadata file."""
    return metadata_path_for(Path(xml_path)).is_file()
