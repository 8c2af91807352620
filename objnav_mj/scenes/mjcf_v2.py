"""MJCF writer for generator-v2 houses: storeys, stairs, open door leaves, cheaper primitives.

Geom names follow the v2 convention: `floor_s<k>_r<room>[x<j>][_<piece>]` (walkable slab of
storey k), `ceiling_s<k>_r<room>...`, `wall_r<room>...`, `door_<n>_leaf`, `stairs_<n>_*` and the
objects' `obj<id>_<category>_<part>`. Storey k's floor top is at k * STOREY_HEIGHT; the upper
slab and the lower ceiling have an open stairwell over each flight. Round primitives are drawn
with fewer slices than MuJoCo's default (the renderer's cost grows with triangles, and a
two-storey house has twice the geometry of a v1 house).
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.constants import STOREY_HEIGHT
from objnav_mj.mj import mujoco
from objnav_mj.scenes.mjcf_parts import (
    CEILING_HEIGHT,
    FLOOR_THICKNESS,
    MAX_LIGHTS,
    add_object_body,
    add_surface_material,
    box_geom,
    new_spec,
    rnd,
)
from objnav_mj.scenes.placement import ObjectInstance
from objnav_mj.scenes.plan_model import FloorPlan, Rect
from objnav_mj.scenes.stairs import StairBox, stair_boxes, stairwell
from objnav_mj.scenes.styles import room_style
from objnav_mj.scenes.walls import exterior_walls, wall_boxes_v2, windows

SLAB_TOP = STOREY_HEIGHT - CEILING_HEIGHT - 0.05  # upper slab thickness under a storey's floor
DOOR_LEAF_HEIGHT = 2.05
DOOR_LEAF_HALF_T = 0.02
ROUND_SLICES = 12  # MuJoCo default 28
ROUND_STACKS = 4  # MuJoCo default 16


def minus(rect: Rect, hole: Rect) -> list[Rect]:
    """`rect` with `hole` cut out, as up to four rectangles (rect itself if they miss)."""
    x0, y0 = max(rect.x0, hole.x0), max(rect.y0, hole.y0)
    x1, y1 = min(rect.x1, hole.x1), min(rect.y1, hole.y1)
    if x1 - x0 < 1e-6 or y1 - y0 < 1e-6:
        return [rect]
    pieces = [
        Rect(rect.x0, rect.y0, rect.x1, y0),
        Rect(rect.x0, y1, rect.x1, rect.y1),
        Rect(rect.x0, y0, x0, y1),
        Rect(x1, y0, rect.x1, y1),
    ]
    return [p for p in pieces if p.width > 1e-3 and p.depth > 1e-3]


def _stair_geom(world: mujoco.MjsBody, box: StairBox, material: str) -> None:
    kwargs = {}
    if box.pitch:
        axis = (1.0, 0.0, 0.0) if box.lateral_axis == "x" else (0.0, 1.0, 0.0)
        h = box.pitch / 2
        kwargs["quat"] = rnd([math.cos(h), axis[0] * math.sin(h), axis[1] * math.sin(h), 0.0], 6)
    world.add_geom(
        name=box.name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        pos=rnd(box.center),
        size=rnd(box.half),
        material=material,
        contype=1,
        conaffinity=1,
        group=0,
        **kwargs,
    )


def build_spec_v2(
    plan: FloorPlan, objects: list[ObjectInstance], rng: np.random.Generator, name: str
) -> mujoco.MjSpec:
    """The MjSpec of a furnished v2 house (rng picks room looks, light levels, leaf colours)."""
    spec = new_spec(name)
    spec.visual.quality.numslices = ROUND_SLICES
    spec.visual.quality.numstacks = ROUND_STACKS
    spec.visual.quality.numquads = 1
    world = spec.worldbody
    holes = {s.bottom: stairwell(s) for s in plan.stairs}  # stairwell above storey `bottom`
    for room in plan.rooms:
        k = room.storey
        base = k * STOREY_HEIGHT
        floor_style, wall_style = room_style(room.type, rng)
        add_surface_material(spec, f"mat_floor_r{room.id}", floor_style, [1, 1, 1, 1], 0.15)
        add_surface_material(spec, f"mat_wall_r{room.id}", wall_style, [1, 1, 1, 1], 0.05, 0.12)
        thick = FLOOR_THICKNESS if k == 0 else SLAB_TOP
        for j, rect in enumerate(room.rects):
            tag = "" if j == 0 else f"x{j}"
            floor_pieces = minus(rect, holes[k - 1]) if k - 1 in holes else [rect]
            ceil_pieces = minus(rect, holes[k]) if k in holes else [rect]
            for i, piece in enumerate(floor_pieces):
                suffix = "" if len(floor_pieces) == 1 else f"_{i}"
                box_geom(
                    world,
                    f"floor_s{k}_r{room.id}{tag}{suffix}",
                    piece,
                    base - thick,
                    base,
                    f"mat_floor_r{room.id}",
                )
            for i, piece in enumerate(ceil_pieces):
                suffix = "" if len(ceil_pieces) == 1 else f"_{i}"
                box_geom(
                    world,
                    f"ceiling_s{k}_r{room.id}{tag}{suffix}",
                    piece,
                    base + CEILING_HEIGHT,
                    base + CEILING_HEIGHT + 0.05,
                    "mat_ceiling",
                )
        cx, cy = room.rect.center
        radius = round(float(rng.uniform(0.14, 0.24)), 3)
        in_hole = any(
            h.x0 - 0.3 < cx < h.x1 + 0.3 and h.y0 - 0.3 < cy < h.y1 + 0.3
            for s, h in holes.items()
            if s == k
        )
        if not in_hole:
            world.add_geom(
                name=f"ceiling_s{k}_r{room.id}_lamp",
                type=mujoco.mjtGeom.mjGEOM_CYLINDER,
                pos=rnd([cx, cy, base + CEILING_HEIGHT - 0.02]),
                size=[radius, 0.02, 0.0],
                material="mat_ceiling_lamp",
                contype=1,
                conaffinity=1,
                group=0,
            )
    for wb in wall_boxes_v2(plan, CEILING_HEIGHT, STOREY_HEIGHT):
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, f"mat_wall_r{wb.room_id}")
    spec.add_material(name="mat_window", rgba=[0.62, 0.8, 0.95, 1.0], emission=0.75, specular=0.5)
    spec.add_material(name="mat_window_frame", rgba=[0.95, 0.95, 0.93, 1.0], emission=0.2)
    for wb in windows(plan, rng, STOREY_HEIGHT):
        mat = "mat_window_frame" if wb.name.endswith("frame") else "mat_window"
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, mat)
    spec.add_material(name="mat_exterior", rgba=[0.7, 0.68, 0.64, 1.0], specular=0.0)
    top = (plan.n_storeys - 1) * STOREY_HEIGHT + CEILING_HEIGHT + 0.05
    for wb in exterior_walls(plan, top):
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, "mat_exterior")
    _add_door_leaves(spec, world, plan, rng)
    _add_stairs(spec, world, plan, rng)
    per_storey = MAX_LIGHTS // plan.n_storeys
    for k in range(plan.n_storeys):
        rooms = [r for r in plan.rooms if r.storey == k]
        lit = sorted(rooms, key=lambda rm: -rm.area)[:per_storey]
        for room in sorted(lit, key=lambda rm: rm.id):
            cx, cy = room.rect.center
            level = round(float(rng.uniform(0.35, 0.45)), 3)
            world.add_light(
                name=f"light_r{room.id}",
                type=mujoco.mjtLightType.mjLIGHT_POINT,
                pos=rnd([cx, cy, k * STOREY_HEIGHT + CEILING_HEIGHT - 0.2]),
                castshadow=False,
                diffuse=[level, level, round(level * 0.95, 3)],
                specular=[0.05, 0.05, 0.05],
                ambient=[0.0, 0.0, 0.0],
                attenuation=[1.0, 0.0, 0.01],
            )
    for inst in objects:
        add_object_body(world, inst, spec=spec)
    return spec


LEAF_COLOURS = [(0.93, 0.92, 0.88), (0.62, 0.45, 0.30), (0.45, 0.30, 0.18), (0.80, 0.78, 0.72)]


def _add_door_leaves(
    spec: mujoco.MjSpec, world: mujoco.MjsBody, plan: FloorPlan, rng: np.random.Generator
) -> None:
    """One rotated box per open door leaf, standing on its storey's floor."""
    for door in plan.doors:
        leaf = door.leaf
        if leaf is None:
            continue
        base = plan.room(door.room_a).storey * STOREY_HEIGHT
        col = LEAF_COLOURS[int(rng.integers(len(LEAF_COLOURS)))]
        h = leaf.direction / 2
        cx = leaf.hinge[0] + 0.5 * leaf.width * math.cos(leaf.direction)
        cy = leaf.hinge[1] + 0.5 * leaf.width * math.sin(leaf.direction)
        world.add_geom(
            name=f"door_{door.id}_leaf",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=rnd([cx, cy, base + 0.01 + DOOR_LEAF_HEIGHT / 2]),
            quat=rnd([math.cos(h), 0.0, 0.0, math.sin(h)], 6),
            size=rnd([leaf.width / 2, DOOR_LEAF_HALF_T, DOOR_LEAF_HEIGHT / 2]),
            rgba=rnd([*col, 1.0], 3),
            contype=1,
            conaffinity=1,
            group=0,
        )


def _add_stairs(
    spec: mujoco.MjSpec, world: mujoco.MjsBody, plan: FloorPlan, rng: np.random.Generator
) -> None:
    if not plan.stairs:
        return
    wood = LEAF_COLOURS[1 + int(rng.integers(3))]
    spec.add_material(name="mat_stairs", rgba=[*wood, 1.0], specular=0.2)
    spec.add_material(name="mat_stair_rail", rgba=[0.92, 0.92, 0.9, 1.0], specular=0.1)
    for flight in plan.stairs:
        for box in stair_boxes(flight):
            _stair_geom(world, box, "mat_stair_rail" if "_rail" in box.name else "mat_stairs")
