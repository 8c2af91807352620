"""Floor plans of generator version 1: two bands of rectangular rooms on one storey.

A house is two bands of rooms along x with, in houses of five rooms and more, a corridor
between them that every room of the private band opens onto. Four-room houses are a 2 x 2
grid (living room + kitchen over bedroom + en-suite bathroom). The plan is then optionally
transposed so corridors run along x or y.
"""

from __future__ import annotations

import numpy as np

from objnav_mj.scenes.openings import DOOR_MAX_WIDTH, plain_doorway
from objnav_mj.scenes.plan_model import (
    FloorPlan,
    FloorPlanError,
    PlanDoor,
    PlanRoom,
    Rect,
    RoomSpans,
)
from objnav_mj.scenes.plan_rules import check_floor_plan, ensuite_ids

OPEN_PLAN_WIDTH = 2.6  # widest opening between living, dining room and kitchen
DEEP_LIVING_P = 0.35  # share of corridor houses whose living room takes the corridor's end
PUBLIC_TYPES = ("living_room", "dining_room", "kitchen")
ROOM_WIDTH: RoomSpans = {
    "living_room": (4.2, 6.0),
    "kitchen": (2.8, 3.8),
    "dining_room": (3.0, 4.0),
    "bedroom": (3.0, 4.2),
    "bathroom": (2.0, 2.8),
    "office": (2.6, 3.4),
}
"""Generator v1's room spans: nominal extent along the band (metres) per room type."""


def _band_widths(
    types: list[str], total: float | None, rng: np.random.Generator, spans: RoomSpans
) -> list[float]:
    """Sample each room's extent along the band, stretching big rooms to reach `total`."""
    widths = [float(rng.uniform(*spans[t])) for t in types]
    if total is not None:
        extra = total - sum(widths)
        stretchable = [i for i, t in enumerate(types) if t != "bathroom"] or list(range(len(types)))
        share = extra / len(stretchable)
        for i in stretchable:
            widths[i] += share
    return [round(w, 2) for w in widths]


def _room_types(n_rooms: int, rng: np.random.Generator) -> tuple[list[str], list[str]]:
    """Public-band and private-band room types for a house of n rooms (corridor excluded)."""
    k = n_rooms - 1
    private = ["bedroom", "bathroom"]
    public = ["living_room", "kitchen"]
    caps = {"bedroom": 4, "bathroom": 2, "dining_room": 1, "office": 2}
    counts = {"bedroom": 1, "bathroom": 1, "dining_room": 0, "office": 0}
    extras_p = {"bedroom": 0.42, "bathroom": 0.18, "dining_room": 0.22, "office": 0.18}
    while len(private) + len(public) < k:
        options = [t for t in extras_p if counts[t] < caps[t]]
        p = np.array([extras_p[t] for t in options])
        t = options[int(rng.choice(len(options), p=p / p.sum()))]
        counts[t] += 1
        if t == "dining_room":
            public.insert(1, t)  # living, dining, kitchen: kitchen next to dining
        else:
            private.append(t)
    rng.shuffle(private)
    # balance the bands: move private rooms (not bathrooms) to the public band's far end
    while len(private) - len(public) > 1:
        movable = [i for i, t in enumerate(private) if t != "bathroom"]
        public.insert(0, private.pop(movable[-1]))
    if rng.random() < 0.5:
        public.reverse()
    return public, private


def _plan_with_corridor(n_rooms: int, rng: np.random.Generator, spans: RoomSpans) -> FloorPlan:
    public, private = _room_types(n_rooms, rng)
    w_pub = _band_widths(public, None, rng, spans)
    w_priv = _band_widths(private, None, rng, spans)
    total = round(max(sum(w_pub), sum(w_priv)), 2)
    w_pub = _band_widths(public, total, rng, spans) if sum(w_pub) < total - 1e-6 else w_pub
    w_priv = _band_widths(private, total, rng, spans) if sum(w_priv) < total - 1e-6 else w_priv
    # make both bands end exactly at `total` (rounding)
    w_pub[-1] = round(total - sum(w_pub[:-1]), 2)
    w_priv[-1] = round(total - sum(w_priv[:-1]), 2)
    d_priv = round(float(rng.uniform(3.2, 4.2)), 2)
    d_cor = round(float(rng.uniform(1.3, 1.7)), 2)
    d_pub = round(float(rng.uniform(3.8, 5.0)), 2)
    rooms: list[PlanRoom] = []
    x = 0.0
    for t, w in zip(private, w_priv, strict=True):
        rooms.append(PlanRoom(len(rooms), t, Rect(x, 0.0, round(x + w, 2), d_priv)))
        x = round(x + w, 2)
    corridor = PlanRoom(len(rooms), "corridor", Rect(0.0, d_priv, total, round(d_priv + d_cor, 2)))
    rooms.append(corridor)
    y0, y1 = corridor.rect.y1, round(corridor.rect.y1 + d_pub, 2)
    x = 0.0
    for t, w in zip(public, w_pub, strict=True):
        rooms.append(PlanRoom(len(rooms), t, Rect(x, y0, round(x + w, 2), y1)))
        x = round(x + w, 2)
    living = next(r for r in rooms if r.type == "living_room")
    at_end = living.rect.x0 < 1e-9 or abs(living.rect.x1 - total) < 1e-9
    deep = (
        at_end
        and d_cor >= 1.45
        and living.rect.width <= 6.2
        and living.rect.width < total - 2.0
        and rng.random() < DEEP_LIVING_P
    )
    if deep:
        # the living room also takes the corridor band at its end of the house: the corridor
        # stops at the living room, private rooms below it open onto the living room
        living.rect = Rect(living.rect.x0, d_priv, living.rect.x1, living.rect.y1)
        if living.rect.x0 < 1e-9:
            corridor.rect = Rect(living.rect.x1, d_priv, total, corridor.rect.y1)
        else:
            corridor.rect = Rect(0.0, d_priv, living.rect.x0, corridor.rect.y1)
    plan = FloorPlan(rooms)
    by_type = {r.id: r.type for r in rooms}
    # en-suite bathrooms: a door to the neighbouring bedroom, and half of them no corridor door
    ensuite_only: set[int] = set()
    priv_ids = [r.id for r in rooms if r.rect.y1 <= d_priv + 1e-9]
    for a, b in zip(priv_ids, priv_ids[1:], strict=False):
        if {by_type[a], by_type[b]} == {"bedroom", "bathroom"} and rng.random() < 0.35:
            if plain_doorway(plan, a, b, rng, required=False) and rng.random() < 0.5:
                ensuite_only.add(a if by_type[a] == "bathroom" else b)
    for r in rooms:
        if r.type == "corridor" or r.id in ensuite_only:
            continue
        if r.rect.y1 <= d_priv + 1e-9:  # private band: corridor, else the deep living room
            if not plain_doorway(plan, r.id, corridor.id, rng, required=False):
                if r.type == "bathroom" and r.id not in ensuite_ids(plan, r.id):
                    raise FloorPlanError(f"bathroom {r.id} would open onto the living room")
                if r.type != "bathroom":
                    plain_doorway(plan, r.id, living.id, rng)
        elif r.type in ("bedroom", "office", "living_room"):
            plain_doorway(plan, r.id, corridor.id, rng)
        elif r.type == "dining_room" and rng.random() < 0.6:
            plain_doorway(plan, r.id, corridor.id, rng)
        elif r.type == "kitchen" and rng.random() < 0.35:
            plain_doorway(plan, r.id, corridor.id, rng)
    # public band: living/dining/kitchen neighbours open onto each other
    pub_ids = [r.id for r in rooms if abs(r.rect.y1 - y1) < 1e-9]  # in x order
    for a, b in zip(pub_ids, pub_ids[1:], strict=False):
        ta, tb = by_type[a], by_type[b]
        if {ta, tb} <= set(PUBLIC_TYPES):
            # open-plan living areas: a wide opening rather than a door now and then
            wide = OPEN_PLAN_WIDTH if rng.random() < 0.45 else DOOR_MAX_WIDTH
            plain_doorway(plan, a, b, rng, max_width=wide)
    return plan


def _plan_grid4(rng: np.random.Generator, spans: RoomSpans) -> FloorPlan:
    public = ["living_room", "kitchen"]
    private = ["bedroom", "bathroom"]
    if rng.random() < 0.5:
        public.reverse()
        private.reverse()
    w_pub = _band_widths(public, None, rng, spans)
    w_priv = _band_widths(private, None, rng, spans)
    total = round(max(sum(w_pub), sum(w_priv)), 2)
    w_pub = _band_widths(public, total, rng, spans)
    w_priv = _band_widths(private, total, rng, spans)
    w_pub[-1] = round(total - w_pub[0], 2)
    w_priv[-1] = round(total - w_priv[0], 2)
    d_priv = round(float(rng.uniform(3.2, 4.0)), 2)
    d_pub = round(float(rng.uniform(3.8, 4.8)), 2)
    rooms = [
        PlanRoom(0, private[0], Rect(0.0, 0.0, w_priv[0], d_priv)),
        PlanRoom(1, private[1], Rect(w_priv[0], 0.0, total, d_priv)),
        PlanRoom(2, public[0], Rect(0.0, d_priv, w_pub[0], round(d_priv + d_pub, 2))),
        PlanRoom(3, public[1], Rect(w_pub[0], d_priv, total, round(d_priv + d_pub, 2))),
    ]
    plan = FloorPlan(rooms)
    ids = {r.type: r.id for r in rooms}
    plain_doorway(plan, ids["living_room"], ids["kitchen"], rng)
    plain_doorway(plan, ids["bedroom"], ids["bathroom"], rng)
    plain_doorway(plan, ids["living_room"], ids["bedroom"], rng)
    return plan


def _transpose(plan: FloorPlan) -> FloorPlan:
    rooms = [PlanRoom(r.id, r.type, r.rect.transposed()) for r in plan.rooms]
    doors = [
        PlanDoor(d.id, d.room_a, d.room_b, (d.p0[1], d.p0[0]), (d.p1[1], d.p1[0]))
        for d in plan.doors
    ]
    return FloorPlan(rooms, doors)


def generate_floor_plan(
    rng: np.random.Generator, n_rooms: int | None = None, spans: RoomSpans = ROOM_WIDTH
) -> FloorPlan:
    """A random house of 4 to 10 rooms (a corridor in every house of five rooms or more), rooms
    sized from `spans`."""
    if n_rooms is None:
        n_rooms = int(rng.integers(4, 11))
    if not 4 <= n_rooms <= 10:
        raise FloorPlanError(f"n_rooms must be 4..10, got {n_rooms}")
    problem: FloorPlanError | None = None
    for _ in range(20):  # a sample that breaks a rule is redrawn from the same stream
        try:
            plan = (
                _plan_grid4(rng, spans)
                if n_rooms == 4
                else _plan_with_corridor(n_rooms, rng, spans)
            )
            if rng.random() < 0.5:
                plan = _transpose(plan)
            check_floor_plan(plan)
            return plan
        except FloorPlanError as exc:
            problem = exc
    raise FloorPlanError(f"no valid {n_rooms}-room plan in 20 draws: {problem}")
