"""Scene metadata: the sidecar JSON written next to every scene MJCF, and the geom tag convention.

Geom naming convention (also what a bring-your-own scene must follow):

    obj<instance_id>_<category>[_<part>]      e.g. obj12_chair_seat, obj3_tv_monitor_screen

`instance_id` is a non-negative integer unique in the scene, `category` a lower-case name that
may contain underscores (tv_monitor); the optional part name is free text after the category
when the category is known, otherwise everything after the id is the category. Structural geoms
are named `floor_*`, `wall_*`, `ceiling_*`, `door_*`; they are obstacles but not objects (a
plane facing up is a floor whatever its name: scenes/floors.py).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

from pydantic import BaseModel, Field, ValidationError

from objnav_mj.constants import TARGET_CATEGORIES
from objnav_mj.errors import ObjnavError, format_validation_error

METADATA_SCHEMA_VERSION = 1
V2_KEYS = ("storeys", "stairs")  # top-level keys only v2 scenes write

OBJECT_GEOM_RE = re.compile(r"^obj(?P<id>\d+)_(?P<rest>[a-z][a-z0-9_]*)$")


KNOWN_CATEGORIES: tuple[str, ...] = TARGET_CATEGORIES + (
    "table",
    "dining_table",
    "coffee_table",
    "cabinet",
    "counter",
    "sink",
    "bathtub",
    "shower",
    "refrigerator",
    "fridge",
    "stove",
    "oven",
    "wardrobe",
    "desk",
    "shelf",
    "bookshelf",
    "nightstand",
    "lamp",
    "rug",
    "armchair",
    "dresser",
    "tv_stand",
    "washing_machine",
    "mirror",
    "painting",
    "picture",
    "towel",
    "microwave",
    "bench",
    "stool",
    "door",
)
"""Categories recognised in geom names when a scene has no metadata sidecar (longest wins)."""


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
    polygon: list[tuple[float, float]]
    storey: int | None = None


class Door(BaseModel):
    """A doorway between two rooms (room_b = -1 for the outside) as a segment on a wall."""

    id: int
    room_a: int
    room_b: int
    p0: tuple[float, float]
    p1: tuple[float, float]
    width: float


class SceneObject(BaseModel):
    """One object instance: its geoms are named obj<instance_id>_<category>_*."""

    instance_id: int
    category: str
    room_id: int
    position: tuple[float, float, float]
    yaw: float
    aabb_min: tuple[float, float, float]
    aabb_max: tuple[float, float, float]
    storey: int | None = None  # v2 scenes; None (v1) means storey 0


class Storey(BaseModel):
    """One storey of a v2 scene: its index (0 = ground) and the top of its floor slab."""

    index: int
    floor_z: float


class Stairs(BaseModel):
    """A staircase of a v2 scene: the storeys it joins and its x/y footprint polygon."""

    id: int
    bottom_storey: int
    top_storey: int
    footprint: list[tuple[float, float]]


class SceneMetadata(BaseModel):
    """Everything the simulator and the episode sampler know about a scene beyond the MJCF."""

    schema_version: int = METADATA_SCHEMA_VERSION
    generator_version: str = ""
    seed: int | None = None
    floor_z: float = 0.0
    bounds_min: tuple[float, float] = Field(description="x, y lower corner of the house")
    bounds_max: tuple[float, float]
    rooms: list[Room]
    doors: list[Door] = []
    objects: list[SceneObject]
    storeys: list[Storey] | None = None  # v2 scenes; None (v1) means one storey at floor_z
    stairs: list[Stairs] | None = None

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
    try:
        text = path.read_text()
    except OSError as exc:
        raise SceneFileError(f"{path}: cannot read scene metadata: {exc.strerror}") from exc
    try:
        raw = json.loads(text)
    except json.JSONDecodeError as exc:
        raise SceneFileError(
            f"{path}: not valid JSON (truncated or corrupt?) at line {exc.lineno}: {exc.msg}"
        ) from exc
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
