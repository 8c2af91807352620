"""Mirroring and transposing a whole floor plan (rooms, doors, door leaves, stairs), so one
drawing faces every direction; shared by the floor-plan stages of generators 2 and 3."""

from __future__ import annotations

import math

from objnav_mj.scenes.plan_model import DoorLeaf, FloorPlan, Rect, StairFlight


def transform_plan(plan: FloorPlan, width: float, depth: float, mirror_x: bool, swap: bool) -> None:
    """Mirror x and/or transpose the plan in place (rooms, doors, leaves, stairs)."""

    def pt(p: tuple[float, float]) -> tuple[float, float]:
        x, y = (round(width - p[0], 3), p[1]) if mirror_x else p
        return (y, x) if swap else (x, y)

    def rect(r: Rect) -> Rect:
        (xa, ya), (xb, yb) = pt((r.x0, r.y0)), pt((r.x1, r.y1))
        return Rect(min(xa, xb), min(ya, yb), max(xa, xb), max(ya, yb))

    def angle(a: float) -> float:
        dx, dy = math.cos(a), math.sin(a)
        if mirror_x:
            dx = -dx
        if swap:
            dx, dy = dy, dx
        return math.atan2(dy, dx)

    side_map = {"w": "e", "e": "w", "s": "s", "n": "n"} if mirror_x else {}
    swap_map = {"w": "s", "s": "w", "e": "n", "n": "e"}
    dir_map = {"+x": "-x", "-x": "+x"} if mirror_x else {}
    dir_swap = {"+x": "+y", "+y": "+x", "-x": "-y", "-y": "-x"}
    for room in plan.rooms:
        room.rect = rect(room.rect)
        room.extra = [rect(r) for r in room.extra]
    for d in plan.doors:
        d.p0, d.p1 = sorted((pt(d.p0), pt(d.p1)))
        if d.leaf is not None:
            lf = d.leaf
            d.leaf = DoorLeaf(lf.room_id, pt(lf.hinge), angle(lf.direction), lf.width)
    flights = []
    for s in plan.stairs:
        up, side = dir_map.get(s.up, s.up), side_map.get(s.rail_side, s.rail_side)
        if swap:
            up, side = dir_swap[up], swap_map[side]
        flights.append(
            StairFlight(s.id, s.bottom, rect(s.rect), up, s.n_risers, s.tread, s.landing, side)
        )
    plan.stairs = flights
