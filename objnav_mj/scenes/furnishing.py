"""The furnishing stage: every room of a floor plan furnished from the recipe's placement priors
and furniture catalogue (`placement.py` places one room), objects numbered scene-wide.

Room k of attempt a of seed s draws from `numpy.random.default_rng([s, a, 1000 + k])`, so a
room's furniture does not depend on the rooms furnished before it.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

import numpy as np

from objnav_mj.constants import STOREY_HEIGHT
from objnav_mj.scenes.furniture_parts import Builder
from objnav_mj.scenes.placement import ObjectInstance, RoomGrid, furnish_room
from objnav_mj.scenes.plan_model import FloorPlan, PlanDoor, PlanRoom, Rect, shared_edge
from objnav_mj.scenes.priors import RoomPrior
from objnav_mj.scenes.stairs import approach_zone, rail_band


def furnish_plan_v1(
    plan: FloorPlan,
    seed: int,
    attempt: int,
    priors: Mapping[str, RoomPrior],
    catalogue: Mapping[str, Builder],
) -> list[ObjectInstance]:
    """Furnish every room of a one-storey plan (generator v1)."""
    instances: list[ObjectInstance] = []
    for room in plan.rooms:
        room_rng = np.random.default_rng([seed, attempt, 1000 + room.id])
        placed_all = furnish_room(room, plan, priors.get(room.type), room_rng, catalogue=catalogue)
        for placed in placed_all:
            instances.append(ObjectInstance(len(instances) + 1, placed))
    return instances


LEAF_KEEPOUT = 0.1  # furniture keeps this far from an open door leaf


def _on_rect_edge(d: PlanDoor, r: Rect) -> bool:
    if d.vertical:
        x = d.p0[0]
        return (abs(x - r.x0) < 1e-6 or abs(x - r.x1) < 1e-6) and r.y0 - 1e-6 <= d.p0[1] < r.y1
    y = d.p0[1]
    return (abs(y - r.y0) < 1e-6 or abs(y - r.y1) < 1e-6) and r.x0 - 1e-6 <= d.p0[0] < r.x1


def _leaf_rect(d: PlanDoor, g: float = 0.0) -> Rect:
    lf = d.leaf
    assert lf is not None
    ex = lf.hinge[0] + lf.width * np.cos(lf.direction)
    ey = lf.hinge[1] + lf.width * np.sin(lf.direction)
    return Rect(
        min(lf.hinge[0], ex) - g,
        min(lf.hinge[1], ey) - g,
        max(lf.hinge[0], ex) + g,
        max(lf.hinge[1], ey) + g,
    )


def _exterior_sides(r: Rect, bounds: Rect) -> list[str]:
    sides = []
    for side, hit in (
        ("s", abs(r.y0 - bounds.y0) < 1e-6),
        ("n", abs(r.y1 - bounds.y1) < 1e-6),
        ("w", abs(r.x0 - bounds.x0) < 1e-6),
        ("e", abs(r.x1 - bounds.x1) < 1e-6),
    ):
        if hit:
            sides.append(side)
    return sides


def furnish_plan_v2(
    plan: FloorPlan,
    seed: int,
    attempt: int,
    priors: Mapping[str, RoomPrior],
    catalogue: Mapping[str, Builder],
) -> list[ObjectInstance]:
    """Furnish each room's main rectangle (L extensions stay free floor), keeping doorways,
    open leaves and stair approaches clear; z is raised to each room's storey."""
    bounds = plan.bounds
    instances: list[ObjectInstance] = []
    for room in plan.rooms:
        rng = np.random.default_rng([seed, attempt, 1000 + room.id])
        view = PlanRoom(room.id, room.type, room.rect, room.storey)
        doors = [d for d in plan.doors_of(room.id) if _on_rect_edge(d, room.rect)]
        for e in room.extra:  # the open seam to the extension works like a wide doorway
            edge = shared_edge(room.rect, e)
            if edge is not None:
                o, c, lo, hi = edge
                p0, p1 = ((c, lo), (c, hi)) if o == "v" else ((lo, c), (hi, c))
                doors.append(PlanDoor(-1, room.id, -1, p0, p1, open_plan=True))
        leaves = [d for d in plan.doors if d.leaf is not None and d.leaf.room_id == room.id]
        blocked = [_leaf_rect(d) for d in leaves]  # obstacles for reachability, as in validate
        keepout = [_leaf_rect(d, LEAF_KEEPOUT) for d in leaves]
        entries: list[tuple[float, float]] = []
        for s in plan.stairs:
            for k, zone in zip((s.bottom, s.bottom + 1), approach_zone(s), strict=True):
                inside = room.rect
                if room.storey == k and (
                    inside.x0 <= s.rect.x0
                    and s.rect.x1 <= inside.x1
                    and inside.y0 <= s.rect.y0
                    and s.rect.y1 <= inside.y1
                ):
                    blocked.append(rail_band(s))
                    keepout.append(zone)
                    entries.append(zone.center)
        view_plan = FloorPlan([view], doors)
        grid = RoomGrid(view, view_plan, blocked, keepout, entries)
        placed = furnish_room(
            view,
            view_plan,
            priors.get(room.type),
            rng,
            grid,
            _exterior_sides(room.rect, bounds),
            strict=True,
            catalogue=catalogue,
        )
        base = room.storey * STOREY_HEIGHT
        for p in placed:
            instances.append(
                ObjectInstance(len(instances) + 1, dataclasses.replace(p, z=p.z + base))
            )
    return instances
