"""Openings and doors: cutting doorways into the walls two rooms share, and the open door
leaves of generator v2. A floor-plan stage decides which rooms connect; these functions decide
where on the shared wall the opening goes and how wide it is, drawing from the plan's stream.
"""

from __future__ import annotations

import math

import numpy as np

from objnav_mj.scenes.plan_model import (
    WALL_HALF,
    DoorLeaf,
    FloorPlan,
    FloorPlanError,
    PlanDoor,
    PlanRoom,
    Rect,
    draw_cm,
    shared_edge,
)
from objnav_mj.scenes.plan_rules import DOOR_MIN_WIDTH

DOOR_MAX_WIDTH = 1.1  # generator v1
DOOR_END_MARGIN = 0.25  # doorway edge to the nearest room corner (v1)
DOOR_WIDTH_V2 = (0.8, 1.0)
WIDE_OPENING = (1.3, 2.2)
END_MARGIN = 0.25
LEAF_ANGLE_DEG = (90.0, 170.0)  # open leaves never reach into the doorway's passage


def plain_doorway(
    plan: FloorPlan,
    a: int,
    b: int,
    rng: np.random.Generator,
    required: bool = True,
    max_width: float = DOOR_MAX_WIDTH,
) -> bool:
    """Cut a leafless doorway (generator v1) on the one wall rooms a and b share; False when
    the wall is too short (FloorPlanError instead when `required`)."""
    edge = shared_edge(plan.room(a).rect, plan.room(b).rect)
    if edge is None:
        if required:
            raise FloorPlanError(f"rooms {a} and {b} share no wall")
        return False
    orient, c, lo, hi = edge
    room_max = hi - lo - 2 * DOOR_END_MARGIN
    if room_max < DOOR_MIN_WIDTH:
        if required:
            raise FloorPlanError(f"wall between rooms {a} and {b} is only {hi - lo:.2f} m")
        return False
    width = round(float(rng.uniform(DOOR_MIN_WIDTH, min(max_width, room_max))), 2)
    start = round(float(rng.uniform(lo + DOOR_END_MARGIN, hi - DOOR_END_MARGIN - width)), 2)
    start = max(start, lo + DOOR_END_MARGIN)
    end = round(start + width, 2)
    if orient == "v":
        p0, p1 = (c, start), (c, end)
    else:
        p0, p1 = (start, c), (end, c)
    plan.doors.append(PlanDoor(len(plan.doors), a, b, p0, p1))
    return True


def door_between(
    plan: FloorPlan,
    a: int,
    b: int,
    rng: np.random.Generator,
    *,
    kind: str = "leaf",
    swing_into: int | None = None,
    required: bool = True,
) -> bool:
    """Cut a doorway (generator v2) on the longest wall rooms a and b share: kind 'leaf' (a door
    with an open leaf swung into `swing_into`, else b), 'wide' (an opening without leaf) or
    'open' (the whole shared wall left out)."""
    ra, rb = plan.room(a), plan.room(b)
    edges = [e for x in ra.rects for y in rb.rects if (e := shared_edge(x, y)) is not None]
    if not edges:
        if required:
            raise FloorPlanError(f"rooms {a} and {b} share no wall")
        return False
    orient, c, lo, hi = max(edges, key=lambda e: e[3] - e[2])
    if kind == "open":
        p0, p1 = ((c, lo), (c, hi)) if orient == "v" else ((lo, c), (hi, c))
        plan.doors.append(PlanDoor(len(plan.doors), a, b, p0, p1, open_plan=True))
        return True
    room_max = hi - lo - 2 * END_MARGIN
    lo_w, hi_w = WIDE_OPENING if kind == "wide" else DOOR_WIDTH_V2
    if room_max < DOOR_WIDTH_V2[0]:
        if required:
            raise FloorPlanError(f"wall between rooms {a} and {b} is only {hi - lo:.2f} m")
        return False
    width = draw_cm(rng, lo_w, max(lo_w, min(hi_w, room_max))) if room_max >= lo_w else room_max
    width = math.floor(min(width, room_max) * 100 + 1e-6) / 100
    first = lo + END_MARGIN
    start = round(float(rng.uniform(first, max(first, hi - END_MARGIN - width))), 2)
    start = max(start, round(first + 0.005, 2))
    end = round(start + width, 2)
    p0, p1 = ((c, start), (c, end)) if orient == "v" else ((start, c), (end, c))
    door = PlanDoor(len(plan.doors), a, b, p0, p1)
    if kind == "leaf":
        into = swing_into if swing_into is not None else b
        door.leaf = open_leaf(plan.room(into), orient, c, (lo, hi), (start, end), width, rng)
    plan.doors.append(door)
    return True


def open_leaf(
    room: PlanRoom,
    orient: str,
    c: float,
    wall: tuple[float, float],
    gap: tuple[float, float],
    width: float,
    rng: np.random.Generator,
) -> DoorLeaf:
    """An open leaf hinged at one jamb, swung into `room` and kept clear of its corner walls."""
    inside = next(r for r in room.rects if _on_line(r, orient, c))
    if orient == "v":
        normal = 1.0 if abs(inside.x0 - c) < 1e-6 else -1.0
    else:
        normal = 1.0 if abs(inside.y0 - c) < 1e-6 else -1.0
    lo_room = inside.y0 if orient == "v" else inside.x0
    hi_room = inside.y1 if orient == "v" else inside.x1
    room_lo, room_hi = max(wall[0], lo_room), min(wall[1], hi_room)
    hinge_lo = bool(rng.random() < 0.5)
    # space from the hinge to the room's corner wall behind it
    space = (gap[0] - room_lo) if hinge_lo else (room_hi - gap[1])
    leaf_w = round(width - 0.04, 3)
    max_back = max(0.0, space - WALL_HALF - 0.08)
    angle_hi = LEAF_ANGLE_DEG[1]
    if max_back < leaf_w:  # the leaf would swing into the corner wall: stop it earlier
        angle_hi = min(angle_hi, 90.0 + math.degrees(math.asin(max_back / leaf_w)))
    theta = math.radians(float(rng.uniform(LEAF_ANGLE_DEG[0], angle_hi)))
    along = 1.0 if hinge_lo else -1.0  # closed leaf points from the hinge across the gap
    jamb = (gap[0] + 0.02) if hinge_lo else (gap[1] - 0.02)
    off = c + normal * (WALL_HALF + 0.03)
    if orient == "v":
        hinge = (off, jamb)
        u, n = (0.0, along), (normal, 0.0)
    else:
        hinge = (jamb, off)
        u, n = (along, 0.0), (0.0, normal)
    dx = u[0] * math.cos(theta) + n[0] * math.sin(theta)
    dy = u[1] * math.cos(theta) + n[1] * math.sin(theta)
    return DoorLeaf(room.id, (round(hinge[0], 3), round(hinge[1], 3)), math.atan2(dy, dx), leaf_w)


def _on_line(r: Rect, orient: str, c: float) -> bool:
    if orient == "v":
        return abs(r.x0 - c) < 1e-6 or abs(r.x1 - c) < 1e-6
    return abs(r.y0 - c) < 1e-6 or abs(r.y1 - c) < 1e-6
