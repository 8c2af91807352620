"""Scene metadata derived from the MJCF alone, for bring-your-own scenes without a sidecar.

Objects come from geom names (`obj<instance_id>_<category>[_<part>]`, see metadata.py), their
boxes from the compiled geoms; each floor geom (scenes/floors.py: `floor_*` by name, or a
plane facing up, bounded by the walls around it) becomes one room of type `unknown` (its
footprint), and the house bounds are the floors' extent. `objnav-bench scene-metadata`
writes this as a sidecar for the user to edit (room types, names); every command that reads a
scene uses it when the sidecar is missing.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from pydantic import ValidationError
from shapely.geometry import MultiPoint, Point
from shapely.geometry.polygon import orient

from objnav_mj.errors import format_validation_error
from objnav_mj.mj import mujoco
from objnav_mj.scenes.floors import (
    finite_box,
    floor_geoms,
    is_plane,
    plane_height,
    plane_polygon,
)
from objnav_mj.scenes.geom_extent import geom_corners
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


def _yaw(matrix: np.ndarray) -> float:
    """Heading (rad, (-pi, pi]) of a 3x3 rotation about z."""
    return float(math.atan2(matrix[1, 0], matrix[0, 0]))


def derive_metadata(model: mujoco.MjModel) -> SceneMetadata:
    """Metadata from geom names and poses; rooms are the floor geoms, of type `unknown`.
    The result meets the sidecar's limits (a 3 km floor is a SceneFileError, as in a file)."""
    try:
        return _derive(model)
    except ValidationError as exc:
        raise SceneFileError(format_validation_error(exc, "derived metadata: ", "field")) from None


def _derive(model: mujoco.MjModel) -> SceneMetadata:
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    names = [model.geom(g).name for g in range(model.ngeom)]
    known = known_categories()
    floors = floor_geoms(model, data)
    bounds = finite_box(model, data)
    footprints: list[tuple[int, np.ndarray]] = []  # (floor geom, its 3-D bounding points)
    for g in floors:
        if is_plane(model, g):
            poly = plane_polygon(model, data, g, bounds)
            if poly is not None:
                z = np.full((len(poly), 1), plane_height(data, g))
                footprints.append((g, np.hstack([poly, z])))
        else:
            footprints.append((g, geom_corners(model, data, g)))
    if footprints:
        pts = np.concatenate([p for _, p in footprints])
    elif bounds is not None:
        pts = np.array([(x, y, 0.0) for x, y in bounds.exterior.coords])
    else:
        raise SceneFileError("the scene has no geoms with a finite size to derive bounds from")
    rooms = []
    for k, (_, corners) in enumerate(footprints):
        hull = MultiPoint([tuple(p) for p in corners[:, :2]]).convex_hull
        if hull.geom_type != "Polygon":
            continue
        ring = list(orient(hull, 1.0).exterior.coords)[:-1]  # shapely closes it; Room does not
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
        floor_z=float(pts[:, 2].max()) if footprints else 0.0,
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
