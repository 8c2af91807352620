"""MJCF writer: turns a furnished floor plan into a MuJoCo model with MuJoCo's spec API (MjSpec).

Structural geoms are `floor_r<room>`, `ceiling_r<room>`, `wall_r<room>_<side><k>`; objects are
static bodies `obj<id>_<category>` whose geoms are `obj<id>_<category>_<part>`. Lighting is a
moderate headlight plus one shadowless point light per room; shadows and multisampling are off
because on CPU renderers they cost 40-60x.
"""

from __future__ import annotations

import numpy as np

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
from objnav_mj.scenes.plan_model import FloorPlan
from objnav_mj.scenes.styles import room_style
from objnav_mj.scenes.walls import exterior_walls, wall_boxes, windows


def build_spec(
    plan: FloorPlan, objects: list[ObjectInstance], rng: np.random.Generator, name: str
) -> mujoco.MjSpec:
    """The MjSpec of a furnished house (rng picks room looks and light levels)."""
    spec = new_spec(name)
    world = spec.worldbody
    for room in plan.rooms:
        floor_style, wall_style = room_style(room.type, rng)
        add_surface_material(spec, f"mat_floor_r{room.id}", floor_style, [1, 1, 1, 1], 0.15)
        add_surface_material(spec, f"mat_wall_r{room.id}", wall_style, [1, 1, 1, 1], 0.05, 0.12)
        r = room.rect
        box_geom(world, f"floor_r{room.id}", r, -FLOOR_THICKNESS, 0.0, f"mat_floor_r{room.id}")
        box_geom(
            world, f"ceiling_r{room.id}", r, CEILING_HEIGHT, CEILING_HEIGHT + 0.05, "mat_ceiling"
        )
        cx, cy = r.center
        radius = round(float(rng.uniform(0.14, 0.24)), 3)
        world.add_geom(
            name=f"ceiling_r{room.id}_lamp",
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            pos=rnd([cx, cy, CEILING_HEIGHT - 0.02]),
            size=[radius, 0.02, 0.0],
            material="mat_ceiling_lamp",
            contype=1,
            conaffinity=1,
            group=0,
        )
    for wb in wall_boxes(plan, CEILING_HEIGHT):
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, f"mat_wall_r{wb.room_id}")
    spec.add_material(name="mat_window", rgba=[0.62, 0.8, 0.95, 1.0], emission=0.75, specular=0.5)
    spec.add_material(name="mat_window_frame", rgba=[0.95, 0.95, 0.93, 1.0], emission=0.2)
    for wb in windows(plan, rng):
        mat = "mat_window_frame" if wb.name.endswith("frame") else "mat_window"
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, mat)
    spec.add_material(name="mat_exterior", rgba=[0.7, 0.68, 0.64, 1.0], specular=0.0)
    for wb in exterior_walls(plan, CEILING_HEIGHT + 0.05):
        box_geom(world, wb.name, wb.rect, wb.z0, wb.z1, "mat_exterior")
    lit = sorted(plan.rooms, key=lambda rm: -rm.rect.area)[:MAX_LIGHTS]
    for room in sorted(lit, key=lambda rm: rm.id):
        cx, cy = room.rect.center
        level = round(float(rng.uniform(0.35, 0.45)), 3)
        world.add_light(
            name=f"light_r{room.id}",
            type=mujoco.mjtLightType.mjLIGHT_POINT,
            pos=rnd([cx, cy, CEILING_HEIGHT - 0.2]),
            castshadow=False,
            diffuse=[level, level, round(level * 0.95, 3)],
            specular=[0.05, 0.05, 0.05],
            ambient=[0.0, 0.0, 0.0],
            attenuation=[1.0, 0.0, 0.01],
        )
    for inst in objects:
        add_object_body(world, inst)
    return spec
