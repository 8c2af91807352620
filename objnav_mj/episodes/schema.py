"""Episode files: Habitat-like gzipped JSON, validated on load, deterministic bytes on save.

File layout (schema_version 1)::

    {"schema_version": 1,
     "goals_by_category": {"<scene_id>_<category>": [Goal, ...]},   # shared by episodes
     "episodes": [{"episode_id", "scene_id", "start_position", "start_rotation",
                   "object_category", "info": {...}}, ...]}

As in Habitat's ObjectNav datasets, goals (with their view points) are stored once per scene
and category and attached to every episode on load; an episode may instead carry its own
`goals` list (hand-written files). `load_episodes` returns `Episode` objects with `goals` set.

Everything in an episode file is untrusted: an `episode_id` becomes a file name under the run
directory (`steps/<episode_id>.json.gz`) and a `scene_id` a path under the scenes root, so both
are checked where they are parsed (a plain file name; a relative path of plain names, no `..`),
and every coordinate must be finite (NaN would otherwise fail mid-run). The file is read through
`objnav_mj.safe_io` (a regular file, at most `MAX_EPISODE_FILE_BYTES` compressed and
decompressed, at most `MAX_EPISODES` episodes); a shared goal list is validated once and the
same `Goal` objects are attached to every episode that uses it, and with `max_episodes` only the
first K episodes are validated.
"""

from __future__ import annotations

import gzip
import io
import json
import math
import re
from pathlib import Path, PurePosixPath
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, ValidationError, field_validator

from objnav_mj.errors import ObjnavError, format_validation_error, short_repr
from objnav_mj.safe_io import FiniteFloat, parse_json, read_regular

SCHEMA_VERSION = 1
_DECIMALS = 4
MAX_ID_CHARS = 128
"""Longest episode id (and scene_id path component): ids name files, file names are bounded."""
PLAIN_NAME = re.compile(rf"[A-Za-z0-9_][A-Za-z0-9_.-]{{0,{MAX_ID_CHARS - 1}}}")
"""A plain file name: no separator, no leading dot (hidden and temporary files start with one),
so it can be neither `.` nor `..`."""

MAX_EPISODE_FILE_BYTES = 32 * 1024 * 1024
"""Largest episode file, compressed and decompressed (the largest shipped one, `test`, is 6.5 MB
of JSON): parsing is bounded before anything is built from the file."""
MAX_EPISODES = 100_000
"""Most episodes one file may hold (the shipped splits hold at most 1100)."""

Vec3 = tuple[FiniteFloat, FiniteFloat, FiniteFloat]


class EpisodeFileError(ObjnavError, ValueError):
    """An episode file is unreadable or inconsistent; names the file, episode and field."""


class Goal(BaseModel):
    """One goal instance with the navigable positions from which it is visible."""

    model_config = ConfigDict(extra="forbid")

    instance_id: int = Field(ge=0)
    object_category: str = Field(min_length=1)
    position: Vec3
    view_points: list[Vec3] = Field(min_length=1)


class Episode(BaseModel):
    """One ObjectNav episode (field names follow Habitat's ObjectNav datasets)."""

    model_config = ConfigDict(extra="forbid")

    episode_id: str = Field(min_length=1)
    scene_id: str = Field(min_length=1)
    start_position: Vec3
    start_rotation: tuple[FiniteFloat, FiniteFloat, FiniteFloat, FiniteFloat]
    object_category: str = Field(min_length=1)
    goals: list[Goal] = Field(min_length=1)
    info: dict[str, FiniteFloat] = Field(default_factory=dict)

    @field_validator("episode_id")
    @classmethod
    def _plain_file_name(cls, value: str) -> str:
        if not is_plain_name(value):
            raise ValueError(
                "must be a plain file name (letters, digits, '_', '-', '.'; not starting with "
                f"'.'; at most {MAX_ID_CHARS} characters): it names the episode's step file"
            )
        return value

    @field_validator("scene_id")
    @classmethod
    def _relative_scene_path(cls, value: str) -> str:
        parts = value.split("/")
        if not all(is_plain_name(p) for p in parts):
            raise ValueError(
                "must be a relative path of plain names ('a/b.xml': no '..', no leading '/', "
                "no backslash, no empty or hidden component) under the scenes root"
            )
        return value

    @property
    def start_heading(self) -> float:
        """Yaw (rad) of the start rotation, a quaternion about z."""
        w, _, _, z = self.start_rotation
        return 2.0 * math.atan2(z, w)


def is_plain_name(text: str) -> bool:
    """True for a plain file name (see PLAIN_NAME)."""
    return PLAIN_NAME.fullmatch(text) is not None


def scene_path(scenes_root: Path, scene_id: str) -> Path:
    """The scene file of `scene_id`, refusing (EpisodeFileError) one that resolves outside the
    root, e.g. through a symlink; nothing outside the root is read."""
    root = Path(scenes_root).resolve()
    if not all(is_plain_name(p) for p in PurePosixPath(scene_id).parts) or scene_id.startswith("/"):
        raise EpisodeFileError(f"scene_id {short_repr(scene_id)} is not a relative path")
    path = (root / scene_id).resolve()
    if not path.is_relative_to(root):
        raise EpisodeFileError(
            f"scene_id {short_repr(scene_id)} resolves outside the scenes root {root}"
        )
    return path


def yaw_to_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """MuJoCo-order [w, x, y, z] quaternion of a rotation by yaw about z."""
    return (math.cos(yaw / 2.0), 0.0, 0.0, math.sin(yaw / 2.0))


def goals_key(scene_id: str, category: str) -> str:
    """Key of a scene's goals of one category in `goals_by_category`."""
    return f"{scene_id}_{category}"


def _fail(path: Path, episode_id: str, field: str, msg: str) -> EpisodeFileError:
    return EpisodeFileError(
        f"{path}: episode {short_repr(episode_id)}: field {short_repr(field)}: {msg}"
    )


def _check_consistency(path: Path, ep: Episode) -> None:
    w, x, y, z = ep.start_rotation
    if abs(x) > 1e-6 or abs(y) > 1e-6 or abs(w * w + z * z - 1.0) > 1e-3:
        raise _fail(
            path,
            ep.episode_id,
            "start_rotation",
            f"{list(ep.start_rotation)} is not a unit rotation about z",
        )
    for i, goal in enumerate(ep.goals):
        if goal.object_category != ep.object_category:
            raise _fail(
                path,
                ep.episode_id,
                f"goals.{i}.object_category",
                f"{goal.object_category!r} differs from object_category {ep.object_category!r}",
            )
    gd = ep.info.get("geodesic_distance")
    if gd is not None and not (math.isfinite(gd) and gd >= 0.0):
        raise _fail(path, ep.episode_id, "info.geodesic_distance", f"{gd} is not a distance")


def _read_json(path: Path) -> Any:  # noqa: ANN401 - any JSON document
    data = read_regular(
        path,
        MAX_EPISODE_FILE_BYTES,
        EpisodeFileError,
        "episode file",
        max_unpacked=MAX_EPISODE_FILE_BYTES,
    )
    return parse_json(data, path, EpisodeFileError, "episode file")


_GOALS = TypeAdapter(list[Goal])


class _SharedGoals:
    """`goals_by_category`, each list validated once, on first use, and then shared."""

    def __init__(self, path: Path, raw: dict[str, Any]) -> None:
        self.path, self.raw = path, raw
        self.done: dict[str, list[Goal]] = {}

    def get(self, key: str, eid: str) -> list[Goal]:
        if key in self.done:
            return self.done[key]
        if key not in self.raw:
            raise _fail(
                self.path, eid, "goals", f"no inline goals and no goals_by_category[{key!r}]"
            )
        try:
            goals = _GOALS.validate_python(self.raw[key])
        except ValidationError as exc:
            where = f"{self.path}: goals_by_category[{short_repr(key)}]: "
            raise EpisodeFileError(format_validation_error(exc, where, "field")) from exc
        if not goals:
            raise EpisodeFileError(f"{self.path}: goals_by_category[{short_repr(key)}] is empty")
        self.done[key] = goals
        return goals


def load_episodes(path: Path, max_episodes: int | None = None) -> list[Episode]:
    """Read and validate an episode file (only its first `max_episodes` episodes when given);
    EpisodeFileError names the episode and field."""
    path = Path(path)
    doc = _read_json(path)
    if not isinstance(doc, dict):
        raise EpisodeFileError(f"{path}: top level must be an object with 'episodes'")
    version = doc.get("schema_version")
    if version != SCHEMA_VERSION:
        raise EpisodeFileError(
            f"{path}: field 'schema_version': {short_repr(version)}, expected {SCHEMA_VERSION}"
        )
    raw_eps = doc.get("episodes")
    if not isinstance(raw_eps, list):
        raise EpisodeFileError(f"{path}: field 'episodes' must be a list")
    if len(raw_eps) > MAX_EPISODES:
        raise EpisodeFileError(
            f"{path}: field 'episodes' holds {len(raw_eps)} episodes, more than {MAX_EPISODES}"
        )
    shared_raw = doc.get("goals_by_category", {})
    if not isinstance(shared_raw, dict):
        raise EpisodeFileError(f"{path}: field 'goals_by_category' must be an object")
    shared = _SharedGoals(path, shared_raw)
    episodes: list[Episode] = []
    seen: set[str] = set()
    for n, raw in enumerate(raw_eps[:max_episodes]):
        eid = str(raw.get("episode_id", f"#{n}")) if isinstance(raw, dict) else f"#{n}"
        if not isinstance(raw, dict):
            raise _fail(path, eid, "episodes", "must be an object")
        if "goals" not in raw:
            key = goals_key(str(raw.get("scene_id")), str(raw.get("object_category")))
            raw = {**raw, "goals": shared.get(key, eid)}
        try:
            ep = Episode.model_validate(raw)
        except ValidationError as exc:
            where = f"{path}: episode {short_repr(eid)}: "
            raise EpisodeFileError(format_validation_error(exc, where, "field")) from exc
        if ep.episode_id in seen:
            raise _fail(path, eid, "episode_id", "duplicate episode id")
        seen.add(ep.episode_id)
        _check_consistency(path, ep)
        episodes.append(ep)
    return episodes


def _rounded(value: Any) -> Any:
    if isinstance(value, float):
        r = round(value, _DECIMALS)
        return 0.0 if r == 0.0 else r
    if isinstance(value, dict):
        return {k: _rounded(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_rounded(v) for v in value]
    return value


def episodes_to_bytes(episodes: list[Episode], extra: dict[str, Any] | None = None) -> bytes:
    """Deterministic gzipped JSON of the episodes (goals shared per scene and category)."""
    shared: dict[str, list[dict]] = {}
    rows = []
    for ep in episodes:
        key = goals_key(ep.scene_id, ep.object_category)
        goals = [g.model_dump(mode="json") for g in ep.goals]
        row = ep.model_dump(mode="json", exclude={"goals"})
        if shared.setdefault(key, goals) != goals:
            row["goals"] = goals  # differs from the shared set: keep it inline
        rows.append(row)
    doc: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "goals_by_category": shared,
        "episodes": rows,
    }
    if extra:
        doc.update(extra)
    text = json.dumps(_rounded(doc), sort_keys=True, separators=(",", ":")).encode()
    buf = io.BytesIO()
    with gzip.GzipFile(filename="", mode="wb", fileobj=buf, mtime=0, compresslevel=9) as gz:
        gz.write(text)
    return buf.getvalue()


def save_episodes(episodes: list[Episode], path: Path, extra: dict[str, Any] | None = None) -> None:
    """Write episodes as deterministic gzipped JSON (sorted keys, mtime 0, rounded floats)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(episodes_to_bytes(episodes, extra))
