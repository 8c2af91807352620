"""Floor-plan model: rooms, doorways and wall boxes as pure 2D geometry (no MuJoCo here).

Rooms are axis-aligned rectangles (or, in generator v2, unions of rectangles) whose edges lie
on wall centre lines; each room gets its own inner wall skin so walls take the room's colour.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from objnav_mj.errors import ObjnavError

WALL_HALF = 0.06  # each room's inner wall skin is this thick, so shared walls are 0.12 m

RoomSpans = Mapping[str, tuple[float, float]]
"""Room type -> (low, high) metres a room of that type spans along its band: a generator
recipe's data, read by its floor-plan stage."""


def draw_cm(rng: np.random.Generator, lo: float, hi: float) -> float:
    """A uniform draw in [lo, hi) rounded to centimetres (plan sizes stay short in the files)."""
    return round(float(rng.uniform(lo, hi)), 2)


class FloorPlanError(ObjnavError, ValueError):
    """A plan violates one of the rules (connectivity, door width, room adjacency)."""


@dataclass(frozen=True)
class Rect:
    """Axis-aligned rectangle [x0, x1] x [y0, y1] in metres."""

    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def width(self) -> float:
        return self.x1 - self.x0

    @property
    def depth(self) -> float:
        return self.y1 - self.y0

    @property
    def area(self) -> float:
        return self.width * self.depth

    @property
    def center(self) -> tuple[float, float]:
        return (0.5 * (self.x0 + self.x1), 0.5 * (self.y0 + self.y1))

    def transposed(self) -> Rect:
        return Rect(self.y0, self.x0, self.y1, self.x1)

    def inset(self, d: float) -> Rect:
        return Rect(self.x0 + d, self.y0 + d, self.x1 - d, self.y1 - d)

    def polygon(self) -> list[tuple[float, float]]:
        """Counter-clockwise corners, first not repeated."""
        return [(self.x0, self.y0), (self.x1, self.y0), (self.x1, self.y1), (self.x0, self.y1)]


@dataclass
class PlanRoom:
    """A room of the plan; `rect` is at wall centre lines.

    Generator v2 adds the room's `storey` and `extra` rectangles that join `rect` without a
    wall between them (an L-shaped room is `rect` plus one extra rectangle)."""

    id: int
    type: str
    rect: Rect
    storey: int = 0
    extra: list[Rect] = field(default_factory=list)

    @property
    def rects(self) -> list[Rect]:
        return [self.rect, *self.extra]

    @property
    def area(self) -> float:
        return sum(r.area for r in self.rects)

    def polygon(self) -> list[tuple[float, float]]:
        """Counter-clockwise outline of the union of the room's rectangles."""
        if not self.extra:
            return self.rect.polygon()
        from shapely.geometry import box
        from shapely.ops import unary_union

        shape = unary_union([box(r.x0, r.y0, r.x1, r.y1) for r in self.rects]).simplify(1e-6)
        coords = list(shape.exterior.coords)[:-1]
        if shape.exterior.is_ccw is False:
            coords.reverse()
        return [(float(x), float(y)) for x, y in coords]


@dataclass
class PlanDoor:
    """An open doorway (a gap in both rooms' wall skins) on the wall line between two rooms."""

    id: int
    room_a: int
    room_b: int
    p0: tuple[float, float]
    p1: tuple[float, float]
    open_plan: bool = False  # v2: the whole shared wall is left out (no wall, no lintel)
    leaf: DoorLeaf | None = None  # v2: an open door leaf standing in the doorway

    @property
    def width(self) -> float:
        return float(np.hypot(self.p1[0] - self.p0[0], self.p1[1] - self.p0[1]))

    @property
    def vertical(self) -> bool:
        """True when the door lies on a wall running along y (x constant)."""
        return abs(self.p0[0] - self.p1[0]) < 1e-9


@dataclass(frozen=True)
class DoorLeaf:
    """An open door leaf of `width` m hinged at `hinge` (x, y) and swung into room `room_id`;
    `direction` is the world angle (radians) from the hinge along the open leaf."""

    room_id: int
    hinge: tuple[float, float]
    direction: float
    width: float


@dataclass(frozen=True)
class StairFlight:
    """A straight staircase (optionally with a mid landing) from storey `bottom` to `bottom+1`.

    `rect` is its footprint at wall centre lines; it climbs along `up` ('+x', '-x', '+y',
    '-y'); `rail_side` is the open long side ('w', 'e', 's' or 'n') that carries the railing."""

    id: int
    bottom: int
    rect: Rect
    up: str
    n_risers: int
    tread: float
    landing: float  # depth of the mid landing, 0 for none
    rail_side: str


@dataclass
class WallBox:
    """One box of wall: footprint rectangle, z range, the room whose skin it is."""

    room_id: int
    rect: Rect
    z0: float
    z1: float
    name: str


@dataclass
class FloorPlan:
    """Rooms and doors of one house."""

    rooms: list[PlanRoom]
    doors: list[PlanDoor] = field(default_factory=list)
    n_storeys: int = 1  # v2
    stairs: list[StairFlight] = field(default_factory=list)  # v2

    @property
    def bounds(self) -> Rect:
        return Rect(
            min(r.rect.x0 for r in self.rooms),
            min(r.rect.y0 for r in self.rooms),
            max(r.rect.x1 for r in self.rooms),
            max(r.rect.y1 for r in self.rooms),
        )

    def room(self, room_id: int) -> PlanRoom:
        return next(r for r in self.rooms if r.id == room_id)

    def doors_of(self, room_id: int) -> list[PlanDoor]:
        return [d for d in self.doors if room_id in (d.room_a, d.room_b)]

    def neighbours(self, room_id: int) -> list[int]:
        """Rooms reachable through one doorway."""
        doors = self.doors_of(room_id)
        return sorted({d.room_b if d.room_a == room_id else d.room_a for d in doors})


def shared_edge(a: Rect, b: Rect, tol: float = 1e-6) -> tuple[str, float, float, float] | None:
    """The wall two rectangles share: ('v', x, y_lo, y_hi) or ('h', y, x_lo, x_hi), else None."""
    for xa, xb in ((a.x1, b.x0), (a.x0, b.x1)):
        if abs(xa - xb) < tol:
            lo, hi = max(a.y0, b.y0), min(a.y1, b.y1)
            if hi - lo > tol:
                return ("v", xa, lo, hi)
    for ya, yb in ((a.y1, b.y0), (a.y0, b.y1)):
        if abs(ya - yb) < tol:
            lo, hi = max(a.x0, b.x0), min(a.x1, b.x1)
            if hi - lo > tol:
                return ("h", ya, lo, hi)
    return None
