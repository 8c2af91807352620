"""Sidecar entries both generator versions write the same way (numbers rounded, so the JSON
bytes are stable across platforms)."""

from __future__ import annotations

from collections.abc import Sequence

from objnav_mj.scenes.metadata import Door, SceneObject
from objnav_mj.scenes.placement import ObjectInstance
from objnav_mj.scenes.plan_model import PlanDoor


def rounded(v: float, nd: int = 4) -> float:
    """`v` rounded to `nd` decimals, with -0.0 written as 0.0."""
    return round(float(v), nd) + 0.0


def door_entries(doors: Sequence[PlanDoor]) -> list[Door]:
    """The plan's doorways as sidecar `doors`."""
    return [
        Door(
            id=d.id,
            room_a=d.room_a,
            room_b=d.room_b,
            p0=(rounded(d.p0[0]), rounded(d.p0[1])),
            p1=(rounded(d.p1[0]), rounded(d.p1[1])),
            width=rounded(d.width, 3),
        )
        for d in doors
    ]


def object_entry(inst: ObjectInstance, **extra: int) -> SceneObject:
    """One placed instance as a sidecar object (footprint box and height span); `extra` adds
    version-specific fields such as v2's `storey`."""
    p = inst.placed
    lo, hi = p.model.aabb()
    fp = p.footprint
    return SceneObject(
        instance_id=inst.instance_id,
        category=p.model.category,
        room_id=p.room_id,
        position=(rounded(p.x), rounded(p.y), rounded(p.z)),
        yaw=rounded(p.yaw, 6),
        aabb_min=(rounded(fp.x0), rounded(fp.y0), rounded(p.z + lo[2])),
        aabb_max=(rounded(fp.x1), rounded(fp.y1), rounded(p.z + hi[2])),
        **extra,
    )
