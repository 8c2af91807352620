"""The metadata stage: a generated plan and its objects as the scene's sidecar (metadata.py's
models), numbers rounded so the JSON bytes are stable across platforms. The entries every
version writes the same way come first, then each version's whole sidecar."""

from __future__ import annotations

from collections.abc import Sequence

from objnav_mj.constants import STOREY_HEIGHT
from objnav_mj.scenes.metadata import (
    Door,
    Layout,
    Room,
    SceneMetadata,
    SceneObject,
    Stairs,
    Storey,
)
from objnav_mj.scenes.placement import ObjectInstance
from objnav_mj.scenes.plan_model import FloorPlan, PlanDoor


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


def _metadata(
    version: str,
    seed: int,
    plan: FloorPlan,
    rooms: list[Room],
    objects: list[SceneObject],
    **extra: object,
) -> SceneMetadata:
    """The fields every version's sidecar has (bounds from the plan, doors), `extra` on top."""
    b = plan.bounds
    return SceneMetadata(
        generator_version=version,
        seed=seed,
        floor_z=0.0,
        bounds_min=(rounded(b.x0), rounded(b.y0)),
        bounds_max=(rounded(b.x1), rounded(b.y1)),
        rooms=rooms,
        doors=door_entries(plan.doors),
        objects=objects,
        **extra,
    )


def metadata_v1(
    version: str, seed: int, plan: FloorPlan, objects: list[ObjectInstance]
) -> SceneMetadata:
    """The v1 sidecar of generator `version` (one storey; numbers rounded)."""
    rooms = [
        Room(id=r.id, type=r.type, polygon=[(rounded(x), rounded(y)) for x, y in r.rect.polygon()])
        for r in plan.rooms
    ]
    objs = [object_entry(inst) for inst in objects]
    return _metadata(version, seed, plan, rooms, objs)


def metadata_v2(
    version: str, seed: int, plan: FloorPlan, objects: list[ObjectInstance]
) -> SceneMetadata:
    """The v2 sidecar of generator `version`: storeys, stairs, per-room and per-object storey
    (numbers rounded)."""
    storey_of = {r.id: r.storey for r in plan.rooms}
    rooms = [
        Room(
            id=r.id,
            type=r.type,
            polygon=[(rounded(x), rounded(y)) for x, y in r.polygon()],
            storey=r.storey,
        )
        for r in plan.rooms
    ]
    objs = [object_entry(inst, storey=storey_of[inst.placed.room_id]) for inst in objects]
    return _metadata(
        version,
        seed,
        plan,
        rooms,
        objs,
        storeys=[
            Storey(index=k, floor_z=rounded(k * STOREY_HEIGHT)) for k in range(plan.n_storeys)
        ],
        stairs=[
            Stairs(
                id=s.id,
                bottom_storey=s.bottom,
                top_storey=s.bottom + 1,
                footprint=[(rounded(x), rounded(y)) for x, y in s.rect.polygon()],
            )
            for s in plan.stairs
        ],
    )


def metadata_v3(
    version: str, seed: int, plan: FloorPlan, objects: list[ObjectInstance]
) -> SceneMetadata:
    """The v3 sidecar: v2's, plus the plan's `layout` (family, outlines, basement, entrance)."""
    meta = metadata_v2(version, seed, plan, objects)
    info = getattr(plan, "layout", None)
    if info is None:
        raise ValueError("a generator-v3 sidecar needs a plan with a layout record")
    meta.layout = Layout(
        family=info.family,
        outlines=list(info.outlines),
        basement=info.basement,
        entrance_room=info.entrance_room,
    )
    return meta
