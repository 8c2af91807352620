"""Floor plans of generator version 3 (the hard tier): houses drawn from a small grammar of
layout families rather than one template.

A house is a main bar, optionally with wings on one side (an L, a T, a U) or closed into a ring
around a courtyard; each storey keeps the main bar and some of the wings below it, so storey
outlines differ. The main bar's ends and middle hold full-depth columns: the entrance hall, a
stair hall or landing, a central hall, or a living room with the stairs along its wall. The
family decides the circulation: a corridor spine with branching hallways into the wings, an
open plan without corridor, or a central hall. Rooms come in groups laid side by side (the
public rooms, bedroom + en-suite bathroom, bedroom + study), and `plan_v3_doors.py` connects
them, some only through another room, with loops. One to three storeys; three-storey and some
two-storey houses have a basement under the main bar (the entrance is then on storey 1).
Stair flights alternate between the bar's two ends, along its outer walls, or stand along a
wall of the central hall (doorways on that wall keep clear of them). The plan is
mirrored and transposed at random at the end.

The family and the storey count follow the seed (seed % 7 and seed % 5), so any run of
consecutive seeds has the families and storey counts in fixed shares.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from objnav_mj.scenes.plan_model import (
    FloorPlan,
    FloorPlanError,
    PlanRoom,
    RoomSpans,
    draw_cm,
)
from objnav_mj.scenes.plan_rules import check_storeyed_plan
from objnav_mj.scenes.plan_transform import transform_plan
from objnav_mj.scenes.plan_v3_blocks import (
    Bands,
    Column,
    FarBar,
    Group,
    Wing,
    fill_segments,
    lay_storey,
    place_segment_rooms,
)
from objnav_mj.scenes.plan_v3_doors import storey_doors
from objnav_mj.scenes.stairs import side_flight

FAMILIES = ("spine", "l_wing", "t_wing", "u_wings", "courtyard", "open_plan", "central_hall")
"""The layout families, house seed % 7 picks one."""
STOREYS_BY_RESIDUE = (3, 2, 1, 2, 1)
"""House seed % 5 -> storey count (20% three-storey, 40% two, 40% one)."""
BASEMENT_P = {2: 0.25, 3: 0.5}  # share of houses of that many storeys whose lowest is a basement
V3_ROOMS = (8, 45)

SPAN: RoomSpans = {
    "living_room": (5.0, 6.6),
    "kitchen": (3.2, 4.3),
    "dining_room": (3.4, 4.5),
    "bedroom": (3.3, 4.5),
    "bathroom": (2.3, 3.0),
    "office": (2.8, 3.7),
}
"""Generator v3's room spans along their band (metres), a little larger than v2's."""
BAR_LENGTH = {1: (25.0, 30.0), 2: (15.5, 18.5), 3: (13.0, 15.0)}
WING_LENGTH = {1: (7.5, 10.5), 2: (6.5, 9.0), 3: (4.5, 6.5)}
HALL_COLUMN = (2.5, 2.9)
CENTRAL_HALL = (3.0, 3.6)
LIVING_COLUMN = (5.0, 6.2)
STAIRS_IN_LIVING_P = 0.3
CENTRAL_STAIRS_P = 0.6  # a central-hall house's flight up stands in its hall
WING_KEEP_P = 0.65  # a wing of the storey below is kept on the storey above
MIN_COURT_BAR = 15.0  # two wings and a court between them

SUITE: Group = ("bedroom", "bathroom")
STUDY: Group = ("bedroom", "office")


@dataclass
class PlanLayoutInfo:
    """What the plan was drawn as (recorded in the sidecar's `layout`)."""

    family: str
    outlines: list[str]  # per storey: rect, L, T, U or courtyard
    basement: bool
    entrance_room: int


@dataclass
class FloorPlanV3(FloorPlan):
    """A v3 plan: a FloorPlan with its layout record."""

    layout: PlanLayoutInfo = field(default_factory=lambda: PlanLayoutInfo("", [], False, -1))


def family_of(seed: int) -> str:
    return FAMILIES[seed % len(FAMILIES)]


def storeys_of(seed: int) -> int:
    return STOREYS_BY_RESIDUE[seed % len(STOREYS_BY_RESIDUE)]


def _public(rng: np.random.Generator, living: bool) -> Group:
    rest = ["dining_room", "kitchen"]
    rng.shuffle(rest)
    if not living:
        return tuple(rest)
    return ("living_room", *rest) if rng.random() < 0.5 else (*rest, "living_room")


def _program(
    role: str,
    single: bool,
    living_in_bar: bool,
    public_room: float,
    banded: bool,
    spans: RoomSpans,
    rng: np.random.Generator,
) -> tuple[list[Group], list[Group], list[str]]:
    """(required groups, optional groups, filler types) of a storey by its role; without a
    corridor a bathroom comes with the bedroom it opens onto, and a short bar drops the dining
    room (`public_room`: the longest band of the main bar)."""
    public = _public(rng, living_in_bar)
    if public_room < 0.95 * sum(float(np.mean(spans[t])) for t in public):
        public = tuple(t for t in public if t != "dining_room")
    bath: Group = ("bathroom",) if banded else SUITE
    if role == "ground" and single:
        return (
            [public, SUITE, ("bedroom",), bath],
            [SUITE, ("bedroom",), ("office",), STUDY, bath],
            ["bedroom", "office"],
        )
    if role == "ground":
        return ([public, bath], [("office",), ("bedroom",), SUITE], ["office", "bedroom"])
    if role == "basement":
        return ([("living_room",), bath], [("office",), ("bedroom",)], ["office"])
    return (
        [SUITE, ("bedroom",), bath],
        [("bedroom",), SUITE, ("office",), STUDY, ("living_room",)],
        ["bedroom", "office"],
    )


def _wings(family: str, length: float, n: int, rng: np.random.Generator) -> list[Wing]:
    """The house's wings on the bar's north side: flush with the bar's ends and single-loaded
    (corridor on the outer side) for an L, a U and a courtyard; centred and double-loaded for a
    T and the central hall's; an open wing of rooms through rooms for an open plan."""
    wc = draw_cm(rng, 1.4, 1.6)
    if family in ("l_wing", "u_wings", "courtyard"):
        band = draw_cm(rng, 3.4, 4.3)
        wl = draw_cm(rng, *WING_LENGTH[n])
        w = round(wc + band, 2)
        east = Wing("e", round(length - w, 2), length, wl, (round(length - wc, 2), length))
        west = Wing("w", 0.0, w, wl, (0.0, wc))
        if family == "l_wing":
            return [east]
        if length - 2 * w < 3.5:
            raise FloorPlanError(f"a {length:.2f} m bar has no room for a court between wings")
        return [west, east]
    if family in ("t_wing", "central_hall"):
        if family == "central_hall" and rng.random() < 0.25:
            return []
        b1, b2 = draw_cm(rng, 3.0, 3.8), draw_cm(rng, 3.0, 3.8)
        w = round(b1 + wc + b2, 2)
        reach = 1.0 if n < 3 else 0.3
        shift = 0.0 if family == "central_hall" else float(rng.uniform(-reach, reach))
        c0 = round(length / 2 - wc / 2 + shift, 2)
        corridor = (c0, round(c0 + wc, 2))
        x0 = round(c0 - b1, 2)
        return [Wing("mid", x0, round(x0 + w, 2), draw_cm(rng, *WING_LENGTH[n]), corridor)]
    if family == "open_plan" and rng.random() < 0.75:
        w = draw_cm(rng, 6.6, 8.4)
        return [Wing("e", round(length - w, 2), length, draw_cm(rng, *WING_LENGTH[n]), None)]
    return []


def _draw(seed: int, rng: np.random.Generator, spans: RoomSpans) -> FloorPlanV3:
    """One sample of house `seed`'s plan (FloorPlanError when it breaks a rule)."""
    family = family_of(seed)
    n = storeys_of(seed)
    basement = n > 1 and rng.random() < BASEMENT_P[n]
    ground = 1 if basement else 0
    length = draw_cm(rng, *BAR_LENGTH[n])
    if family in ("u_wings", "courtyard"):
        length = max(length, MIN_COURT_BAR)
    if family == "central_hall":  # the hall takes the middle of the bar
        length = round(length + CENTRAL_HALL[1] + (0.0, 1.0, 1.5, 2.5)[n], 2)
    banded = family not in ("open_plan", "central_hall")
    bands = _bands(family, banded, n, rng)
    depth = bands.depth
    # flights alternate between the bar's ends, storey k to k+1 at ends[k]
    first = "w" if rng.random() < 0.5 else "e"
    ends = [first if k % 2 == 0 else ("e" if first == "w" else "w") for k in range(n - 1)]
    living_stairs = ground < n - 1 and rng.random() < STAIRS_IN_LIVING_P
    if living_stairs and ends[ground] == "e":
        ends = ["w" if e == "e" else "e" for e in ends]
    if family == "central_hall" and ground < n - 1 and rng.random() < CENTRAL_STAIRS_P:
        ends[ground], living_stairs = "mid", False  # the flight up stands in the central hall
    wings = _wings(family, length, n, rng)
    far = None
    if family == "courtyard":
        far = FarBar(
            round(depth + wings[0].length, 2), draw_cm(rng, 1.4, 1.6), draw_cm(rng, 3.4, 4.2)
        )
    kept, ring = _kept_wings(wings, far is not None, ground, n, rng)
    plan = FloorPlanV3([], n_storeys=n)
    entrance = -1
    outlines = []
    departures: dict[int, PlanRoom] = {}
    widths = {"w": draw_cm(rng, *HALL_COLUMN), "e": draw_cm(rng, *HALL_COLUMN)}
    hall_w = draw_cm(rng, *CENTRAL_HALL)
    for k in range(n):
        role = "basement" if k < ground else ("ground" if k == ground else "upper")
        cols = _columns(k, ground, n, ends, widths, length, living_stairs, rng)
        if family == "central_hall" and k >= ground:
            cols = {
                e: replace(c, type="corridor") if c.type == "entrance_hall" else c
                for e, c in cols.items()
            }
            x0 = round(length / 2 - hall_w / 2, 2)
            kind = "entrance_hall" if k == ground else "corridor"
            cols["mid"] = Column(x0, round(x0 + hall_w, 2), kind, "mid")
        elif k == ground and not any(c.type == "entrance_hall" for c in cols.values()):
            e = "w" if "w" not in cols else "e"
            cols[e] = _column(e, widths[e], length, "entrance_hall")
        segments, hubs = lay_storey(
            plan, k, length, bands, list(cols.values()), kept[k], far if ring[k] else None
        )
        if k < n - 1:
            departures[k] = hubs[f"col_{ends[k]}"]
        living_in_bar = not any(c.type == "living_room" for c in cols.values())
        longest = max(sg.length for sg in segments if sg.block == "main")
        single = n == 1 or (n == 2 and basement)
        req, opt, fill = _program(role, single, living_in_bar, longest, banded, spans, rng)
        fill_segments(segments, req, opt, fill, spans, rng)
        rooms = [r for r in plan.rooms if r.storey == k]
        for seg in segments:
            rooms += place_segment_rooms(plan, k, seg)
        halls = [r for r in rooms if r.type == "entrance_hall"] or [
            r for r in rooms if r.type == "corridor"
        ]
        if k == ground:
            entrance = halls[0].id
        storey_doors(plan, rooms, halls[0], rng)
        outlines.append(_outline(kept[k], ring[k]))
    for k, e in enumerate(ends):
        up = "+y" if rng.random() < 0.5 else "-y"
        walls = [e] if e != "mid" else (["w", "e"] if rng.random() < 0.5 else ["e", "w"])
        problem: FloorPlanError | None = None
        for wall in walls:  # a central hall's flight takes the wall whose doorways leave room
            try:
                doorways = _wall_doorways(plan, departures[k], wall)
                plan.stairs.append(side_flight(departures[k].rect, wall, up, rng, k, k, doorways))
                break
            except FloorPlanError as exc:
                problem = exc
        else:
            raise problem or FloorPlanError(f"stairs {k} have no wall")
    plan.layout = PlanLayoutInfo(family, outlines, basement, entrance)
    total_depth = max(r.rect.y1 for r in plan.rooms)
    transform_plan(plan, length, total_depth, bool(rng.random() < 0.5), bool(rng.random() < 0.5))
    return plan


def _bands(family: str, banded: bool, n: int, rng: np.random.Generator) -> Bands:
    """The main bar's band depths: with a corridor, shallower under more storeys; open plans
    deeper, a central hall's deep enough for a flight between its doorways."""
    if banded:
        return Bands(
            draw_cm(rng, *((3.6, 4.6), (3.4, 4.2), (3.3, 3.9))[n - 1]),
            draw_cm(rng, 1.4, 1.7),
            draw_cm(rng, *((4.0, 5.0), (3.6, 4.6), (3.4, 4.2))[n - 1]),
        )
    lo, hi = (4.2, 5.2) if n < 3 else (4.0, 4.8)
    if family == "central_hall":
        lo, hi = 4.5, 5.4
    return Bands(draw_cm(rng, lo, hi), 0.0, draw_cm(rng, lo, hi))


def _kept_wings(
    wings: list[Wing], courtyard: bool, ground: int, n: int, rng: np.random.Generator
) -> tuple[list[list[Wing]], list[bool]]:
    """Per storey, the wings it keeps (none in a basement, all on the ground storey, then a
    subset of the storey below's) and whether it closes the courtyard ring."""
    kept: list[list[Wing]] = []
    for k in range(n):
        if k < ground:
            kept.append([])
        elif k == ground:
            kept.append(list(wings))
        else:
            kept.append([w for w in kept[-1] if rng.random() < WING_KEEP_P])
    ring = [
        courtyard and len(kw) == 2 and (k == ground or rng.random() < 0.5)
        for k, kw in enumerate(kept)
    ]
    for k in range(ground + 1, n):
        ring[k] = ring[k] and ring[k - 1]
    return kept, ring


def _columns(
    k: int,
    ground: int,
    n: int,
    ends: list[str],
    widths: dict[str, float],
    length: float,
    living_stairs: bool,
    rng: np.random.Generator,
) -> dict[str, Column]:
    """Storey k's end columns: the landing of the flight from below, the hall (or living
    room) the flight up starts in; on the ground storey the one at the entrance is its hall."""
    cols: dict[str, Column] = {}
    if k > 0 and ends[k - 1] != "mid":  # a central hall is its own landing
        e = ends[k - 1]
        cols[e] = _column(e, widths[e], length, "entrance_hall" if k == ground else "corridor")
    if k < n - 1 and ends[k] != "mid":
        e = ends[k]
        kind, w = ("entrance_hall" if k == ground else "corridor"), widths[e]
        if k == ground and living_stairs:
            kind, w = "living_room", draw_cm(rng, *LIVING_COLUMN)
        cols[e] = _column(e, w, length, kind)
    return cols


def _wall_doorways(plan: FloorPlan, room: PlanRoom, wall: str) -> list[tuple[float, float]]:
    """The y intervals of the doorways in `room`'s west or east wall, on its storey and on the
    storey above (where the stairwell runs along the same wall line)."""
    x = room.rect.x0 if wall == "w" else room.rect.x1
    out = []
    for other in plan.rooms:
        if other.storey not in (room.storey, room.storey + 1):
            continue
        if not other.rect.x0 - 1e-6 <= x <= other.rect.x1 + 1e-6:
            continue
        for d in plan.doors_of(other.id):
            if d.vertical and abs(d.p0[0] - x) < 1e-6:
                out.append((min(d.p0[1], d.p1[1]), max(d.p0[1], d.p1[1])))
    return out


def _column(end: str, width: float, length: float, kind: str) -> Column:
    if end == "w":
        return Column(0.0, width, kind, "w")
    return Column(round(length - width, 2), length, kind, "e")


def _outline(wings: list[Wing], ring: bool) -> str:
    if ring:
        return "courtyard"
    if not wings:
        return "rect"
    if len(wings) == 2:
        return "U"
    return "T" if wings[0].name == "mid" else "L"


def generate_plan_v3(seed: int, rng: np.random.Generator, spans: RoomSpans = SPAN) -> FloorPlanV3:
    """A random v3 house plan for house `seed` (its family and storey count follow the seed);
    a sample that breaks a house rule is redrawn from the stream."""
    problem: FloorPlanError | None = None
    for _ in range(100):
        try:
            plan = _draw(seed, rng, spans)
            check_storeyed_plan(plan, V3_ROOMS)
            return plan
        except FloorPlanError as exc:
            problem = exc
    raise FloorPlanError(f"no valid v3 plan in 100 draws: {problem}")
