"""MJCF building blocks every generator's writer shares (MuJoCo's spec API, MjSpec): the empty
house spec with its renderer settings and shared materials, rounded numbers, surface materials,
structural boxes and furniture bodies.

Objects are static bodies `obj<id>_<category>` whose geoms are `obj<id>_<category>_<part>`.
Shadows and multisampling are off because on CPU renderers they cost 40-60x.
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.mj import mujoco
from objnav_mj.scenes.furniture_parts import (
    LAMPSHADE_MATERIAL,
    MIRROR_MATERIAL,
    SCREEN_MATERIAL,
    Part,
)
from objnav_mj.scenes.placement import ObjectInstance
from objnav_mj.scenes.plan_model import Rect
from objnav_mj.scenes.styles import SurfaceStyle

CEILING_HEIGHT = 2.6
FLOOR_THICKNESS = 0.05
TEXTURE_SIZE = 64
MAX_LIGHTS = 8  # MuJoCo's OpenGL renderer uses at most 8 lights
FURNITURE_MATERIAL = "mat_furniture"  # matte finish; each geom's rgba sets its colour

_GEOM = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
}
_AXIS_QUAT = {
    "z": None,
    "x": [math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0],
    "y": [math.cos(math.pi / 4), math.sin(math.pi / 4), 0.0, 0.0],
}
_BUILTIN = {
    "checker": mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
    "flat": mujoco.mjtBuiltin.mjBUILTIN_FLAT,
}
_MARK = {
    "none": mujoco.mjtMark.mjMARK_NONE,
    "edge": mujoco.mjtMark.mjMARK_EDGE,
    "random": mujoco.mjtMark.mjMARK_RANDOM,
}


def rnd(values: object, nd: int = 4) -> list[float]:
    """`values` as a list of floats rounded to `nd` decimals (-0.0 as 0.0): stable MJCF bytes."""
    return [round(float(v), nd) + 0.0 for v in np.atleast_1d(np.asarray(values, dtype=float))]


def add_surface_material(
    spec: mujoco.MjSpec,
    name: str,
    style: SurfaceStyle,
    rgba: list[float],
    specular: float = 0.1,
    emission: float = 0.0,
) -> None:
    """A textured material `name` (its texture `tex_<name>`) in a room's surface style."""
    tex = spec.add_texture(
        name=f"tex_{name}",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=_BUILTIN[style.builtin],
        rgb1=rnd(style.rgb1, 3),
        rgb2=rnd(style.rgb2, 3),
        mark=_MARK[style.mark],
        markrgb=rnd(style.markrgb, 3),
        random=style.random,
        width=TEXTURE_SIZE,
        height=TEXTURE_SIZE,
    )
    mat = spec.add_material(
        name=name,
        texrepeat=rnd(style.repeat, 3),
        texuniform=True,
        rgba=rgba,
        specular=specular,
        shininess=0.2,
        emission=emission,
    )
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = tex.name


def box_geom(
    body: mujoco.MjsBody, name: str, rect: Rect, z0: float, z1: float, material: str
) -> None:
    """A colliding structural box over `rect` from z0 to z1 (floors, walls, ceilings)."""
    body.add_geom(
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=rnd([0.5 * (rect.x0 + rect.x1), 0.5 * (rect.y0 + rect.y1), 0.5 * (z0 + z1)]),
        size=rnd([0.5 * rect.width, 0.5 * rect.depth, 0.5 * (z1 - z0)]),
        material=material,
        contype=1,
        conaffinity=1,
        group=0,
    )


LATHE_SECTIONS = 12  # facets around a revolved mesh


def _lathe_mesh(spec: mujoco.MjSpec, name: str, part: Part) -> None:
    """Revolve a lathe part's profile into a closed triangle mesh asset (trimesh)."""
    import trimesh

    ring = [(0.0, part.profile[0][1]), *part.profile, (0.0, part.profile[-1][1])]
    mesh = trimesh.creation.revolve(np.array(ring, dtype=float), sections=LATHE_SECTIONS)
    spec.add_mesh(
        name=name,
        uservert=rnd(mesh.vertices.ravel()),
        userface=[int(i) for i in mesh.faces.ravel()],
    )


def _part_geom(
    body: mujoco.MjsBody,
    prefix: str,
    part: Part,
    collide: bool,
    spec: mujoco.MjSpec | None = None,
) -> None:
    kwargs = {}
    if part.kind == "lathe":
        if spec is None:
            raise ValueError(f"part {prefix}_{part.name}: a lathe part needs the spec")
        mesh_name = f"mesh_{prefix}_{part.name}"
        _lathe_mesh(spec, mesh_name, part)
        geom = body.add_geom(
            name=f"{prefix}_{part.name}",
            type=mujoco.mjtGeom.mjGEOM_MESH,
            meshname=mesh_name,
            pos=rnd(part.pos),
            rgba=rnd(part.rgba, 3),
            contype=1 if collide else 0,
            conaffinity=1 if collide else 0,
            group=1,
        )
        geom.material = part.material or FURNITURE_MATERIAL
        return
    quat = _AXIS_QUAT[part.axis] if part.kind in ("cylinder", "capsule") else None
    if quat is not None:
        kwargs["quat"] = rnd(quat, 6)
    size = list(part.size) + [0.0] * (3 - len(part.size))
    geom = body.add_geom(
        name=f"{prefix}_{part.name}",
        type=_GEOM[part.kind],
        pos=rnd(part.pos),
        size=rnd(size),
        rgba=rnd(part.rgba, 3),
        contype=1 if collide else 0,
        conaffinity=1 if collide else 0,
        group=1,
        **kwargs,
    )
    geom.material = part.material or FURNITURE_MATERIAL


def new_spec(name: str) -> mujoco.MjSpec:
    """An empty house spec: renderer settings, headlight and the shared materials."""
    spec = mujoco.MjSpec()
    spec.modelname = name
    spec.compiler.degree = False
    vis = spec.visual
    vis.quality.shadowsize = 0
    vis.quality.offsamples = 0
    vis.headlight.ambient = [0.42, 0.42, 0.42]
    vis.headlight.diffuse = [0.3, 0.3, 0.3]
    vis.headlight.specular = [0.05, 0.05, 0.05]
    vis.global_.offwidth = 1280
    vis.global_.offheight = 960
    vis.map.znear = 0.01
    spec.stat.extent = 10.0

    spec.add_material(name=FURNITURE_MATERIAL, rgba=[1, 1, 1, 1], specular=0.15, shininess=0.25)
    spec.add_material(name="mat_ceiling_lamp", rgba=[1.0, 0.98, 0.9, 1.0], emission=0.9)
    spec.add_material(name="mat_ceiling", rgba=[0.96, 0.96, 0.95, 1.0], specular=0.0, emission=0.35)
    spec.add_material(
        name=SCREEN_MATERIAL, rgba=[1, 1, 1, 1], emission=0.55, specular=0.6, shininess=0.8
    )
    spec.add_material(name=LAMPSHADE_MATERIAL, rgba=[1, 1, 1, 1], emission=0.6, specular=0.0)
    spec.add_material(
        name=MIRROR_MATERIAL, rgba=[1, 1, 1, 1], emission=0.15, specular=0.9, shininess=0.9
    )
    return spec


def add_object_body(
    world: mujoco.MjsBody,
    inst: ObjectInstance,
    z_offset: float = 0.0,
    spec: mujoco.MjSpec | None = None,
) -> None:
    """A static body `obj<id>_<category>` with one geom per part of the placed model."""
    p = inst.placed
    prefix = f"obj{inst.instance_id}_{p.model.category}"
    half = p.yaw / 2
    body = world.add_body(
        name=prefix,
        pos=rnd([p.x, p.y, p.z + z_offset]),
        quat=rnd([math.cos(half), 0.0, 0.0, math.sin(half)], 6),
    )
    for part in p.model.parts:
        _part_geom(body, prefix, part, p.model.collide, spec)
