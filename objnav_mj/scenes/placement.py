"""Furnishing rooms from the placement priors: poses that are collision-free, keep doorways and a
walking path clear, and leave every object reachable by an agent of radius AGENT_RADIUS.

Works on one room at a time with a 5 cm occupancy grid of the room's interior. Floor-standing
objects occupy their footprint; objects `ontop` of another and flat rugs occupy nothing. Yaws are
multiples of 90 degrees so footprints stay axis-aligned rectangles.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from objnav_mj.constants import AGENT_RADIUS
from objnav_mj.scenes.catalogue import BUILDERS, build
from objnav_mj.scenes.furniture_parts import Builder, FurnitureModel
from objnav_mj.scenes.plan_model import WALL_HALF, FloorPlan, PlanRoom, Rect
from objnav_mj.scenes.priors import PriorEntry, RoomPrior

CELL = 0.05
NAV_MARGIN = 0.02  # navigable cells keep agent radius + this from every obstacle
APPROACH_DIST = 0.6  # an object is approachable if free floor lies this close to its footprint
CLEARANCE = 0.02  # minimum gap between two floor-standing objects
WALL_GAP = 0.01  # gap between an object's back and the wall skin
DOOR_KEEPOUT_DEPTH = 0.9
DOOR_KEEPOUT_SIDE = 0.1
TUCK_MARGIN = 0.12  # a chair tucked under a table keeps this far from the table's corners
SIDES = ("s", "n", "w", "e")
# yaw quarter-turn that makes the model's front (+y) point into the room from each wall
SIDE_YAW = {"s": 0, "n": 2, "w": 3, "e": 1}


Candidate = tuple[float, float, float, int, Rect, "str | None"]  # x, y, z, quarter, footprint, side


@dataclass
class Placed:
    """A furniture instance placed in a room (instance ids are assigned by the generator)."""

    model: FurnitureModel
    room_id: int
    x: float
    y: float
    z: float
    quarter: int  # yaw = quarter * pi / 2
    footprint: Rect
    side: str | None = None
    name: str | None = None
    supports: int = 0  # how many objects stand on it
    on_top: bool = False

    @property
    def yaw(self) -> float:
        return self.quarter * math.pi / 2

    @property
    def floor_standing(self) -> bool:
        return self.model.collide and not self.on_top and not self.model.wall_mounted

    def z_range(self) -> tuple[float, float]:
        lo, hi = self.model.aabb()
        return self.z + lo[2], self.z + hi[2]


@dataclass
class ObjectInstance:
    """A placed object with its scene-wide instance id."""

    instance_id: int
    placed: Placed


def rotate_rect(x0: float, y0: float, x1: float, y1: float, quarter: int) -> Rect:
    """Rotate a model-frame rectangle by quarter * 90 degrees about the origin."""
    q = quarter % 4
    if q == 0:
        return Rect(x0, y0, x1, y1)
    if q == 1:
        return Rect(-y1, x0, -y0, x1)
    if q == 2:
        return Rect(-x1, -y1, -x0, -y0)
    return Rect(y0, -x1, y1, -x0)


def model_footprint(model: FurnitureModel, quarter: int) -> Rect:
    lo, hi = model.aabb()
    return rotate_rect(lo[0], lo[1], hi[0], hi[1], quarter)


def _shift(r: Rect, dx: float, dy: float) -> Rect:
    return Rect(r.x0 + dx, r.y0 + dy, r.x1 + dx, r.y1 + dy)


def _inside(r: Rect, outer: Rect, tol: float = 1e-6) -> bool:
    return (
        r.x0 >= outer.x0 - tol
        and r.y0 >= outer.y0 - tol
        and r.x1 <= outer.x1 + tol
        and r.y1 <= outer.y1 + tol
    )


class RoomGrid:
    """Occupancy of one room's interior on a 5 cm grid plus doorway keep-out zones."""

    def __init__(
        self,
        room: PlanRoom,
        plan: FloorPlan,
        blocked: Sequence[Rect] = (),
        keepout: Sequence[Rect] = (),
        entries: Sequence[tuple[float, float]] = (),
    ) -> None:
        """`blocked` floor (stairs) is occupied, `keepout` (door leaves' swing, stair
        approaches) stays free of furniture, `entries` are extra points that must stay
        reachable (the top of a staircase)."""
        self.interior = room.rect.inset(WALL_HALF)
        self.nx = max(1, int(round(self.interior.width / CELL)))
        self.ny = max(1, int(round(self.interior.depth / CELL)))
        self.occ = np.zeros((self.ny, self.nx), dtype=bool)
        self.keepout = np.zeros_like(self.occ)
        self.entries: list[tuple[int, int]] = []
        r = room.rect
        for d in plan.doors_of(room.id):
            if d.vertical:
                x = d.p0[0]
                inward = 1.0 if abs(x - r.x0) < 1e-6 else -1.0
                xa, xb = sorted((x, x + inward * DOOR_KEEPOUT_DEPTH))
                zone = Rect(xa, d.p0[1] - DOOR_KEEPOUT_SIDE, xb, d.p1[1] + DOOR_KEEPOUT_SIDE)
                entry = (x + inward * 0.5, 0.5 * (d.p0[1] + d.p1[1]))
            else:
                y = d.p0[1]
                inward = 1.0 if abs(y - r.y0) < 1e-6 else -1.0
                ya, yb = sorted((y, y + inward * DOOR_KEEPOUT_DEPTH))
                zone = Rect(d.p0[0] - DOOR_KEEPOUT_SIDE, ya, d.p1[0] + DOOR_KEEPOUT_SIDE, yb)
                entry = (0.5 * (d.p0[0] + d.p1[0]), y + inward * 0.5)
            self.keepout[self.slices(zone)] = True
            self.entries.append(self.cell(*entry))
        self.hard = np.zeros_like(self.occ)  # blocked floor: not even a rug goes there
        for rect in blocked:
            self.occ[self.slices(rect)] = True
            self.hard[self.slices(rect)] = True
        for rect in keepout:
            self.keepout[self.slices(rect)] = True
        self.entries += [self.cell(*e) for e in entries]

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """(row, col) of a world point, clipped to the grid."""
        c = int(np.clip((x - self.interior.x0) / CELL, 0, self.nx - 1))
        r = int(np.clip((y - self.interior.y0) / CELL, 0, self.ny - 1))
        return r, c

    def slices(self, rect: Rect, grow: float = 0.0) -> tuple[slice, slice]:
        """Grid slices of the cells a rectangle (grown by `grow`) touches."""
        c0 = max(0, int(math.floor((rect.x0 - grow - self.interior.x0) / CELL)))
        c1 = min(self.nx, int(math.ceil((rect.x1 + grow - self.interior.x0) / CELL)))
        r0 = max(0, int(math.floor((rect.y0 - grow - self.interior.y0) / CELL)))
        r1 = min(self.ny, int(math.ceil((rect.y1 + grow - self.interior.y0) / CELL)))
        return slice(r0, max(r0, r1)), slice(c0, max(c0, c1))

    def navigable(self, occ: np.ndarray) -> np.ndarray:
        """Cells where the agent's centre fits: farther than radius + margin from obstacles."""
        free = np.pad(~occ, 1, constant_values=False)  # the walls bound the interior
        dist = ndimage.distance_transform_edt(free)[1:-1, 1:-1] * CELL
        return dist > AGENT_RADIUS + NAV_MARGIN

    def reachable(self, occ: np.ndarray) -> np.ndarray | None:
        """Navigable cells connected to the doorways; None if the doorways are cut apart."""
        nav = self.navigable(occ)
        labels, _ = ndimage.label(nav)
        door_labels = {int(labels[e]) for e in self.entries}
        if not self.entries:
            sizes = np.bincount(labels.ravel())
            sizes[0] = 0
            return labels == int(np.argmax(sizes)) if sizes.max() > 0 else None
        if 0 in door_labels or len(door_labels) != 1:
            return None
        return labels == door_labels.pop()


def part_boxes(p: Placed) -> np.ndarray:
    """(n, 2, 3) world bounding boxes of a placed model's parts (yaws are quarter turns)."""
    out = []
    for part in p.model.parts:
        (px, py, pz), (hx, hy, hz) = part.pos, part.half_extents()
        r = rotate_rect(px - hx, py - hy, px + hx, py + hy, p.quarter)
        out.append(
            [[p.x + r.x0, p.y + r.y0, p.z + pz - hz], [p.x + r.x1, p.y + r.y1, p.z + pz + hz]]
        )
    return np.array(out, dtype=float).reshape(-1, 2, 3)


def parts_overlap(a: Placed, b: Placed, clearance: float = 0.01) -> bool:
    """Whether any part of `a` comes within `clearance` of a part of `b` (3D boxes)."""
    ba, bb = part_boxes(a), part_boxes(b)
    lo = np.maximum(ba[:, None, 0], bb[None, :, 0])
    hi = np.minimum(ba[:, None, 1], bb[None, :, 1])
    return bool(((hi - lo) > -clearance).all(axis=2).any())


def _rect_gap(a: Rect, b: Rect) -> float:
    """Clearance between two rectangles (negative when they overlap)."""
    gx = max(a.x0 - b.x1, b.x0 - a.x1)
    gy = max(a.y0 - b.y1, b.y0 - a.y1)
    return max(gx, gy)


def _approachable(reach: np.ndarray, grid: RoomGrid, footprint: Rect) -> bool:
    return bool(reach[grid.slices(footprint, APPROACH_DIST)].any())


class RoomFurnisher:
    """Places one room's objects following its prior, entry by entry."""

    def __init__(
        self,
        room: PlanRoom,
        plan: FloorPlan,
        rng: np.random.Generator,
        grid: RoomGrid | None = None,
        no_decor_sides: Sequence[str] = (),
        strict: bool = False,
        catalogue: Mapping[str, Builder] = BUILDERS,
    ) -> None:
        """`strict` (generator v2) also requires things standing on others to be reachable;
        models come from `catalogue` (the generator recipe's)."""
        self.room = room
        self.catalogue = catalogue
        self.strict = strict
        self.rng = rng
        self.grid = grid or RoomGrid(room, plan)
        self.no_decor_sides = tuple(no_decor_sides)  # walls with windows: nothing hung there
        self.bounds = self.grid.interior
        self.placed: list[Placed] = []

    # ---- candidate poses -------------------------------------------------------------
    def _against(
        self, model: FurnitureModel, side: str, along: float | None, end: int | None = None
    ) -> tuple[float, float, int, Rect] | None:
        """Pose with the model's back against wall `side`; `along` in [0, 1] or an `end`."""
        q = SIDE_YAW[side]
        fp = model_footprint(model, q)
        b = self.bounds
        if side in ("s", "n"):
            lo, hi = b.x0 + WALL_GAP - fp.x0, b.x1 - WALL_GAP - fp.x1
            oy = b.y0 + WALL_GAP - fp.y0 if side == "s" else b.y1 - WALL_GAP - fp.y1
            if hi < lo:
                return None
            ox = lo if end == 0 else hi if end == 1 else lo + (hi - lo) * float(along or 0.0)
        else:
            lo, hi = b.y0 + WALL_GAP - fp.y0, b.y1 - WALL_GAP - fp.y1
            ox = b.x0 + WALL_GAP - fp.x0 if side == "w" else b.x1 - WALL_GAP - fp.x1
            if hi < lo:
                return None
            oy = lo if end == 0 else hi if end == 1 else lo + (hi - lo) * float(along or 0.0)
        return ox, oy, q, _shift(fp, ox, oy)

    def _candidate(
        self, entry: PriorEntry, model: FurnitureModel, anchor: Placed | None, mode: str
    ) -> Candidate | None:
        rng = self.rng
        if mode in ("wall", "corner"):
            side = SIDES[int(rng.integers(4))]
            if model.wall_mounted and side in self.no_decor_sides:
                return None
            end = int(rng.integers(2)) if mode == "corner" else None
            pose = self._against(model, side, float(rng.random()), end)
            return None if pose is None else (pose[0], pose[1], 0.0, pose[2], pose[3], side)
        if mode == "middle":
            q = int(rng.integers(2))
            fp = model_footprint(model, q)
            cx, cy = self.bounds.center
            ox = cx + rng.uniform(-0.25, 0.25) * self.bounds.width - 0.5 * (fp.x0 + fp.x1)
            oy = cy + rng.uniform(-0.25, 0.25) * self.bounds.depth - 0.5 * (fp.y0 + fp.y1)
            return ox, oy, 0.0, q, _shift(fp, ox, oy), None
        assert anchor is not None
        a = anchor.footprint
        gap = float(rng.uniform(*entry.gap))
        if mode == "facing" and anchor.side is not None:
            side = {"s": "n", "n": "s", "w": "e", "e": "w"}[anchor.side]
            q = SIDE_YAW[side]
            fp = model_footprint(model, q)
            b = self.bounds
            jitter = float(rng.normal(0.0, 0.15))
            if side in ("s", "n"):
                span = (b.x0 - fp.x0, b.x1 - fp.x1)
                target = 0.5 * (a.x0 + a.x1) - 0.5 * (fp.x0 + fp.x1) + jitter
            else:
                span = (b.y0 - fp.y0, b.y1 - fp.y1)
                target = 0.5 * (a.y0 + a.y1) - 0.5 * (fp.y0 + fp.y1) + jitter
            if span[1] < span[0]:
                return None
            along = (min(max(target, span[0]), span[1]) - span[0]) / max(span[1] - span[0], 1e-9)
            pose = self._against(model, side, along)
            return None if pose is None else (pose[0], pose[1], 0.0, pose[2], pose[3], side)
        if mode == "front":
            q = (anchor.quarter + 2) % 4
            fp = model_footprint(model, q)
            # anchor front normal from its quarter turn: 0 +y, 1 -x, 2 -y, 3 +x
            nx, ny = [(0, 1), (-1, 0), (0, -1), (1, 0)][anchor.quarter % 4]
            cx, cy = 0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1)
            ox = cx - 0.5 * (fp.x0 + fp.x1)
            oy = cy - 0.5 * (fp.y0 + fp.y1)
            if nx:
                ox = (a.x1 + gap - fp.x0) if nx > 0 else (a.x0 - gap - fp.x1)
            else:
                oy = (a.y1 + gap - fp.y0) if ny > 0 else (a.y0 - gap - fp.y1)
            return ox, oy, 0.0, q, _shift(fp, ox, oy), None
        if mode == "behind":  # v2: against the anchor's back (a plant behind a sofa)
            q = anchor.quarter
            fp = model_footprint(model, q)
            nx, ny = [(0, 1), (-1, 0), (0, -1), (1, 0)][anchor.quarter % 4]
            cx, cy = 0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1)
            span = 0.3 * (a.width if ny else a.depth)
            shift = float(rng.uniform(-span, span))
            ox = cx - 0.5 * (fp.x0 + fp.x1) + (shift if ny else 0.0)
            oy = cy - 0.5 * (fp.y0 + fp.y1) + (shift if nx else 0.0)
            if nx:
                ox = (a.x0 - gap - fp.x1) if nx > 0 else (a.x1 + gap - fp.x0)
            else:
                oy = (a.y0 - gap - fp.y1) if ny > 0 else (a.y1 + gap - fp.y0)
            return ox, oy, 0.0, q, _shift(fp, ox, oy), None
        if mode == "beside" and anchor.side is not None:
            side = anchor.side
            pose0 = self._against(model, side, 0.0)
            if pose0 is None:
                return None
            q = pose0[2]
            fp = model_footprint(model, q)
            right = bool(rng.integers(2))
            ox, oy = pose0[0], pose0[1]
            if side in ("s", "n"):
                ox = (a.x1 + gap - fp.x0) if right else (a.x0 - gap - fp.x1)
            else:
                oy = (a.y1 + gap - fp.y0) if right else (a.y0 - gap - fp.y1)
            return ox, oy, 0.0, q, _shift(fp, ox, oy), side
        if mode == "around":
            tside = SIDES[int(rng.integers(4))]
            q = {"s": 0, "n": 2, "w": 3, "e": 1}[tside]  # chair on the table's south faces +y
            fp = model_footprint(model, q)
            m = 0.05 if gap >= 0 else TUCK_MARGIN  # a tucked chair stays clear of table legs
            if tside in ("s", "n"):
                span = (a.x0 + m - fp.x0, a.x1 - m - fp.x1)
                if span[1] < span[0]:
                    return None
                ox = float(rng.uniform(*span))
                oy = (a.y0 - gap - fp.y1) if tside == "s" else (a.y1 + gap - fp.y0)
            else:
                span = (a.y0 + m - fp.y0, a.y1 - m - fp.y1)
                if span[1] < span[0]:
                    return None
                oy = float(rng.uniform(*span))
                ox = (a.x0 - gap - fp.x1) if tside == "w" else (a.x1 + gap - fp.x0)
            return ox, oy, 0.0, q, _shift(fp, ox, oy), None
        if mode == "ontop":
            q = anchor.quarter
            fp = model_footprint(model, q)
            room_x = max(0.0, (a.width - fp.width) / 2 - 0.03)
            room_y = max(0.0, (a.depth - fp.depth) / 2 - 0.03)
            cx, cy = 0.5 * (a.x0 + a.x1), 0.5 * (a.y0 + a.y1)
            ox = cx - 0.5 * (fp.x0 + fp.x1) + float(rng.uniform(-room_x, room_x)) * 0.5
            oy = cy - 0.5 * (fp.y0 + fp.y1) + float(rng.uniform(-room_y, room_y)) * 0.3
            return ox, oy, anchor.model.height, q, _shift(fp, ox, oy), None
        return None

    # ---- checks ----------------------------------------------------------------------
    def _fits(self, placed: Placed, anchor: Placed | None, tucked: bool = False) -> bool:
        """Whether a candidate keeps every rule; a `tucked` one (a chair pushed under its
        table) may overlap its anchor's footprint where their parts do not touch."""
        fp = placed.footprint
        if not _inside(fp, self.bounds):
            return False
        if placed.on_top:
            assert anchor is not None
            if not _inside(fp, anchor.footprint, tol=0.02):
                return False
            return not self.strict or self._reachable_near(fp)
        if placed.model.wall_mounted:
            return self._fits_on_wall(placed) and self._reachable_near(fp)
        if not placed.model.collide:
            return not self.grid.hard[self.grid.slices(fp)].any()
        for other in self.placed:  # exact rectangles: grid cells are coarser than the gaps
            if other.floor_standing and _rect_gap(fp, other.footprint) < CLEARANCE - 1e-6:
                if tucked and other is anchor and not parts_overlap(placed, other):
                    continue
                return False
        if (
            self.grid.keepout[self.grid.slices(fp)].any()
            or self.grid.hard[self.grid.slices(fp)].any()
        ):
            return False
        z0, z1 = placed.z_range()
        for other in self.placed:  # pictures and mirrors hung earlier
            if other.model.wall_mounted and _rect_gap(fp, other.footprint) < CLEARANCE:
                o0, o1 = other.z_range()
                if z0 < o1 + 0.03 and o0 < z1 + 0.03:
                    return False
        occ = self.grid.occ.copy()
        occ[self.grid.slices(fp)] = True
        reach = self.grid.reachable(occ)
        if reach is None:
            return False
        others = [p for p in self.placed if p.model.collide] + [placed]
        return all(_approachable(reach, self.grid, p.footprint) for p in others)

    def _reachable_near(self, fp: Rect) -> bool:
        """Free floor the agent reaches lies within APPROACH_DIST of this footprint."""
        reach = self.grid.reachable(self.grid.occ)
        return reach is not None and _approachable(reach, self.grid, fp)

    def _fits_on_wall(self, placed: Placed) -> bool:
        """Hung on a wall (picture, mirror): clear of doorways and of anything it would cut."""
        fp = placed.footprint
        cells = self.grid.slices(fp)
        if self.grid.keepout[cells].any() or self.grid.hard[cells].any():
            return False
        z0, z1 = placed.z_range()
        for other in self.placed:
            o0, o1 = other.z_range()
            if _rect_gap(fp, other.footprint) < CLEARANCE and z0 < o1 + 0.03 and o0 < z1 + 0.03:
                return False
        return True

    def _commit(self, placed: Placed) -> None:
        if placed.floor_standing:
            self.grid.occ[self.grid.slices(placed.footprint)] = True
        self.placed.append(placed)

    def place_entry(self, entry: PriorEntry) -> None:
        rng = self.rng
        if rng.random() >= entry.prob:
            return
        count = int(rng.integers(entry.count[0], entry.count[1] + 1))
        for _ in range(count):
            anchors: list[Placed] = []
            if entry.anchor is not None:
                anchors = [p for p in self.placed if p.name == entry.anchor]
                if entry.place == "ontop":
                    anchors = [p for p in anchors if p.supports == 0]
                if not anchors:
                    return
            for _try in range(entry.tries):
                anchor = anchors[int(rng.integers(len(anchors)))] if anchors else None
                model = build(entry.category, rng, entry.variant, self.catalogue)
                mode = entry.place
                if entry.fallback is not None and _try >= entry.tries // 2:
                    mode = entry.fallback
                cand = self._candidate(entry, model, anchor, mode)
                if cand is None:
                    continue
                ox, oy, oz, q, fp, side = cand
                placed = Placed(
                    model,
                    self.room.id,
                    round(ox, 3),
                    round(oy, 3),
                    round(oz, 3),
                    q,
                    _shift(fp, round(ox, 3) - ox, round(oy, 3) - oy),
                    side,
                    entry.name,
                    on_top=mode == "ontop",
                )
                tucked = mode == "around" and entry.gap[0] < 0
                if self._fits(placed, anchor, tucked):
                    if anchor is not None and placed.on_top:
                        anchor.supports += 1
                    self._commit(placed)
                    break


def furnish_room(
    room: PlanRoom,
    plan: FloorPlan,
    prior: RoomPrior | None,
    rng: np.random.Generator,
    grid: RoomGrid | None = None,
    no_decor_sides: Sequence[str] = (),
    strict: bool = False,
    catalogue: Mapping[str, Builder] = BUILDERS,
) -> list[Placed]:
    """All objects of one room, placed in the order of the room type's prior."""
    furnisher = RoomFurnisher(room, plan, rng, grid, no_decor_sides, strict, catalogue)
    for entry in prior.objects if prior else []:
        furnisher.place_entry(entry)
    return furnisher.placed
