"""House rules of a floor plan: connectivity, door widths, room sizes and adjacency."""

from __future__ import annotations

from objnav_mj.scenes.plan_model import FloorPlan, FloorPlanError, Rect, shared_edge

DOOR_MIN_WIDTH = 0.9  # generator v1's narrowest doorway


def ensuite_ids(plan: FloorPlan, room_id: int) -> set[int]:
    """`room_id` if it already has a door to a bedroom (an en-suite bathroom), else empty."""
    types = {r.id: r.type for r in plan.rooms}
    return {room_id} if any(types[n] == "bedroom" for n in plan.neighbours(room_id)) else set()


def check_floor_plan(plan: FloorPlan) -> None:
    """Raise FloorPlanError unless the plan keeps the house rules."""
    import networkx as nx

    n = len(plan.rooms)
    if not 4 <= n <= 10:
        raise FloorPlanError(f"{n} rooms, expected 4..10")
    graph = nx.Graph()
    graph.add_nodes_from(r.id for r in plan.rooms)
    for d in plan.doors:
        if d.width < DOOR_MIN_WIDTH - 1e-6:
            raise FloorPlanError(f"door {d.id} is {d.width:.2f} m wide (< {DOOR_MIN_WIDTH})")
        edge = shared_edge(plan.room(d.room_a).rect, plan.room(d.room_b).rect)
        if edge is None:
            raise FloorPlanError(f"door {d.id} joins rooms {d.room_a}, {d.room_b} with no wall")
        graph.add_edge(d.room_a, d.room_b)
    if not nx.is_connected(graph):
        raise FloorPlanError("not every room is reachable through doorways")
    types = {r.id: r.type for r in plan.rooms}
    if n >= 6 and "corridor" not in types.values():
        raise FloorPlanError(f"{n} rooms but no corridor")
    for r in plan.rooms:
        nbrs = {types[i] for i in plan.neighbours(r.id)}
        if r.type == "bathroom" and not nbrs & {"corridor", "bedroom"}:
            raise FloorPlanError(f"bathroom {r.id} opens onto {sorted(nbrs)}")
        if r.type == "kitchen" and not nbrs & {"living_room", "dining_room"}:
            raise FloorPlanError(f"kitchen {r.id} is not next to a living or dining room")
        lo = 1.2 if r.type == "corridor" else 1.9
        if min(r.rect.width, r.rect.depth) < lo:
            raise FloorPlanError(
                f"room {r.id} ({r.type}) is only {r.rect.width:.2f} x {r.rect.depth:.2f} m"
            )
    for i, a in enumerate(plan.rooms):
        for b in plan.rooms[i + 1 :]:
            ox = min(a.rect.x1, b.rect.x1) - max(a.rect.x0, b.rect.x0)
            oy = min(a.rect.y1, b.rect.y1) - max(a.rect.y0, b.rect.y0)
            if ox > 1e-6 and oy > 1e-6:
                raise FloorPlanError(f"rooms {a.id} and {b.id} overlap")


V2_ROOMS = (10, 16)
V2_DOOR_MIN_WIDTH = 0.8
HALL_TYPES = ("corridor", "entrance_hall")


def check_plan_v2(plan: FloorPlan) -> None:
    """Raise FloorPlanError unless a generator-v2 plan keeps the house rules: 10-16 rooms,
    every room reachable through doorways and stairs, doorways >= 0.8 m, bathrooms off a
    hall or bedroom, kitchens beside a living or dining room, no overlaps on a storey."""
    check_storeyed_plan(plan, V2_ROOMS)


def check_storeyed_plan(plan: FloorPlan, room_range: tuple[int, int]) -> None:
    """The house rules of a plan with storeys and stairs (generators 2 and 3), with its room
    count in `room_range`."""
    import networkx as nx

    n = len(plan.rooms)
    if not room_range[0] <= n <= room_range[1]:
        raise FloorPlanError(f"{n} rooms, expected {room_range[0]}..{room_range[1]}")
    graph = nx.Graph()
    graph.add_nodes_from(r.id for r in plan.rooms)
    for d in plan.doors:
        a, b = plan.room(d.room_a), plan.room(d.room_b)
        if a.storey != b.storey:
            raise FloorPlanError(f"door {d.id} joins rooms on different storeys")
        if d.width < V2_DOOR_MIN_WIDTH - 1e-6:
            raise FloorPlanError(f"door {d.id} is {d.width:.2f} m wide (< {V2_DOOR_MIN_WIDTH})")
        if not any(shared_edge(x, y) for x in a.rects for y in b.rects):
            raise FloorPlanError(f"door {d.id} joins rooms {a.id}, {b.id} with no wall")
        graph.add_edge(a.id, b.id)
    for s in plan.stairs:
        ends = [
            next((r.id for r in plan.rooms if r.storey == k and _contains(r.rects, s.rect)), None)
            for k in (s.bottom, s.bottom + 1)
        ]
        if None in ends:
            raise FloorPlanError(f"stairs {s.id} do not stand in a room on both storeys")
        graph.add_edge(*ends)
    if not nx.is_connected(graph):
        raise FloorPlanError("not every room is reachable through doorways and stairs")
    types = {r.id: r.type for r in plan.rooms}
    for r in plan.rooms:
        nbrs = {types[i] for i in plan.neighbours(r.id)}
        if r.type == "bathroom" and not nbrs & {"corridor", "entrance_hall", "bedroom"}:
            raise FloorPlanError(f"bathroom {r.id} opens onto {sorted(nbrs)}")
        if r.type == "kitchen" and not nbrs & {"living_room", "dining_room"}:
            raise FloorPlanError(f"kitchen {r.id} is not next to a living or dining room")
        lo = 1.2 if r.type in HALL_TYPES else 1.9
        for rect in r.rects[:1] if r.type not in HALL_TYPES else r.rects:
            if min(rect.width, rect.depth) < lo:
                raise FloorPlanError(
                    f"room {r.id} ({r.type}) is only {rect.width:.2f} x {rect.depth:.2f} m"
                )
    rects = [(r.id, r.storey, x) for r in plan.rooms for x in r.rects]
    for i, (ia, sa, a) in enumerate(rects):
        for ib, sb, b in rects[i + 1 :]:
            if sa != sb:
                continue
            ox = min(a.x1, b.x1) - max(a.x0, b.x0)
            oy = min(a.y1, b.y1) - max(a.y0, b.y0)
            if ox > 1e-6 and oy > 1e-6:
                raise FloorPlanError(f"rooms {ia} and {ib} overlap")


def _contains(rects: list[Rect], inner: Rect) -> bool:
    """Whether one of `rects` contains rectangle `inner`."""
    return any(
        r.x0 - 1e-6 <= inner.x0
        and r.y0 - 1e-6 <= inner.y0
        and inner.x1 <= r.x1 + 1e-6
        and inner.y1 <= r.y1 + 1e-6
        for r in rects
    )
