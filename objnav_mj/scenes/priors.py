"""Placement priors: the YAML data file saying what goes where, loaded into typed entries."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from objnav_mj.errors import format_validation_error, short_repr
from objnav_mj.scenes.catalogue import BUILDERS
from objnav_mj.scenes.metadata import SceneFileError

PRIORS_PATH = Path(__file__).resolve().parent / "data" / "priors.yaml"
PRIORS_V2_PATH = PRIORS_PATH.with_name("priors_v2.yaml")  # generator v2
PRIORS_V3_PATH = PRIORS_PATH.with_name("priors_v3.yaml")  # generator v3: v2's and more clutter
PlaceMode = Literal[
    "wall", "corner", "middle", "facing", "front", "behind", "beside", "around", "ontop"
]
ANCHORED = {"facing", "front", "behind", "beside", "around", "ontop"}


class PriorEntry(BaseModel):
    """One line of a room type's object list."""

    model_config = ConfigDict(extra="forbid")
    category: str
    variant: str = ""
    name: str | None = None
    prob: float = Field(1.0, ge=0.0, le=1.0)
    count: tuple[int, int] = (1, 1)
    place: PlaceMode = "wall"
    anchor: str | None = None
    gap: tuple[float, float] = (0.03, 0.1)
    fallback: PlaceMode | None = None  # mode tried for the second half of the tries
    tries: int = Field(30, ge=1)

    @model_validator(mode="after")
    def _check(self) -> PriorEntry:
        if self.category not in BUILDERS:
            raise ValueError(f"unknown category {self.category!r}")
        if self.fallback is not None and self.fallback in ANCHORED:
            raise ValueError(f"fallback {self.fallback!r} must be a mode without anchor")
        if (self.place in ANCHORED) != (self.anchor is not None):
            raise ValueError(f"place {self.place!r} needs an anchor exactly when anchored")
        if not 0 <= self.count[0] <= self.count[1]:
            raise ValueError(f"count {self.count} must be [min, max] with 0 <= min <= max")
        return self


class RoomPrior(BaseModel):
    """The ordered object list of one room type."""

    model_config = ConfigDict(extra="forbid")
    objects: list[PriorEntry] = []


def load_priors(path: Path = PRIORS_PATH) -> dict[str, RoomPrior]:
    """Read and validate a priors YAML file (SceneFileError names the file and the field)."""
    path = Path(path)
    try:
        raw = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise SceneFileError(f"{path}: cannot read placement priors: {exc}") from exc
    if not isinstance(raw, dict):
        raise SceneFileError(f"{path}: expected a mapping of room type -> priors")
    base: dict[str, RoomPrior] = {}
    scale = _prob_scale(path, raw.pop("scale_prob", None))
    if "extends" in raw:  # a base file's lists, this file's entries appended to them
        parent = raw.pop("extends")
        if not isinstance(parent, str) or "/" in parent or parent.startswith("."):
            raise SceneFileError(f"{path}: extends {short_repr(parent)} is not a file name")
        base = load_priors(path.with_name(parent))
    out: dict[str, RoomPrior] = {}
    for room_type, body in [*((k, None) for k in base if k not in raw), *raw.items()]:
        try:
            prior = RoomPrior.model_validate(body) if body is not None else RoomPrior()
        except ValidationError as exc:
            where = f"{path}: room type {short_repr(room_type)}: "
            raise SceneFileError(format_validation_error(exc, where, "field")) from exc
        if room_type in base:
            prior = RoomPrior(objects=[*base[str(room_type)].objects, *prior.objects])
        if scale:
            prior = RoomPrior(
                objects=[
                    e.model_copy(update={"prob": e.prob * scale[e.category]})
                    if e.category in scale
                    else e
                    for e in prior.objects
                ]
            )
        names = set()
        for e in prior.objects:
            if e.anchor is not None and e.anchor not in names:
                raise SceneFileError(
                    f"{path}: {room_type}: anchor {e.anchor!r} of {e.category} is not named "
                    "by an earlier entry"
                )
            if e.name:
                names.add(e.name)
        out[str(room_type)] = prior
    return out


def _prob_scale(path: Path, raw: object) -> dict[str, float]:
    """`scale_prob: {category: factor}`: every entry of that category (the base file's
    included) has its probability multiplied by the factor, so a category gets rarer in every
    room type alike and where it stands (which room types, which anchors) stays the same."""
    if raw is None:
        return {}
    if not isinstance(raw, dict):
        raise SceneFileError(f"{path}: scale_prob must map category -> factor in [0, 1]")
    out: dict[str, float] = {}
    for cat, factor in raw.items():
        if cat not in BUILDERS:
            raise SceneFileError(f"{path}: scale_prob: unknown category {short_repr(cat)}")
        if isinstance(factor, bool) or not isinstance(factor, int | float):
            raise SceneFileError(f"{path}: scale_prob: {cat}: {short_repr(factor)} is not a number")
        if not 0.0 <= factor <= 1.0:
            raise SceneFileError(f"{path}: scale_prob: {cat}: {factor} is not in [0, 1]")
        out[str(cat)] = float(factor)
    return out


@lru_cache(maxsize=8)
def cached_priors(path: Path) -> dict[str, RoomPrior]:
    """A priors file read once per process (generator recipes name theirs by path)."""
    return load_priors(path)


def default_priors() -> dict[str, RoomPrior]:
    """The packaged v1 priors (cached: read once per process)."""
    return cached_priors(PRIORS_PATH)


def priors_v2() -> dict[str, RoomPrior]:
    """Generator v2's packaged priors (cached)."""
    return cached_priors(PRIORS_V2_PATH)
