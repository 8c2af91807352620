"""Blocks of a generator-v3 storey: the main bar, its wings and the courtyard's far bar, cut
into full-depth columns (halls, stair halls, a living room), corridors and bands of rooms.

Pure geometry before the plan is mirrored or transposed: the main bar spans x in [0, L] and
y in [0, D]; wings stand on its north side and run north; the far bar of a courtyard house
closes the ring. A wing's corridor meets the main bar's corridor through the bar's north band
(a branching hallway), or a column directly where it lands on one. The bands are filled with
rooms later (`fill_segments`), from the storey's room groups.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from objnav_mj.scenes.plan_model import FloorPlan, FloorPlanError, PlanRoom, Rect, RoomSpans

MIN_ROOM = 1.9  # narrowest room side (the house rules' bound)
TOL = 1e-6


@dataclass(frozen=True)
class Column:
    """A full-depth room of the main bar at x in [x0, x1]: a hall, stair hall or living room."""

    x0: float
    x1: float
    type: str
    end: str  # 'w', 'e' or 'mid'

    @property
    def width(self) -> float:
        return self.x1 - self.x0


@dataclass(frozen=True)
class Wing:
    """A wing on the main bar's north side at x in [x0, x1], `length` m long; `corridor` is the
    x interval of its corridor (None: an open wing of rooms through rooms)."""

    name: str
    x0: float
    x1: float
    length: float
    corridor: tuple[float, float] | None


@dataclass(frozen=True)
class Bands:
    """Depths of the main bar: south band, corridor (0: no corridor, an open plan), north band."""

    south: float
    corridor: float
    north: float

    @property
    def depth(self) -> float:
        return round(self.south + self.corridor + self.north, 2)

    @property
    def corridor_top(self) -> float:
        return round(self.south + self.corridor, 2)


@dataclass(frozen=True)
class FarBar:
    """The courtyard's far bar: a corridor on the court side, then a band of rooms."""

    y0: float
    corridor: float
    band: float


@dataclass
class Segment:
    """A band piece to fill with rooms laid along `axis` ('x' or 'y'), from its low end."""

    rect: Rect
    axis: str
    block: str
    types: list[str] = field(default_factory=list)
    widths: list[float] = field(default_factory=list)

    @property
    def length(self) -> float:
        return self.rect.width if self.axis == "x" else self.rect.depth


def _add(plan: FloorPlan, storey: int, kind: str, rect: Rect) -> PlanRoom:
    room = PlanRoom(len(plan.rooms), kind, rect, storey)
    plan.rooms.append(room)
    return room


def _pieces(lo: float, hi: float, cuts: Sequence[tuple[float, float]]) -> list[tuple[float, float]]:
    """[lo, hi] without the cut intervals; a leftover sliver too narrow for a room is an error."""
    out, at = [], lo
    for c0, c1 in sorted(cuts):
        if c0 - at > TOL:
            out.append((at, c0))
        at = max(at, c1)
    if hi - at > TOL:
        out.append((at, hi))
    for a, b in out:
        if b - a < MIN_ROOM:
            raise FloorPlanError(f"a {b - a:.2f} m band piece is too narrow for a room")
    return out


def lay_storey(
    plan: FloorPlan,
    storey: int,
    length: float,
    bands: Bands,
    columns: Sequence[Column],
    wings: Sequence[Wing],
    far: FarBar | None,
) -> tuple[list[Segment], dict[str, PlanRoom]]:
    """Append a storey's columns and corridors to `plan`; return the band segments to fill and
    the storey's circulation rooms by name ('col_w', 'col_e', 'col_mid', 'corr_<i>',
    'wing_<name>', 'far')."""
    cols = sorted(columns, key=lambda c: c.x0)
    hubs: dict[str, PlanRoom] = {}
    segments: list[Segment] = []
    depth, y_c0, y_c1 = bands.depth, bands.south, bands.corridor_top
    for c in cols:
        hubs[f"col_{c.end}"] = _add(plan, storey, c.type, Rect(c.x0, 0.0, c.x1, depth))
    gaps = _pieces(0.0, length, [(c.x0, c.x1) for c in cols])
    in_col = {
        w.name: next(
            (c for c in cols if c.x0 - TOL <= w.corridor[0] and w.corridor[1] <= c.x1 + TOL), None
        )
        for w in wings
        if w.corridor is not None
    }
    for i, (a, b) in enumerate(gaps):
        if bands.corridor > 0:
            hubs[f"corr_{i}"] = _add(plan, storey, "corridor", Rect(a, y_c0, b, y_c1))
            segments.append(Segment(Rect(a, 0.0, b, y_c0), "x", "main"))
            cuts = [
                w.corridor
                for w in wings
                if w.corridor is not None
                and in_col[w.name] is None
                and a - TOL <= w.corridor[0]
                and w.corridor[1] <= b + TOL
            ]
            for p0, p1 in _pieces(a, b, cuts):
                segments.append(Segment(Rect(p0, y_c1, p1, depth), "x", "main"))
        else:
            segments.append(Segment(Rect(a, 0.0, b, y_c0), "x", "main"))
            segments.append(Segment(Rect(a, y_c0, b, depth), "x", "main"))
    for w in wings:
        y_end = round(depth + w.length, 2)
        if w.corridor is None:
            width = w.x1 - w.x0
            if width >= 2 * MIN_ROOM + 2.6:
                mid = round(w.x0 + width / 2, 2)
                parts = [(w.x0, mid), (mid, w.x1)]
            else:
                parts = [(w.x0, w.x1)]
            for p0, p1 in parts:
                segments.append(Segment(Rect(p0, depth, p1, y_end), "y", f"wing_{w.name}"))
            continue
        c0, c1 = w.corridor
        bottom = depth if in_col[w.name] is not None or bands.corridor <= 0 else y_c1
        top = far.y0 if far is not None else y_end
        hubs[f"wing_{w.name}"] = _add(plan, storey, "corridor", Rect(c0, bottom, c1, top))
        for p0, p1 in _pieces(w.x0, w.x1, [w.corridor]):
            segments.append(Segment(Rect(p0, depth, p1, y_end), "y", f"wing_{w.name}"))
    if far is not None:
        x0, x1 = min(w.x0 for w in wings), max(w.x1 for w in wings)
        y_mid = round(far.y0 + far.corridor, 2)
        hubs["far"] = _add(plan, storey, "corridor", Rect(x0, far.y0, x1, y_mid))
        top = round(y_mid + far.band, 2)
        segments.append(Segment(Rect(x0, y_mid, x1, top), "x", "far"))
    return segments, hubs


Group = tuple[str, ...]


def _nominal(t: str, spans: RoomSpans, rng: np.random.Generator) -> float:
    return float(rng.uniform(*spans[t]))


def fill_segments(
    segments: list[Segment],
    required: Sequence[Group],
    optional: Sequence[Group],
    fillers: Sequence[str],
    spans: RoomSpans,
    rng: np.random.Generator,
    public_block: str = "main",
) -> None:
    """Give every segment its rooms: the required groups first (the first one, the public
    rooms, in the `public_block`), the optional ones while they fit, then filler rooms; widths
    drawn from `spans` and stretched (bathrooms keep theirs) to fill each segment exactly."""
    used = [0.0] * len(segments)
    nominal: list[list[float]] = [[] for _ in segments]
    order = list(optional)
    rng.shuffle(order)
    groups = list(required)
    longest = max((s.length for s in segments if s.block == public_block), default=0.0)
    if groups and longest < 0.8 * sum(float(np.mean(spans[t])) for t in groups[0]):
        # no band holds the public rooms side by side: they go to bands of their own
        groups = [(t,) for t in groups[0]] + groups[1:]
    n_public = len(groups) - len(required) + 1
    required = groups
    for gi, group in enumerate([*required, *order]):
        widths = [_nominal(t, spans, rng) for t in group]
        need = sum(widths)
        pool = [
            i
            for i, s in enumerate(segments)
            if (gi >= n_public or s.block == public_block) and s.rect.depth >= MIN_ROOM
        ]
        if not pool:
            raise FloorPlanError(f"no band for room group {group}")
        best = max(pool, key=lambda i: segments[i].length - used[i])
        room_left = segments[best].length - used[best]
        if gi >= len(required) and room_left < 0.9 * need:
            continue
        segments[best].types.extend(group)
        nominal[best].extend(widths)
        used[best] += need
    for i, s in enumerate(segments):
        while True:
            left = s.length - used[i]
            fits = [t for t in fillers if spans[t][0] <= left]
            if left < 2.6 and s.types or left < MIN_ROOM:
                break
            if fits:
                t = fits[int(rng.integers(len(fits)))]
                w = min(_nominal(t, spans, rng), left)
            else:  # a short piece: the smallest filler, as wide as the piece
                t, w = min(fillers, key=lambda f: spans[f][0]), left
            s.types.append(t)
            nominal[i].append(w)
            used[i] += w
        if not s.types:
            raise FloorPlanError(f"a {s.length:.2f} m band piece holds no room")
        s.widths = _stretch(s.types, nominal[i], s.length)


def _stretch(types: list[str], widths: list[float], total: float) -> list[float]:
    """Widths summing to `total`: bathrooms keep theirs, the others share the difference."""
    fixed = sum(w for t, w in zip(types, widths, strict=True) if t == "bathroom")
    free = [i for i, t in enumerate(types) if t != "bathroom"]
    if not free:
        free, fixed = list(range(len(types))), 0.0
    scale = (total - fixed) / sum(widths[i] for i in free)
    out = [w * scale if i in free else w for i, w in enumerate(widths)]
    rounded = [round(w, 2) for w in out]
    rounded[-1] = round(total - sum(rounded[:-1]), 2)
    if min(rounded) < MIN_ROOM or scale < 0.75 or scale > 1.9:
        raise FloorPlanError(f"band of {types} cannot fill {total:.2f} m (scale {scale:.2f})")
    return rounded


def place_segment_rooms(plan: FloorPlan, storey: int, segment: Segment) -> list[PlanRoom]:
    """The segment's rooms, appended to `plan` from its low end."""
    r = segment.rect
    at = r.x0 if segment.axis == "x" else r.y0
    out = []
    for i, (t, w) in enumerate(zip(segment.types, segment.widths, strict=True)):
        last = i == len(segment.types) - 1
        if segment.axis == "x":
            end = r.x1 if last else round(at + w, 2)
            rect = Rect(at, r.y0, end, r.y1)
        else:
            end = r.y1 if last else round(at + w, 2)
            rect = Rect(r.x0, at, r.x1, end)
        out.append(_add(plan, storey, t, rect))
        at = end
    return out
