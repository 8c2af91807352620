"""Walkable surfaces and storeys: which geoms the agent stands on, and how high it stands.

Walkable geoms are named by the shared convention (`objnav_mj.constants`): `floor_s<k>_*`
(storey k's slab; plain `floor_*` is storey 0) and `stairs_<n>_tread_*` / `stairs_<n>_landing*`.
The agent's z is the top of the highest walkable surface under its centre that lies within
`MAX_STEP_UP` of its current z (up or down); with none, the move is not possible (a stairwell
edge or a drop). Storey k's floor height is the top of its slabs; a stair joins the storey
whose floor is nearest below its lowest tread to the one nearest above its highest. A scene
with one storey and no stairs is flat: z is the metadata's floor height everywhere, exactly
as in v1.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

import numpy as np

from objnav_mj.constants import MAX_STEP_UP, STAIR_WALKABLE_PARTS, STOREY_HEIGHT
from objnav_mj.mj import mujoco
from objnav_mj.scenes.floors import is_floor_name
from objnav_mj.sim.footprint import geom_footprint

_FLOOR_RE = re.compile(r"^floor_s(?P<k>\d+)_")
_STAIR_RE = re.compile(r"^stairs_(?P<n>\d+)_(?P<part>[a-z]+)")
_EPS = 1e-6
_BUCKET = 0.5  # metres: side of the square buckets of the surface index
_BUCKET_MARGIN = 0.01  # metres: a polygon's box grows by this (points within _EPS of an edge)


def walkable_kind(name: str) -> tuple[str, int] | None:
    """("floor", storey) or ("stair", stair id) for a walkable geom name, else None."""
    m = _STAIR_RE.match(name)
    if m is not None:
        return ("stair", int(m.group("n"))) if m.group("part") in STAIR_WALKABLE_PARTS else None
    m = _FLOOR_RE.match(name)
    if m is not None:
        return ("floor", int(m.group("k")))
    if is_floor_name(name):
        return ("floor", 0)
    return None


@dataclass(frozen=True)
class Walkable:
    """One walkable geom seen from above: convex polygon and the height of its top."""

    geom: int
    kind: str  # "floor" or "stair"
    index: int  # storey (floor) or stair id (stair)
    top: float
    polygon: np.ndarray  # Kx2, counter-clockwise


@dataclass(frozen=True)
class Stair:
    """A staircase joining two storeys; `speed` is its horizontal / 3-D length ratio."""

    id: int
    bottom: int
    top: int
    speed: float
    geoms: tuple[int, ...]


@dataclass
class SurfaceMap:
    """Every walkable surface of a scene plus the storey heights derived from them."""

    storey_z: list[float]
    walkables: list[Walkable] = field(default_factory=list)
    stairs: dict[int, Stair] = field(default_factory=dict)
    flat_z: float | None = None  # set for one-storey scenes without stairs (v1)

    def __post_init__(self) -> None:
        # the same test, per point, over the few surfaces whose box covers a bucket of the
        # plane: the oracle's and the sampler's searches call surface_at per search node, where
        # the array expression's overhead dominated (the arithmetic is the same, so the same
        # floats come out)
        self._edges: list[list[tuple[float, float, float, float]]] = []
        self._buckets: dict[tuple[int, int], list[int]] = {}
        for i, w in enumerate(self.walkables):
            poly = [(float(x), float(y)) for x, y in w.polygon]
            self._edges.append(
                [
                    (x0, y0, x1 - x0, y1 - y0)
                    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1], strict=True)
                ]
            )
            lo = np.floor((w.polygon.min(axis=0) - _BUCKET_MARGIN) / _BUCKET).astype(int)
            hi = np.floor((w.polygon.max(axis=0) + _BUCKET_MARGIN) / _BUCKET).astype(int)
            for bx in range(lo[0], hi[0] + 1):
                for by in range(lo[1], hi[1] + 1):
                    self._buckets.setdefault((bx, by), []).append(i)
        self._tops = [float(w.top) for w in self.walkables]

    @property
    def flat(self) -> bool:
        """One storey and no stairs: z never changes."""
        return self.flat_z is not None

    def surface_at(self, x: float, y: float, z: float) -> float | None:
        """Height the agent stands at over (x, y) coming from height z (None: cannot stand)."""
        if self.flat_z is not None:
            return self.flat_z
        best = None
        for i in self._buckets.get((math.floor(x / _BUCKET), math.floor(y / _BUCKET)), ()):
            top = self._tops[i]
            if abs(top - z) > MAX_STEP_UP + _EPS or (best is not None and top <= best):
                continue
            if all(dx * (y - y0) - dy * (x - x0) >= -_EPS for x0, y0, dx, dy in self._edges[i]):
                best = top
        return best

    def storey_of(self, z: float) -> int:
        """Storey whose floor height is nearest to z (on stairs: the nearer end)."""
        return int(np.argmin([abs(z - s) for s in self.storey_z]))


def _stair_speed(tops: list[float], walkables: list[Walkable]) -> float:
    """Horizontal / 3-D length along a flight: riser from the tread heights, going from the
    treads' smaller horizontal side (treads are boxes one going deep)."""
    levels = np.unique(np.round(tops, 4))
    if len(levels) < 2:
        return 1.0
    riser = float(np.median(np.diff(levels)))
    goings = []
    for w in walkables:
        edges = np.linalg.norm(np.roll(w.polygon, -1, axis=0) - w.polygon, axis=1)
        goings.append(float(edges.min()))
    going = float(np.median(goings))
    return float(going / np.hypot(going, riser))


def build_surface_map(
    model: mujoco.MjModel, data: mujoco.MjData, names: list[str], default_floor_z: float
) -> SurfaceMap:
    """Collect walkable geoms (poses from data, after mj_kinematics) and derive storeys."""
    walkables: list[Walkable] = []
    for g, name in enumerate(names):
        kind = walkable_kind(name)
        if kind is None:
            continue
        fp = geom_footprint(model, data, g)
        if fp is None or fp.polygon is None:
            continue
        walkables.append(Walkable(g, kind[0], kind[1], fp.z_max, fp.polygon))
    floors = [w for w in walkables if w.kind == "floor"]
    stair_ws = [w for w in walkables if w.kind == "stair"]
    if not stair_ws and {w.index for w in floors} <= {0}:
        return SurfaceMap([default_floor_z], walkables, {}, flat_z=default_floor_z)
    n_storeys = max([w.index for w in floors] + [0]) + 1
    storey_z = []
    for k in range(n_storeys):
        tops = [w.top for w in floors if w.index == k]
        storey_z.append(max(tops) if tops else k * STOREY_HEIGHT)
    stairs = {}
    for n in sorted({w.index for w in stair_ws}):
        mine = [w for w in stair_ws if w.index == n]
        lo, hi = min(w.top for w in mine), max(w.top for w in mine)
        below = [k for k, z in enumerate(storey_z) if z <= lo + _EPS] or [0]
        above = [k for k, z in enumerate(storey_z) if z >= hi - _EPS] or [n_storeys - 1]
        bottom = max(below, key=lambda k: storey_z[k])
        top = min(above, key=lambda k: storey_z[k])
        treads = [w for w in mine if "tread" in names[w.geom]] or mine
        stairs[n] = Stair(
            n,
            bottom,
            top,
            _stair_speed([w.top for w in treads], treads),
            tuple(w.geom for w in mine),
        )
    return SurfaceMap(storey_z, walkables, stairs)
