"""Layout figures of houses from their sidecars: plan family, rooms reached only through another
room, loops in the room graph, storeys, outline shapes, and how many rooms lie between the
entrance and the farthest room (what `split-stats` prints for the hard tier).

The room graph has a node per room and an edge per doorway and per staircase (joining the
rooms its footprint stands in on its two storeys). A room is reached only through another
room when none of its doorways opens onto a corridor or hall.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from objnav_mj.scenes.metadata import SceneMetadata
from objnav_mj.scenes.plan_rules import HALL_TYPES

if TYPE_CHECKING:
    import networkx as nx

OUTLINE_TOL_M2 = 0.5  # a storey outline this close to its bounding box's area is a rectangle


@dataclass(frozen=True)
class HouseLayout:
    """Layout figures of one house."""

    family: str
    storeys: int
    rooms: int
    through_rooms: int
    has_loop: bool
    outlines: tuple[str, ...]  # per storey, as the generator recorded it ('' if not recorded)
    non_rect_storeys: int
    entrance_depth: int  # doorways and flights from the entrance to the farthest room


def room_graph(meta: SceneMetadata) -> nx.Graph:
    """The networkx graph of rooms joined by doorways and staircases."""
    import networkx as nx
    from shapely.geometry import Polygon

    graph = nx.Graph()
    graph.add_nodes_from(r.id for r in meta.rooms)
    graph.add_edges_from((d.room_a, d.room_b) for d in meta.doors if d.room_b >= 0)
    shapes = {r.id: Polygon(r.polygon) for r in meta.rooms}
    for st in meta.stairs or []:
        centre = Polygon(st.footprint).centroid
        ends = [
            next(
                (r.id for r in meta.rooms if (r.storey or 0) == k and shapes[r.id].covers(centre)),
                None,
            )
            for k in (st.bottom_storey, st.top_storey)
        ]
        if None not in ends:
            graph.add_edge(*ends)
    return graph


def _non_rect_storeys(meta: SceneMetadata) -> int:
    from shapely.geometry import Polygon
    from shapely.ops import unary_union

    count = 0
    for k in meta.storey_floors():
        polys = [Polygon(r.polygon) for r in meta.rooms if (r.storey or 0) == k]
        if not polys:
            continue
        shape = (
            unary_union(polys).buffer(0.01, join_style="mitre").buffer(-0.01, join_style="mitre")
        )
        if shape.envelope.area - shape.area > OUTLINE_TOL_M2:
            count += 1
    return count


def entrance_room(meta: SceneMetadata) -> int:
    """The entrance hall's room id (the sidecar's `layout`, else the first entrance hall, else
    the first room on the lowest storey)."""
    if meta.layout is not None:
        return meta.layout.entrance_room
    halls = [r.id for r in meta.rooms if r.type == "entrance_hall"]
    return halls[0] if halls else min(meta.rooms, key=lambda r: (r.storey or 0, r.id)).id


def house_layout(meta: SceneMetadata) -> HouseLayout:
    """Layout figures of one house from its sidecar."""
    import networkx as nx

    graph = room_graph(meta)
    types = {r.id: r.type for r in meta.rooms}
    through = sum(
        1
        for r in meta.rooms
        if r.type not in HALL_TYPES
        and graph.degree(r.id) > 0
        and not any(types[n] in HALL_TYPES for n in graph.neighbors(r.id))
    )
    has_loop = graph.number_of_edges() > graph.number_of_nodes() - nx.number_connected_components(
        graph
    )
    depth = max(nx.single_source_shortest_path_length(graph, entrance_room(meta)).values())
    layout = meta.layout
    return HouseLayout(
        family=layout.family if layout is not None else "",
        storeys=len(meta.storey_floors()),
        rooms=len(meta.rooms),
        through_rooms=through,
        has_loop=bool(has_loop),
        outlines=tuple(layout.outlines) if layout is not None else (),
        non_rect_storeys=_non_rect_storeys(meta),
        entrance_depth=int(depth),
    )


def layout_summary(houses: list[HouseLayout]) -> dict[str, object]:
    """Split-wide layout figures (shares in [0, 1])."""
    n = len(houses)
    storeys = sum(h.storeys for h in houses)
    depths = np.array([h.entrance_depth for h in houses])
    return {
        "houses": n,
        "plan_families": dict(sorted(Counter(h.family or "unrecorded" for h in houses).items())),
        "through_room_share": sum(h.through_rooms for h in houses)
        / max(1, sum(h.rooms for h in houses)),
        "loop_house_share": float(np.mean([h.has_loop for h in houses])) if n else 0.0,
        "storey_counts": dict(sorted(Counter(h.storeys for h in houses).items())),
        "non_rect_storey_share": sum(h.non_rect_storeys for h in houses) / max(1, storeys),
        "outline_shapes": dict(
            sorted(
                Counter(
                    o for h in houses for o in h.outlines or ("unrecorded",) * h.storeys
                ).items()
            )
        ),
        "entrance_depth": {
            "median": float(np.median(depths)) if n else 0.0,
            "max": int(depths.max()) if n else 0,
            "share_5_or_more": float(np.mean(depths >= 5)) if n else 0.0,
        },
    }
