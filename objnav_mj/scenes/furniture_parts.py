"""Furniture building blocks: parts, models, palettes and the small random helpers every
furniture catalogue (`furniture.py`, `furniture_v2.py`, later ones) builds its models from.

Every model is described in its own frame: footprint centred near the origin, floor at z = 0,
front facing local +y. Parts are axis-aligned boxes, spheres, ellipsoids and cylinders or
capsules along x, y or z (or revolved `lathe` meshes), so bounding boxes are exact for boxes and
tight for the rest.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

RGBA = tuple[float, float, float, float]
Vec3 = tuple[float, float, float]

WOODS = [
    (0.55, 0.38, 0.22),
    (0.42, 0.27, 0.15),
    (0.72, 0.56, 0.38),
    (0.30, 0.19, 0.12),
    (0.82, 0.72, 0.56),
    (0.62, 0.45, 0.30),
]
FABRICS = [
    (0.22, 0.33, 0.55),
    (0.58, 0.24, 0.20),
    (0.33, 0.45, 0.30),
    (0.50, 0.50, 0.53),
    (0.68, 0.56, 0.40),
    (0.20, 0.21, 0.24),
    (0.58, 0.33, 0.48),
    (0.15, 0.42, 0.45),
]
PAINTS = [
    (0.93, 0.93, 0.91),
    (0.85, 0.86, 0.88),
    (0.25, 0.27, 0.30),
    (0.60, 0.68, 0.72),
    (0.78, 0.73, 0.64),
    (0.40, 0.48, 0.38),
]
COVERS = [
    (0.30, 0.42, 0.65),
    (0.70, 0.35, 0.30),
    (0.45, 0.60, 0.42),
    (0.80, 0.72, 0.55),
    (0.62, 0.45, 0.65),
    (0.85, 0.85, 0.80),
    (0.35, 0.60, 0.62),
]
METALS = [(0.72, 0.73, 0.75), (0.55, 0.56, 0.58), (0.18, 0.18, 0.20)]
CERAMIC = (0.95, 0.95, 0.94)
GREENS = [(0.16, 0.45, 0.16), (0.22, 0.52, 0.20), (0.12, 0.36, 0.14), (0.30, 0.55, 0.22)]
POTS = [(0.70, 0.36, 0.22), (0.90, 0.90, 0.88), (0.35, 0.35, 0.38), (0.55, 0.42, 0.30)]
STONE = [(0.85, 0.85, 0.82), (0.25, 0.25, 0.27), (0.62, 0.58, 0.52), (0.92, 0.90, 0.86)]
RUGS = [
    (0.60, 0.20, 0.18),
    (0.20, 0.28, 0.50),
    (0.75, 0.68, 0.52),
    (0.35, 0.45, 0.35),
    (0.50, 0.40, 0.55),
]

SCREEN_MATERIAL = "mat_screen"
LAMPSHADE_MATERIAL = "mat_lampshade"
MIRROR_MATERIAL = "mat_mirror"


@dataclass(frozen=True)
class Part:
    """One geom of a model in the model frame (MuJoCo half-sizes)."""

    name: str
    kind: str  # box | cylinder | capsule | sphere | ellipsoid | lathe (v2: a revolved mesh)
    pos: Vec3
    size: tuple[float, ...]
    rgba: RGBA
    axis: str = "z"  # long axis of cylinders and capsules
    material: str | None = None
    profile: tuple[tuple[float, float], ...] = ()  # lathe: (radius, z) about pos, bottom first

    def half_extents(self) -> Vec3:
        """Half extents of the part's axis-aligned bounding box in the model frame."""
        if self.kind == "lathe":
            return (self.size[0], self.size[0], self.size[1])
        if self.kind in ("box", "ellipsoid"):
            return (self.size[0], self.size[1], self.size[2])
        if self.kind == "sphere":
            return (self.size[0],) * 3
        r, h = self.size[0], self.size[1] + (self.size[0] if self.kind == "capsule" else 0.0)
        return {"x": (h, r, r), "y": (r, h, r), "z": (r, r, h)}[self.axis]


@dataclass
class FurnitureModel:
    """A piece of furniture: category, variant and parts; `collide` False for flat rugs;
    `wall_mounted` for things hung on a wall (they occupy no floor)."""

    category: str
    variant: str
    parts: list[Part] = field(default_factory=list)
    collide: bool = True
    wall_mounted: bool = False

    def aabb(self) -> tuple[Vec3, Vec3]:
        """Bounding box of all parts in the model frame."""
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        for p in self.parts:
            c, h = np.array(p.pos), np.array(p.half_extents())
            lo, hi = np.minimum(lo, c - h), np.maximum(hi, c + h)
        return (tuple(lo.tolist()), tuple(hi.tolist()))  # type: ignore[return-value]

    @property
    def height(self) -> float:
        return self.aabb()[1][2]


Builder = Callable[..., FurnitureModel]
"""`builder(rng[, variant]) -> FurnitureModel`: one random instance of a category."""


def tone(
    rng: np.random.Generator,
    palette: list[tuple[float, float, float]],
    jitter: float = 0.04,
    alpha: float = 1.0,
) -> RGBA:
    """A palette colour with a little per-instance jitter."""
    base = np.array(palette[int(rng.integers(len(palette)))])
    col = np.clip(base + rng.uniform(-jitter, jitter, 3), 0.0, 1.0)
    return (round(float(col[0]), 3), round(float(col[1]), 3), round(float(col[2]), 3), alpha)


def shade(c: RGBA, f: float) -> RGBA:
    """`c` with its colour channels scaled by `f` (capped at 1): a darker or lighter trim."""
    return (
        round(min(c[0] * f, 1.0), 3),
        round(min(c[1] * f, 1.0), 3),
        round(min(c[2] * f, 1.0), 3),
        c[3],
    )


def draw(rng: np.random.Generator, lo: float, hi: float) -> float:
    """A uniform draw in [lo, hi) rounded to millimetres (model sizes stay short in the MJCF)."""
    return round(float(rng.uniform(lo, hi)), 3)


def box(
    name: str,
    x0: float,
    y0: float,
    z0: float,
    x1: float,
    y1: float,
    z1: float,
    rgba: RGBA,
    material: str | None = None,
) -> Part:
    """A box given by its corners (easier to read than centre + half sizes)."""
    return Part(
        name,
        "box",
        ((x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2),
        ((x1 - x0) / 2, (y1 - y0) / 2, (z1 - z0) / 2),
        rgba,
        material=material,
    )


def cyl(
    name: str,
    x: float,
    y: float,
    z: float,
    r: float,
    half: float,
    rgba: RGBA,
    axis: str = "z",
    kind: str = "cylinder",
    material: str | None = None,
) -> Part:
    """A cylinder (or capsule) of radius `r` and half length `half` along `axis`."""
    return Part(name, kind, (x, y, z), (r, half), rgba, axis=axis, material=material)


def lathe(
    name: str, x: float, y: float, z0: float, profile: list[tuple[float, float]], rgba: RGBA
) -> Part:
    """A solid of revolution about the vertical through (x, y): `profile` lists (radius, height
    above z0) from the bottom up (the mesh is built with trimesh by the MJCF writer)."""
    top = max(z for _, z in profile)
    half = top / 2
    prof = tuple((round(r, 4), round(z - half, 4)) for r, z in profile)
    rmax = max(r for r, _ in profile)
    return Part(name, "lathe", (x, y, round(z0 + half, 4)), (rmax, half), rgba, profile=prof)


def legs(
    prefix: str,
    hw: float,
    hd: float,
    h: float,
    t: float,
    rgba: RGBA,
    inset: float = 0.0,
    round_legs: bool = False,
) -> list[Part]:
    """Four legs of height `h` and half thickness `t` under a top of half size (hw, hd)."""
    parts = []
    for k, (sx, sy) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        x, y = sx * (hw - inset - t), sy * (hd - inset - t)
        if round_legs:
            parts.append(cyl(f"{prefix}{k}", x, y, h / 2, t, h / 2, rgba))
        else:
            parts.append(box(f"{prefix}{k}", x - t, y - t, 0, x + t, y + t, h, rgba))
    return parts
