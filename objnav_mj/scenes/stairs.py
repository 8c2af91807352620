"""Stairs: where a flight goes in a plan, and its geometry (pure geometry, no MuJoCo): solid
tread blocks, a landing, balustrades.

Each step is a solid block from the lower floor to its tread, so nothing hides under the flight
and every walkable top is one riser (at most 0.18 m, below MAX_STEP_UP) above the previous one.
Names follow the v2 convention: `stairs_<n>_tread_<i>`, `stairs_<n>_landing` (walkable) and
`stairs_<n>_rail_<k>` (obstacles: a panel along the open side of each flight and, upstairs, a
rail around the stairwell except on the arrival side).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from objnav_mj.constants import MAX_STEP_UP, STOREY_HEIGHT
from objnav_mj.scenes.plan_model import WALL_HALF, FloorPlanError, Rect, StairFlight, draw_cm

RAIL_HEIGHT = 0.9
RAIL_HALF = 0.025  # half thickness of a balustrade panel
LANDING_P = 0.5
MAX_RISER = 0.18
N_RISERS = math.ceil(STOREY_HEIGHT / MAX_RISER - 1e-9)  # 17 risers of 0.176 m
TREAD = (0.28, 0.30)
STAIR_WIDTH = (0.95, 1.1)
LANDING_DEPTH = (1.0, 1.2)
STAIR_INSET = WALL_HALF + 0.01  # gap between the stairs and the wall skin behind them

assert STOREY_HEIGHT / N_RISERS <= MAX_RISER <= MAX_STEP_UP


@dataclass(frozen=True)
class StairBox:
    """A box in world coordinates; `pitch` rotates it about its lateral (`lateral_axis`) axis."""

    name: str
    center: tuple[float, float, float]
    half: tuple[float, float, float]  # along x, y, z before the pitch rotation
    pitch: float = 0.0
    lateral_axis: str = "x"


def surfaces(flight: StairFlight) -> list[tuple[str, float, float, float]]:
    """(name, s0, s1, top) of every walkable surface along the climb, bottom first."""
    rise = STOREY_HEIGHT / flight.n_risers
    n_treads = flight.n_risers - 1 - (1 if flight.landing else 0)
    first = (n_treads + 1) // 2 if flight.landing else n_treads
    out = []
    s, step = 0.0, 1
    for i in range(n_treads):
        if flight.landing and i == first:
            out.append((f"stairs_{flight.id}_landing", s, s + flight.landing, step * rise))
            s += flight.landing
            step += 1
        out.append((f"stairs_{flight.id}_tread_{i}", s, s + flight.tread, step * rise))
        s += flight.tread
        step += 1
    return out


def _frame(flight: StairFlight) -> tuple[float, float, float, int, str]:
    """Start coordinate along the climb, lateral lo/hi, climb sign and climb axis."""
    r = flight.rect
    if flight.up in ("+y", "-y"):
        start = r.y0 if flight.up == "+y" else r.y1
        return start, r.x0, r.x1, 1 if flight.up == "+y" else -1, "y"
    start = r.x0 if flight.up == "+x" else r.x1
    return start, r.y0, r.y1, 1 if flight.up == "+x" else -1, "x"


def _box(
    flight: StairFlight,
    name: str,
    s0: float,
    s1: float,
    l0: float,
    l1: float,
    z0: float,
    z1: float,
    pitch: float = 0.0,
) -> StairBox:
    start, _, _, sign, axis = _frame(flight)
    a, b = sorted((start + sign * s0, start + sign * s1))
    mid_s, half_s = (a + b) / 2, (b - a) / 2
    mid_l, half_l = (l0 + l1) / 2, (l1 - l0) / 2
    cz, hz = (z0 + z1) / 2, (z1 - z0) / 2
    if axis == "y":
        return StairBox(name, (mid_l, mid_s, cz), (half_l, half_s, hz), sign * pitch, "x")
    return StairBox(name, (mid_s, mid_l, cz), (half_s, half_l, hz), -sign * pitch, "y")


def stair_boxes(flight: StairFlight) -> list[StairBox]:
    """Tread blocks, landing and balustrade panels of one flight (world coordinates)."""
    base = flight.bottom * STOREY_HEIGHT
    start, lat0, lat1, _, _ = _frame(flight)
    out = [
        _box(flight, name, s0, s1, lat0, lat1, base, base + top)
        for name, s0, s1, top in surfaces(flight)
    ]
    # balustrade on the open side, one panel per flight and one along the landing
    open_hi = flight.rail_side in ("e", "n")
    r0, r1 = (lat1, lat1 + 2 * RAIL_HALF) if open_hi else (lat0 - 2 * RAIL_HALF, lat0)
    rise = STOREY_HEIGHT / flight.n_risers
    slope = math.atan2(rise, flight.tread)
    runs: list[list[tuple[str, float, float, float]]] = [[]]
    for surf in surfaces(flight):
        if surf[0].endswith("landing"):
            runs.append([surf])
            runs.append([])
        else:
            runs[-1].append(surf)
    k = 0
    for run in runs:
        if not run:
            continue
        s0, s1 = run[0][1], run[-1][2]
        if run[0][0].endswith("landing"):
            top = base + run[0][3]
            out.append(
                _box(flight, f"stairs_{flight.id}_rail_{k}", s0, s1, r0, r1, top, top + RAIL_HEIGHT)
            )
        else:
            # the panel's lower edge follows the tread nosings
            z_a, z_b = base + run[0][3], base + run[-1][3] + rise
            length = math.hypot(s1 - s0, z_b - z_a)
            centre_z = (z_a + z_b) / 2 + RAIL_HEIGHT / 2 / math.cos(slope)
            sm = (s0 + s1) / 2
            box = _box(
                flight,
                f"stairs_{flight.id}_rail_{k}",
                sm - length / 2,
                sm + length / 2,
                r0,
                r1,
                centre_z - RAIL_HEIGHT / 2,
                centre_z + RAIL_HEIGHT / 2,
                slope,
            )
            out.append(box)
        k += 1
    # upstairs: rail along the stairwell's open side and across its lower end
    top_z = base + STOREY_HEIGHT
    total = surfaces(flight)[-1][2]
    u0, u1 = (r1, r1 + 2 * RAIL_HALF) if open_hi else (r0 - 2 * RAIL_HALF, r0)
    out.append(
        _box(flight, f"stairs_{flight.id}_rail_{k}", 0.0, total, u0, u1, top_z, top_z + RAIL_HEIGHT)
    )
    out.append(
        _box(
            flight,
            f"stairs_{flight.id}_rail_{k + 1}",
            -2 * RAIL_HALF,
            0.0,
            min(lat0, u0),
            max(lat1, u1),
            top_z,
            top_z + RAIL_HEIGHT,
        )
    )
    return out


def stairwell(flight: StairFlight) -> Rect:
    """The opening in the upper slab (and the lower ceiling) over the whole flight."""
    return flight.rect


def rail_band(flight: StairFlight) -> Rect:
    """The flight's footprint grown by its balustrades (what furniture must keep clear of)."""
    g = 4 * RAIL_HALF
    r = flight.rect
    return Rect(r.x0 - g, r.y0 - g, r.x1 + g, r.y1 + g)


def approach_zone(flight: StairFlight, depth: float = 1.0) -> tuple[Rect, Rect]:
    """Floor to keep clear in front of the bottom step (downstairs) and the top (upstairs)."""
    r = flight.rect
    zones = {
        "+y": (Rect(r.x0, r.y0 - depth, r.x1, r.y0), Rect(r.x0, r.y1, r.x1, r.y1 + depth)),
        "-y": (Rect(r.x0, r.y1, r.x1, r.y1 + depth), Rect(r.x0, r.y0 - depth, r.x1, r.y0)),
        "+x": (Rect(r.x0 - depth, r.y0, r.x0, r.y1), Rect(r.x1, r.y0, r.x1 + depth, r.y1)),
        "-x": (Rect(r.x1, r.y0, r.x1 + depth, r.y1), Rect(r.x0 - depth, r.y0, r.x0, r.y1)),
    }
    return zones[flight.up]


def wall_flight(hall: Rect, depth: float, rng: np.random.Generator) -> StairFlight:
    """A straight flight along the hall column's outer wall (x = hall.x0), climbing +y, with a
    mid landing in LANDING_P of the flights (FloorPlanError when the hall is too short)."""
    width = draw_cm(rng, *STAIR_WIDTH)
    tread = draw_cm(rng, *TREAD)
    landing = draw_cm(rng, *LANDING_DEPTH) if rng.random() < LANDING_P else 0.0
    n_treads = N_RISERS - 1 - (1 if landing else 0)
    run = round(n_treads * tread + landing, 3)
    y_lo, y_hi = 1.4, depth - 1.4 - run
    if y_hi < y_lo:
        raise FloorPlanError(f"a {run:.2f} m staircase does not fit a {depth:.2f} m hall")
    y0 = draw_cm(rng, y_lo, y_hi)
    x0 = hall.x0 + STAIR_INSET
    rect = Rect(round(x0, 3), y0, round(x0 + width, 3), round(y0 + run, 3))
    return StairFlight(0, 0, rect, "+y", N_RISERS, tread, landing, "e")


STAIR_END_MARGIN = 1.4  # free floor before the bottom step and beyond the top one
DOORWAY_GAP = 0.3  # a flight along a wall keeps this far from the wall's doorways


def side_flight(
    room: Rect,
    wall: str,
    up: str,
    rng: np.random.Generator,
    flight_id: int,
    bottom: int,
    doorways: Sequence[tuple[float, float]] = (),
) -> StairFlight:
    """A straight flight along the room's west or east wall (`wall` 'w' or 'e') climbing
    `up` ('+y' or '-y'), its open side railed, with STAIR_END_MARGIN of floor at both ends, a
    mid landing in LANDING_P of the flights that fit one, and DOORWAY_GAP m clear of the y
    intervals of `doorways` in that wall (FloorPlanError when it does not fit)."""
    width = draw_cm(rng, *STAIR_WIDTH)
    tread = draw_cm(rng, *TREAD)
    landing = draw_cm(rng, *LANDING_DEPTH) if rng.random() < LANDING_P else 0.0
    room_len = room.depth - 2 * STAIR_END_MARGIN
    if (N_RISERS - 2) * tread + landing > room_len:
        landing = 0.0
    n_treads = N_RISERS - 1 - (1 if landing else 0)
    run = round(n_treads * tread + landing, 3)
    if run > room_len:
        raise FloorPlanError(f"a {run:.2f} m staircase does not fit a {room.depth:.2f} m room")
    lo, hi = room.y0 + STAIR_END_MARGIN, room.y1 - STAIR_END_MARGIN - run
    free = [(lo, hi)]
    for d0, d1 in doorways:  # y0 in (d0 - gap - run, d1 + gap) puts the flight in a doorway
        cut0, cut1 = d0 - DOORWAY_GAP - run, d1 + DOORWAY_GAP
        free = [p for a, b in free for p in ((a, min(b, cut0)), (max(a, cut1), b)) if p[1] >= p[0]]
    if not free:
        raise FloorPlanError(f"stairs {flight_id}: every place along the wall meets a doorway")
    sizes = np.array([b - a for a, b in free]) + 1e-9
    a, b = free[int(rng.choice(len(free), p=sizes / sizes.sum()))]
    y0 = round(float(rng.uniform(a, b)), 2)
    y0 = min(max(y0, round(a + 0.005, 2)), b) if b - a > 0.01 else a
    if wall == "w":
        x0 = round(room.x0 + STAIR_INSET, 3)
        rect, rail = Rect(x0, y0, round(x0 + width, 3), round(y0 + run, 3)), "e"
    else:
        x1 = round(room.x1 - STAIR_INSET, 3)
        rect, rail = Rect(round(x1 - width, 3), y0, x1, round(y0 + run, 3)), "w"
    return StairFlight(flight_id, bottom, rect, up, N_RISERS, tread, landing, rail)
