"""Floor plans of generator version 2: HM3D-sized houses of one or two storeys.

Every storey has the same rectangular footprint: a hall column along one end wall and, beside
it, a corridor band between a south and a north band of rooms. On the ground storey the hall
column is the entrance hall (open to the corridor, no wall between them); upstairs the hall
column and the corridor band are one L-shaped landing corridor. The living room, dining room
and kitchen share the ground storey's north band as an open-plan area (no wall between them in
most houses, a wide opening otherwise); bedrooms and bathrooms sit upstairs in two-storey
houses. The last room of a band may take the corridor band's end (an L-shaped room). Two-storey
houses have a straight staircase (with a mid landing in half of them) along the hall column's
outer wall, under an open stairwell in the upper slab. Interior doors have a leaf standing
open at a random angle, swung into the room (not the hall). The plan is mirrored and transposed
at random, so halls and stairs face every direction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from objnav_mj.scenes.openings import door_between
from objnav_mj.scenes.plan_model import (
    FloorPlan,
    FloorPlanError,
    PlanRoom,
    Rect,
    RoomSpans,
    draw_cm,
)
from objnav_mj.scenes.plan_rules import check_plan_v2
from objnav_mj.scenes.plan_transform import transform_plan
from objnav_mj.scenes.stairs import wall_flight

TWO_STOREY_P = 0.4  # share of two-storey plans when the caller leaves it to chance
TWO_STOREY_RESIDUES = (1, 3)  # seeds s with s % 5 in these are two-storey houses (40%)
OPEN_PLAN_P = 0.65  # open-plan area without walls (else wide openings between its rooms)
L_SHAPE_P = 0.7  # a band's last room takes the corridor band's end
HALL_WIDTH = {1: (2.1, 2.6), 2: (2.45, 2.9)}

SPAN: RoomSpans = {
    "living_room": (4.6, 6.2),
    "kitchen": (3.0, 4.0),
    "dining_room": (3.2, 4.2),
    "bedroom": (3.2, 4.4),
    "bathroom": (2.2, 3.0),
    "office": (2.8, 3.6),
}
"""Generator v2's room spans: extent along the band (metres) per room type."""
PUBLIC = ("living_room", "dining_room", "kitchen")


def _public_band(rng: np.random.Generator) -> list[str]:
    band = ["living_room", "dining_room", "kitchen"] if rng.random() < 0.85 else ["living_room"]
    if len(band) == 1:
        band.append("kitchen")
    return band if rng.random() < 0.5 else band[::-1]


def _band_types(two: bool, rng: np.random.Generator) -> dict[tuple[int, str], list[str]]:
    """Room types per (storey, band) before widths are drawn."""
    bands: dict[tuple[int, str], list[str]] = {}
    if two:
        bands[(0, "n")] = _public_band(rng)
        south = ["bathroom", "office" if rng.random() < 0.6 else "bedroom"]
        if rng.random() < 0.5:
            south.append("office" if "bedroom" in south else "bedroom")
        rng.shuffle(south)
        bands[(0, "s")] = south
        north = ["bedroom", "bedroom"] + (["bathroom"] if rng.random() < 0.6 else [])
        south1 = ["bedroom", "bathroom"] + (
            ["bedroom" if rng.random() < 0.6 else "office"] if rng.random() < 0.7 else []
        )
        rng.shuffle(north)
        rng.shuffle(south1)
        bands[(1, "n")], bands[(1, "s")] = north, south1
    else:
        north = _public_band(rng)
        if rng.random() < 0.6:
            north.insert(0 if north[0] != "living_room" else len(north), "office")
        south = ["bedroom"] * int(rng.integers(2, 4)) + ["bathroom"] * int(rng.integers(1, 3))
        if rng.random() < 0.3:
            south.append("office")
        rng.shuffle(south)
        bands[(0, "n")], bands[(0, "s")] = north, south
    return bands


def _widths(
    types: list[str], total: float, rng: np.random.Generator, spans: RoomSpans
) -> list[float]:
    """Widths along a band summing to `total`: bathrooms keep their size, others stretch."""
    widths = [float(rng.uniform(*spans[t])) for t in types]
    stretch = [i for i, t in enumerate(types) if t != "bathroom"] or list(range(len(types)))
    extra = (total - sum(widths)) / len(stretch)
    for i in stretch:
        widths[i] += extra
    out = [round(w, 2) for w in widths]
    out[-1] = round(total - sum(out[:-1]), 2)
    return out


@dataclass
class StoreyLayout:
    """The rooms of one storey a door pass needs: hall, corridor (the hall itself upstairs),
    the band cells from the hall outwards, and the L-shaped room if any."""

    hall: PlanRoom
    corridor: PlanRoom
    cells: dict[str, list[PlanRoom]]
    l_room: PlanRoom | None


def _storey_rooms(
    plan: FloorPlan,
    storey: int,
    bands: dict[str, list[str]],
    hall_w: float,
    band_len: float,
    d_s: float,
    w_c: float,
    d_n: float,
    rng: np.random.Generator,
    spans: RoomSpans,
) -> StoreyLayout:
    """Append one storey's rooms to `plan`."""
    total_w = hall_w + band_len
    depth = round(d_s + w_c + d_n, 2)
    y_c0, y_c1 = d_s, round(d_s + w_c, 2)

    def add(t: str, rect: Rect) -> PlanRoom:
        room = PlanRoom(len(plan.rooms), t, rect, storey)
        plan.rooms.append(room)
        return room

    hall_type = "entrance_hall" if storey == 0 else "corridor"
    hall = add(hall_type, Rect(0.0, 0.0, hall_w, depth))
    cells: dict[str, list[PlanRoom]] = {}
    for band, (ya, yb) in (("s", (0.0, y_c0)), ("n", (y_c1, depth))):
        x = hall_w
        cells[band] = []
        for t, w in zip(bands[band], _widths(bands[band], band_len, rng, spans), strict=True):
            cells[band].append(add(t, Rect(x, ya, round(x + w, 2), yb)))
            x = round(x + w, 2)
        cells[band][-1].rect = Rect(cells[band][-1].rect.x0, ya, total_w, yb)
    x_end = total_w
    last = {b: cells[b][-1] for b in ("s", "n")}
    l_room: PlanRoom | None = None
    x_e = round(max(last["s"].rect.x0, last["n"].rect.x0) + float(rng.uniform(1.4, 1.9)), 2)
    if total_w - x_e >= 1.3 and rng.random() < L_SHAPE_P:
        options = [r for r in last.values() if r.type != "bathroom"]
        if options:
            l_room = options[int(rng.integers(len(options)))]
            l_room.extra = [Rect(x_e, y_c0, total_w, y_c1)]
            x_end = x_e
    band_rect = Rect(hall_w, y_c0, x_end, y_c1)
    if storey == 0:
        corridor = add("corridor", band_rect)
    else:
        hall.extra = [band_rect]
        corridor = hall
    return StoreyLayout(hall, corridor, cells, l_room)


def _storey_doors(plan: FloorPlan, layout: StoreyLayout, rng: np.random.Generator) -> None:
    """Doorways of one storey: every room opens onto the corridor (or a neighbour)."""
    hall, corridor, cells = layout.hall, layout.corridor, layout.cells
    open_plan = rng.random() < OPEN_PLAN_P
    if corridor.id != hall.id:
        door_between(plan, hall.id, corridor.id, rng, kind="open")
    for band in ("s", "n"):
        row = cells[band]
        for a, b in zip(row, row[1:], strict=False):
            if {a.type, b.type} <= set(PUBLIC):
                door_between(plan, a.id, b.id, rng, kind="open" if open_plan else "wide")
            elif {a.type, b.type} == {"bedroom", "bathroom"} and rng.random() < 0.35:
                door_between(
                    plan, a.id, b.id, rng, swing_into=a.id if a.type == "bedroom" else b.id
                )
        for room in row:
            public = room.type in PUBLIC
            if public and room.type != "living_room" and rng.random() < 0.6:
                continue  # reached through the open-plan area
            kind = "wide" if room.type == "living_room" else "leaf"
            if not door_between(
                plan, room.id, corridor.id, rng, kind=kind, swing_into=room.id, required=False
            ):
                if room.type == "bathroom" and not any(
                    plan.room(n).type == "bedroom" for n in plan.neighbours(room.id)
                ):
                    raise FloorPlanError(f"bathroom {room.id} has no corridor door")
                if not plan.doors_of(room.id):
                    door_between(plan, room.id, hall.id, rng, swing_into=room.id)
        if rng.random() < 0.5 and row[0].type != "bathroom":
            door_between(plan, row[0].id, hall.id, rng, swing_into=row[0].id, required=False)


def two_storey_seed(seed: int) -> bool:
    """Whether house `seed` has two storeys: two seeds in every five, so any run of
    consecutive seeds (a split) has 40% two-storey houses, not a binomial draw around it."""
    return seed % 5 in TWO_STOREY_RESIDUES


def _draw(rng: np.random.Generator, two_storey: bool | None, spans: RoomSpans) -> FloorPlan:
    draw = bool(rng.random() < TWO_STOREY_P)
    two = draw if two_storey is None else two_storey
    bands = _band_types(two, rng)
    hall_w = draw_cm(rng, *HALL_WIDTH[2 if two else 1])
    # one band length for every band of every storey: the longest band's natural length
    natural = {k: sum(float(np.mean(spans[t])) for t in v) for k, v in bands.items()}
    band_len = round(max(natural.values()) * float(rng.uniform(0.95, 1.08)), 2)
    if two:  # two storeys: a smaller footprint (HM3D-like total area)
        d_s, w_c, d_n = draw_cm(rng, 3.3, 4.0), draw_cm(rng, 1.35, 1.6), draw_cm(rng, 3.9, 4.8)
        band_len = round(band_len * float(rng.uniform(0.86, 0.95)), 2)
    else:
        d_s, w_c, d_n = draw_cm(rng, 3.5, 4.4), draw_cm(rng, 1.35, 1.7), draw_cm(rng, 4.2, 5.4)
    plan = FloorPlan([], n_storeys=2 if two else 1)
    per_storey = []
    for storey in range(plan.n_storeys):
        band = {"s": bands[(storey, "s")], "n": bands[(storey, "n")]}
        per_storey.append(
            _storey_rooms(plan, storey, band, hall_w, band_len, d_s, w_c, d_n, rng, spans)
        )
    for ids in per_storey:
        _storey_doors(plan, ids, rng)
    depth = round(d_s + w_c + d_n, 2)
    width = round(hall_w + band_len, 2)
    if two:
        plan.stairs.append(wall_flight(per_storey[0].hall.rect, depth, rng))
    transform_plan(plan, width, depth, bool(rng.random() < 0.5), bool(rng.random() < 0.5))
    return plan


def generate_plan_v2(
    rng: np.random.Generator, two_storey: bool | None = None, spans: RoomSpans = SPAN
) -> FloorPlan:
    """A random v2 house plan (one or two storeys as asked, else drawn), rooms sized from
    `spans`; a sample that breaks a house rule is redrawn from the stream."""
    problem: FloorPlanError | None = None
    for _ in range(20):
        try:
            plan = _draw(rng, two_storey, spans)
            check_plan_v2(plan)
            return plan
        except FloorPlanError as exc:
            problem = exc
    raise FloorPlanError(f"no valid v2 plan in 20 draws: {problem}")


def hall_of(plan: FloorPlan, storey: int) -> PlanRoom:
    """The storey's hall room (where the stairs arrive or leave)."""
    want = "entrance_hall" if storey == 0 else "corridor"
    return next(r for r in plan.rooms if r.storey == storey and r.type == want)
