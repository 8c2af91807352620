"""Scene metadata: the sidecar JSON written next to every scene MJCF, and the geom tag convention.

Geom naming convention (also what a bring-your-own scene must follow):

    obj<instance_id>_<category>[_<part>]      e.g. obj12_chair_seat, obj3_tv_monitor_screen

`instance_id` is a non-negative integer unique in the scene, `category` a lower-case name that
may contain underscores (tv_monitor); the optional part name is free text after the category
when the category is known, otherwise everything after the id is the category. Structural geoms
are named `floor_*`, `wall_*`, `ceiling_*`, `door_*`; they are obstacles but not objects (a
plane facing up is a floor whatever its name: scenes/floors.py).

A sidecar is untrusted: it is read through `objnav_mj.safe_io` (a regular file of at most
`MAX_SIDECAR_BYTES`, nesting errors as one line), every number is a finite float within
`MAX_COORD_M` of the origin, a house spans at most `MAX_SPAN_M` per axis (the navigation grid is
sized from its bounds), and every list has an upper length, so nothing is allocated from a
number in the file before it is checked.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Annotated

from pydantic import BaseModel, Field, ValidationError, model_validator

from objnav_mj.errors import ObjnavError, format_validation_error
from objnav_mj.safe_io import FiniteFloat, parse_json, read_regular
from objnav_mj.scenes.catalogue import BUILDERS

METADATA_SCHEMA_VERSION = 1
V2_KEYS = ("storeys", "stairs", "layout")  # top-level keys only v2 / v3 scenes write

OBJECT_GEOM_RE = re.compile(r"^obj(?P<id>\d+)_(?P<rest>[a-z][a-z0-9_]*)$")

MAX_SIDECAR_BYTES = 16 * 1024 * 1024
"""Largest sidecar JSON read (generated ones are under 30 kB)."""
MAX_COORD_M = 1000.0
"""Largest |coordinate| (m) in a sidecar."""
MAX_SPAN_M = 200.0
"""Widest house (m per axis, bounds_max - bounds_min): grids are sized from the bounds."""
MAX_ROOMS = 1000
MAX_OBJECTS = 10_000
MAX_DOORS = 4000
MAX_VERTICES = 1000
"""Most points in one room polygon or stairs footprint."""
MAX_STOREYS = 32
MAX_STAIRS = 256

Coord = Annotated[FiniteFloat, Field(ge=-MAX_COORD_M, le=MAX_COORD_M)]
"""A finite coordinate (m) within MAX_COORD_M of the origin."""
XY = tuple[Coord, Coord]
XYZ = tuple[Coord, Coord, Coord]
Polygon = Annotated[list[XY], Field(max_length=MAX_VERTICES)]


NAME_ONLY_CATEGORIES: tuple[str, ...] = (
    "dining_table",
    "coffee_table",
    "fridge",
    "oven",
    "bookshelf",
    "dresser",
    "tv_stand",
    "painting",
    "picture",
    "towel",
    "microwave",
    "door",
)
"""Categories no furniture builder makes that hand-made scenes name their geoms after."""

KNOWN_CATEGORIES: tuple[str, ...] = tuple(BUILDERS) + NAME_ONLY_CATEGORIES
"""Categories recognised in geom names when a scene has no metadata sidecar (longest wins):
every category the generator builds (its builders' keys, the goal categories first) and the
name-only ones."""


def category_from_name(rest: str, known: set[str]) -> str:
    """Category part of `obj<id>_<rest>`: longest known prefix, else the first `_` token."""
    for cat in sorted(known, key=len, reverse=True):
        if rest == cat or rest.startswith(cat + "_"):
            return cat
    return rest.split("_")[0]


def known_categories() -> set[str]:
    """The categories a geom name is matched against when no sidecar lists the scene's own."""
    return set(KNOWN_CATEGORIES)


class SceneFileError(ObjnavError, ValueError):
    """A scene or metadata file is missing, truncated or inconsistent; names the file."""


class Room(BaseModel):
    """One room: polygon in world x/y metres (counter-clockwise, first point not repeated).

    `storey` (v2 scenes) is the storey the room is on; None (v1) means storey 0."""

    id: int
    type: str
    polygon: Polygon
    storey: int | None = None


class Door(BaseModel):
    """A doorway between two rooms (room_b = -1 for the outside) as a segment on a wall."""

    id: int
    room_a: int
    room_b: int
    p0: XY
    p1: XY
    width: Annotated[FiniteFloat, Field(ge=0.0, le=MAX_SPAN_M)]


class SceneObject(BaseModel):
    """One object instance: its geoms are named obj<instance_id>_<category>_*."""

    instance_id: int
    category: str
    room_id: int
    position: XYZ
    yaw: FiniteFloat
    aabb_min: XYZ
    aabb_max: XYZ
    storey: int | None = None  # v2 scenes; None (v1) means storey 0


class Storey(BaseModel):
    """One storey of a v2 scene: its index (0 = ground) and the top of its floor slab."""

    index: int
    floor_z: Coord


class Stairs(BaseModel):
    """A staircase of a v2 scene: the storeys it joins and its x/y footprint polygon."""

    id: int
    bottom_storey: int
    top_storey: int
    footprint: Polygon


class Layout(BaseModel):
    """How a generator-v3 house was drawn: its plan family, each storey's outline (rect, L, T,
    U, courtyard), whether its lowest storey is a basement, and its entrance hall's room id."""

    family: Annotated[str, Field(max_length=64)]
    outlines: Annotated[list[Annotated[str, Field(max_length=64)]], Field(max_length=MAX_STOREYS)]
    basement: bool
    entrance_room: int


class SceneMetadata(BaseModel):
    """Everything the simulator and the episode sampler know about a scene beyond the MJCF."""

    schema_version: int = METADATA_SCHEMA_VERSION
    generator_version: str = ""
    seed: int | None = None
    floor_z: Coord = 0.0
    bounds_min: XY = Field(description="x, y lower corner of the house")
    bounds_max: XY
    rooms: Annotated[list[Room], Field(max_length=MAX_ROOMS)]
    doors: Annotated[list[Door], Field(max_length=MAX_DOORS)] = []
    objects: Annotated[list[SceneObject], Field(max_length=MAX_OBJECTS)]
    # v2 scenes; None (v1) means one storey at floor_z
    storeys: Annotated[list[Storey], Field(max_length=MAX_STOREYS)] | None = None
    stairs: Annotated[list[Stairs], Field(max_length=MAX_STAIRS)] | None = None
    layout: Layout | None = None  # v3 scenes

    @model_validator(mode="after")
    def _bounded_house(self) -> SceneMetadata:
        """bounds_min below bounds_max, at most MAX_SPAN_M apart on each axis."""
        for axis, lo, hi in zip("xy", self.bounds_min, self.bounds_max, strict=True):
            if not lo <= hi <= lo + MAX_SPAN_M:
                raise ValueError(
                    f"bounds {axis}: {lo} .. {hi} must span 0 to {MAX_SPAN_M:g} m "
                    "(bounds_min <= bounds_max)"
                )
        return self

    def storey_floors(self) -> dict[int, float]:
        """Storey index -> floor z (a v1 scene has the one storey 0 at `floor_z`)."""
        if not self.storeys:
            return {0: self.floor_z}
        return {s.index: s.floor_z for s in self.storeys}

    def object_by_id(self) -> dict[int, SceneObject]:
        """Instance id -> object."""
        return {o.instance_id: o for o in self.objects}

    def room_by_id(self) -> dict[int, Room]:
        """Room id -> room."""
        return {r.id: r for r in self.rooms}


def metadata_path_for(xml_path: Path) -> Path:
    """The sidecar JSON of a scene MJCF: same stem, .json suffix."""
    return Path(xml_path).with_suffix(".json")


def load_metadata(path: Path) -> SceneMetadata:
    """Read and validate a metadata JSON, raising SceneFileError that names the file and field."""
    path = Path(path)
    data = read_regular(path, MAX_SIDECAR_BYTES, SceneFileError, "scene metadata")
    raw = parse_json(data, path, SceneFileError, "scene metadata")
    try:
        meta = SceneMetadata.model_validate(raw)
    except ValidationError as exc:
        raise SceneFileError(format_validation_error(exc, f"{path}: ", "field")) from exc
    if meta.schema_version != METADATA_SCHEMA_VERSION:
        raise SceneFileError(
            f"{path}: schema_version {meta.schema_version}, expected {METADATA_SCHEMA_VERSION}"
        )
    return meta


def save_metadata(meta: SceneMetadata, path: Path) -> None:
    """Write metadata deterministically (sorted keys, fixed float formatting via json).

    The v2 keys (`storey`, `storeys`, `stairs`) are left out where unset, so v1 files keep
    their bytes."""
    raw = meta.model_dump(mode="json")
    for key in V2_KEYS:
        if raw.get(key) is None:
            raw.pop(key, None)
    for item in raw["rooms"] + raw["objects"]:
        if item.get("storey") is None:
            item.pop("storey", None)
    Path(path).write_text(json.dumps(raw, indent=1, sort_keys=True) + "\n")


def parse_object_geom_name(
    name: str, known_categories: set[str] | None = None
) -> tuple[int, str] | None:
    """Split an object geom name into (instance_id, category); None for non-object geoms.

    With `known_categories`, the longest known category that prefixes the rest wins, so
    `obj3_tv_monitor_screen` -> (3, "tv_monitor"); without, the rest up to the last `_` part
    is ambiguous, so the whole rest is returned as the category.
    """
    m = OBJECT_GEOM_RE.match(name or "")
    if m is None:
        return None
    instance_id, rest = int(m.group("id")), m.group("rest")
    if known_categories:
        for cat in sorted(known_categories, key=len, reverse=True):
            if rest == cat or rest.startswith(cat + "_"):
                return instance_id, cat
    return instance_id, rest
