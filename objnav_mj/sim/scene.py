"""Load a scene MJCF for simulation: add the agent body and camera, index object instances.

The scene file itself is never modified. The agent is a free body holding a cylinder that
spans the obstacle band (`obstacle_min_height` .. `agent_height`) and the egocentric camera;
its geoms sit in geom group 5, which the renderer hides, so the agent never sees itself.
Geoms named `ceiling_*` get contype = conaffinity = 0 in the compiled copy. Walkable geoms
(floors, stair treads and landings) collide only with a second agent cylinder that starts
`MAX_STEP_UP` above the agent's feet (collision bit 2): the next tread up is climbable, a
higher one (or a stair seen from under it) blocks, and the floor never touches the agent.
"""

from __future__ import annotations

import logging
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from objnav_mj.constants import MAX_STEP_UP
from objnav_mj.mj import mujoco
from objnav_mj.scenes.derive import derive_metadata
from objnav_mj.scenes.metadata import (
    KNOWN_CATEGORIES,
    OBJECT_GEOM_RE,
    SceneFileError,
    SceneMetadata,
    category_from_name,
    load_metadata,
    metadata_path_for,
)
from objnav_mj.scenes.mjcf_files import check_compiled_limits, check_mjcf_limits
from objnav_mj.sim.config import SimConfig
from objnav_mj.sim.surface import SurfaceMap, build_surface_map, walkable_kind

log = logging.getLogger(__name__)

AGENT_BODY = "objnav_agent"
AGENT_GEOM = "objnav_agent_cylinder"
AGENT_STEP_GEOM = "objnav_agent_step"
AGENT_CAMERA = "objnav_agent_camera"
AGENT_GEOM_GROUP = 5
NON_COLLIDING_PREFIXES = ("ceiling_",)
WALKABLE_COLLISION_BIT = 2
"""contype / conaffinity of walkable geoms and of the agent's step cylinder only."""
STEP_CLEARANCE = 0.01
"""The step cylinder starts this far above MAX_STEP_UP, so a full-height step still clears."""


@dataclass
class SimScene:
    """A compiled scene plus the agent, and the geom -> instance -> category tables."""

    xml_path: Path
    model: mujoco.MjModel
    data: mujoco.MjData
    metadata: SceneMetadata
    geom_instance: np.ndarray  # int32 per geom id: instance id or -1
    instance_category: dict[int, str]
    instance_geoms: dict[int, list[int]] = field(default_factory=dict)
    agent_body: int = -1
    agent_geom: int = -1
    agent_camera: int = -1
    agent_qpos_adr: int = 0
    agent_step_geom: int = -1
    surfaces: SurfaceMap | None = None
    instance_storey: dict[int, int] = field(default_factory=dict)

    def set_agent_pose(self, x: float, y: float, heading: float, z: float | None = None) -> None:
        """Place the agent's feet at (x, y, z) (z: the floor height by default) and update
        geom / camera poses."""
        adr = self.agent_qpos_adr
        half = heading / 2.0
        self.data.qpos[adr : adr + 7] = (
            x,
            y,
            self.metadata.floor_z if z is None else z,
            math.cos(half),
            0.0,
            0.0,
            math.sin(half),
        )
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_camlight(self.model, self.data)


def _add_agent(spec: mujoco.MjSpec, config: SimConfig) -> None:
    body = spec.worldbody.add_body(name=AGENT_BODY)
    body.add_freejoint()
    lo, hi = config.obstacle_min_height, config.agent_height
    body.add_geom(
        name=AGENT_GEOM,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[config.agent_radius, (hi - lo) / 2.0, 0.0],
        pos=[0.0, 0.0, (hi + lo) / 2.0],
        contype=1,
        conaffinity=1,
        group=AGENT_GEOM_GROUP,
        rgba=[0.9, 0.2, 0.2, 1.0],
        mass=1.0,
    )
    # camera looks along its -z axis with +y up: x_cam = -y_body (right), y_cam = +z_body,
    # so it looks along the body's +x (the heading); this is that rotation as a quaternion.
    step_lo = MAX_STEP_UP + STEP_CLEARANCE
    body.add_geom(
        name=AGENT_STEP_GEOM,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[config.agent_radius, (hi - step_lo) / 2.0, 0.0],
        pos=[0.0, 0.0, (hi + step_lo) / 2.0],
        contype=WALKABLE_COLLISION_BIT,
        conaffinity=WALKABLE_COLLISION_BIT,
        group=AGENT_GEOM_GROUP,
        rgba=[0.9, 0.2, 0.2, 1.0],
        mass=1.0,
    )
    cam = body.add_camera(
        name=AGENT_CAMERA, pos=[0.0, 0.0, config.camera_height], quat=[0.5, 0.5, -0.5, -0.5]
    )
    cam.fovy = math.degrees(config.vfov)


def _instance_storeys(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    metadata: SceneMetadata,
    instance_geoms: dict[int, list[int]],
    surfaces: SurfaceMap,
) -> dict[int, int]:
    """Instance id -> storey: the sidecar's `storey` when it has one, else the storey whose
    floor is the highest at or below the bottom of the instance's geoms."""
    from objnav_mj.sim.footprint import geom_world_corners

    declared = {o.instance_id: getattr(o, "storey", None) for o in metadata.objects}
    out = {}
    for iid, geoms in instance_geoms.items():
        if declared.get(iid) is not None:
            out[iid] = int(declared[iid])
            continue
        bottom = min(float(geom_world_corners(model, data, g)[:, 2].min()) for g in geoms)
        below = [k for k, z in enumerate(surfaces.storey_z) if z <= bottom + 0.5]
        out[iid] = max(below, key=lambda k: surfaces.storey_z[k]) if below else 0
    return out


def load_scene(xml_path: Path, config: SimConfig) -> SimScene:
    """Compile `xml_path` with the agent added; SceneFileError names the file on failure."""
    xml_path = Path(xml_path)
    if not xml_path.is_file():
        raise SceneFileError(f"{xml_path}: scene file not found")
    meta_path = metadata_path_for(xml_path)
    # a sidecar that exists but is no regular file (a FIFO, a directory) is an error, not absent
    metadata = load_metadata(meta_path) if os.path.lexists(meta_path) else None
    check_mjcf_limits(xml_path)  # declared sizes and named files, before MuJoCo allocates
    try:
        spec = mujoco.MjSpec.from_file(str(xml_path))
        _add_agent(spec, config)
        model = spec.compile()
    except Exception as exc:  # mujoco raises ValueError with its own parser message
        raise SceneFileError(f"{xml_path}: cannot compile MJCF: {exc}") from exc
    check_compiled_limits(xml_path, model.ngeom, model.nhfielddata, model.ntexdata)
    data = mujoco.MjData(model)
    known = set(KNOWN_CATEGORIES)
    if metadata is not None:
        known |= {o.category for o in metadata.objects}
    geom_instance = np.full(model.ngeom, -1, dtype=np.int32)
    instance_category: dict[int, str] = {}
    instance_geoms: dict[int, list[int]] = {}
    names = [
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)
    ]
    for g, name in enumerate(names):
        if name.startswith(NON_COLLIDING_PREFIXES):
            model.geom_contype[g] = 0
            model.geom_conaffinity[g] = 0
        elif walkable_kind(name) is not None:
            model.geom_contype[g] = WALKABLE_COLLISION_BIT
            model.geom_conaffinity[g] = WALKABLE_COLLISION_BIT
        m = OBJECT_GEOM_RE.match(name)
        if m is None:
            continue
        iid = int(m.group("id"))
        cat = category_from_name(m.group("rest"), known)
        if instance_category.setdefault(iid, cat) != cat:
            raise SceneFileError(
                f"{xml_path}: geom {name!r}: instance {iid} already has category "
                f"{instance_category[iid]!r}"
            )
        geom_instance[g] = iid
        instance_geoms.setdefault(iid, []).append(g)
    mujoco.mj_kinematics(model, data)
    if metadata is None:
        try:
            metadata = derive_metadata(model)
        except SceneFileError as exc:
            raise SceneFileError(f"{xml_path}: {exc}") from None
    else:
        by_id = metadata.object_by_id()
        for iid, cat in instance_category.items():
            if iid in by_id and by_id[iid].category != cat:
                raise SceneFileError(
                    f"{meta_path}: object {iid}: category {by_id[iid].category!r} but its "
                    f"geoms say {cat!r}"
                )
    # rendering for speed on CPUs: no shadows, no multisampling, a near plane of 5 cm
    model.vis.quality.shadowsize = 0
    model.vis.quality.offsamples = 0
    model.light_castshadow[:] = 0
    model.vis.global_.offwidth = max(int(model.vis.global_.offwidth), config.width)
    model.vis.global_.offheight = max(int(model.vis.global_.offheight), config.height)
    # coarser tessellation of primitives: per-draw vertex work dominates llvmpipe frame time
    # (slices 16 / stacks 8 / 1 quad per box face roughly halves it at no visible cost)
    model.vis.quality.numslices = min(int(model.vis.quality.numslices), 16)
    model.vis.quality.numstacks = min(int(model.vis.quality.numstacks), 8)
    model.vis.quality.numquads = 1
    model.vis.map.znear = 0.05 / max(model.stat.extent, 1e-6)
    model.vis.map.zfar = 50.0 / max(model.stat.extent, 1e-6)
    agent_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, AGENT_BODY)
    surfaces = build_surface_map(model, data, names, float(metadata.floor_z))
    scene = SimScene(
        xml_path=xml_path,
        model=model,
        data=data,
        metadata=metadata,
        geom_instance=geom_instance,
        instance_category=instance_category,
        instance_geoms=instance_geoms,
        agent_body=agent_body,
        agent_geom=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, AGENT_GEOM),
        agent_camera=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, AGENT_CAMERA),
        agent_qpos_adr=int(model.jnt_qposadr[model.body_jntadr[agent_body]]),
        agent_step_geom=mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, AGENT_STEP_GEOM),
        surfaces=surfaces,
        instance_storey=_instance_storeys(model, data, metadata, instance_geoms, surfaces),
    )
    log.debug("loaded %s: %d geoms, %d instances", xml_path, model.ngeom, len(instance_category))
    return scene
