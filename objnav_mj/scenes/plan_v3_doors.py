"""Doors of a generator-v3 storey: which rooms connect, from the storey's hall outwards.

Rooms join along walls they share (at least DOOR_WALL m). A spanning pass from the storey's
root hall connects every room, preferring halls and corridors; some rooms are reached only
through a host room (en-suite bathrooms through a bedroom, kitchens through the dining or
living room, studies through a bedroom or the living room, dining rooms through the living
room). Extra doors then close loops in the room graph. Each doorway is cut by `openings.py`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from objnav_mj.scenes.openings import door_between
from objnav_mj.scenes.plan_model import FloorPlan, FloorPlanError, PlanRoom, shared_edge
from objnav_mj.scenes.plan_rules import HALL_TYPES

DOOR_WALL = 1.3  # shortest shared wall that takes a 0.8 m doorway with its end margins
PUBLIC = ("living_room", "dining_room", "kitchen")
BATH_SIDES = ("corridor", "entrance_hall", "bedroom")  # what a bathroom may open onto
HOSTS: dict[str, tuple[tuple[str, ...], float]] = {
    "bathroom": (("bedroom",), 0.75),
    "kitchen": (("dining_room", "living_room"), 0.6),
    "office": (("bedroom", "living_room"), 0.45),
    "dining_room": (("living_room", "kitchen"), 0.3),
}
"""Room type -> (the host types it may be reached through only, how often it is)."""
OPEN_PUBLIC_P = 0.6  # public rooms side by side share an open-plan area (no wall)


def _shared(a: PlanRoom, b: PlanRoom) -> float:
    edges = [e for x in a.rects for y in b.rects if (e := shared_edge(x, y)) is not None]
    return max((e[3] - e[2] for e in edges), default=0.0)


def adjacency(rooms: Sequence[PlanRoom]) -> dict[int, list[int]]:
    """Room id -> ids of the rooms sharing at least DOOR_WALL m of wall with it."""
    out: dict[int, list[int]] = {r.id: [] for r in rooms}
    for i, a in enumerate(rooms):
        for b in rooms[i + 1 :]:
            if _shared(a, b) >= DOOR_WALL:
                out[a.id].append(b.id)
                out[b.id].append(a.id)
    return out


def _allowed(room: PlanRoom, other: PlanRoom, hosts: dict[int, tuple[str, ...]]) -> bool:
    if room.id in hosts and other.type not in hosts[room.id]:
        return False
    return room.type != "bathroom" or other.type in BATH_SIDES


def _kind(a: PlanRoom, b: PlanRoom, rng: np.random.Generator) -> str:
    if a.type in HALL_TYPES and b.type in HALL_TYPES:
        return "open"
    if a.type in PUBLIC and b.type in PUBLIC:
        return "open" if rng.random() < OPEN_PUBLIC_P else "wide"
    if "living_room" in (a.type, b.type) and (a.type in HALL_TYPES or b.type in HALL_TYPES):
        return "wide"
    return "leaf"


def _score(u: PlanRoom, v: PlanRoom, hosts: dict[int, tuple[str, ...]]) -> float:
    hall_u, hall_v = u.type in HALL_TYPES, v.type in HALL_TYPES
    if hall_u and hall_v:
        return 5.0
    if v.id in hosts:
        return 3.5
    if hall_u:
        return 4.0
    if u.type in PUBLIC and v.type in PUBLIC:
        return 3.0
    return 1.0


def _connect(plan: FloorPlan, u: PlanRoom, v: PlanRoom, rng: np.random.Generator) -> bool:
    kind = _kind(u, v, rng)
    into = v.id if u.type in HALL_TYPES or v.type not in HALL_TYPES else u.id
    return door_between(plan, u.id, v.id, rng, kind=kind, swing_into=into, required=False)


def storey_doors(
    plan: FloorPlan, rooms: Sequence[PlanRoom], root: PlanRoom, rng: np.random.Generator
) -> None:
    """Connect every room of one storey to `root` and add loop doors."""
    by_id = {r.id: r for r in rooms}
    adj = adjacency(rooms)
    hosts: dict[int, tuple[str, ...]] = {}
    for r in rooms:
        spec = HOSTS.get(r.type)
        if spec and any(by_id[n].type in spec[0] for n in adj[r.id]) and rng.random() < spec[1]:
            hosts[r.id] = spec[0]
    joined = {root.id}
    while len(joined) < len(rooms):
        edges = [
            (_score(by_id[u], by_id[v], hosts), float(rng.random()), u, v)
            for u in sorted(joined)
            for v in adj[u]
            if v not in joined and _allowed(by_id[v], by_id[u], hosts)
        ]
        if not edges:
            if not hosts:
                raise FloorPlanError(f"storey {root.storey}: rooms cannot all be connected")
            hosts.clear()  # a host room out of reach: reach its guest another way
            continue
        _, _, u, v = max(edges)
        if _connect(plan, by_id[u], by_id[v], rng):
            joined.add(v)
        else:
            adj[u].remove(v)
            adj[v].remove(u)
    _kitchen_doors(plan, rooms, adj, rng)
    _loop_doors(plan, rooms, adj, hosts, rng)


def _kitchen_doors(
    plan: FloorPlan, rooms: Sequence[PlanRoom], adj: dict[int, list[int]], rng: np.random.Generator
) -> None:
    """A kitchen reached from a hall also opens onto a living or dining room beside it."""
    by_id = {r.id: r for r in rooms}
    for r in rooms:
        if r.type != "kitchen":
            continue
        if any(plan.room(n).type in PUBLIC[:2] for n in plan.neighbours(r.id)):
            continue
        for n in adj[r.id]:
            if by_id[n].type in PUBLIC[:2] and _connect(plan, by_id[n], r, rng):
                break
        else:
            raise FloorPlanError(f"kitchen {r.id} is not next to a living or dining room")


LOOP_DOORS = (0, 1, 1, 2)  # loop doors per storey, one drawn


def _loop_doors(
    plan: FloorPlan,
    rooms: Sequence[PlanRoom],
    adj: dict[int, list[int]],
    hosts: dict[int, tuple[str, ...]],
    rng: np.random.Generator,
) -> None:
    """A few doors between rooms already connected another way: loops in the room graph."""
    by_id = {r.id: r for r in rooms}
    pairs = [
        (a, b)
        for a in sorted(adj)
        for b in adj[a]
        if a < b
        and b not in plan.neighbours(a)
        and _allowed(by_id[a], by_id[b], hosts)
        and _allowed(by_id[b], by_id[a], hosts)
    ]
    rng.shuffle(pairs)
    want = LOOP_DOORS[int(rng.integers(len(LOOP_DOORS)))]
    for a, b in pairs[:want]:
        _connect(plan, by_id[a], by_id[b], rng)
