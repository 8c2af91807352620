"""Per-episode records: `episodes.jsonl` (one line per finished episode) and step files.

Crash safety: a line is written in one `write` call, flushed and fsynced before the runner counts
the episode as done, so after a SIGKILL the file holds whole lines plus at most one partial last
line. `read_records(repair=True)` detects that partial line and truncates it away (blank lines,
e.g. an extra trailing newline from an editor, are skipped); step files are written to a
temporary name, fsynced and renamed, so a step file either exists whole or not at all, with the
same permissions as every other file of the run (the umask's, not mkstemp's 0600).

A run directory is untrusted when read back: its files are opened without following symlinks
(`O_NOFOLLOW`; `steps/` must be a real directory), every record is validated against
`EpisodeRecord` (strict types, exactly its fields) with an error naming the file and line, and
step files are read with caps on their compressed and decompressed sizes.
"""

from __future__ import annotations

import gzip
import json
import logging
import os
import tempfile
import typing
import zipfile
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, ValidationError, create_model

from objnav_mj.bench.record_model import RECORD_FIELDS, TIMING_FIELDS, EpisodeRecord
from objnav_mj.episodes.schema import MAX_EPISODES, is_plain_name
from objnav_mj.errors import ObjnavError, format_validation_error, short_repr
from objnav_mj.safe_io import lstat_kind, open_regular, parse_json, read_regular

log = logging.getLogger(__name__)

RECORDS_FILE = "episodes.jsonl"
STEPS_DIR = "steps"
MAX_RECORDS_BYTES = 128 * 1024 * 1024
"""Largest episodes.jsonl read (a record is under 1 kB; a file holds at most MAX_EPISODES)."""
MAX_STEP_FILE_BYTES = 32 * 1024 * 1024
"""Largest step file read, compressed and decompressed (a 500-step episode is a few MB)."""
MAX_SNAPSHOT_BYTES = 256 * 1024 * 1024
"""Largest map snapshot (.npz) read, its arrays' declared sizes added up."""

NONDETERMINISTIC_FIELDS = TIMING_FIELDS
"""Timing fields (record_model.py marks them): left out of identity checks."""


class RecordsError(ObjnavError, ValueError):
    """episodes.jsonl is damaged beyond a partial last line; names the file and line."""


def deterministic_view(record: dict[str, Any]) -> dict[str, Any]:
    """The record without its timing fields: what must match between two runs."""
    return {k: v for k, v in record.items() if k not in NONDETERMINISTIC_FIELDS}


def _admits_none(annotation: object) -> bool:
    """Whether a field's type allows None (`X | None`)."""
    return type(None) in typing.get_args(annotation)


_RECORD: type[BaseModel] = create_model(
    "EpisodeRecordModel",
    __config__=ConfigDict(strict=True, extra="forbid"),
    **{
        k: (t, None if k in TIMING_FIELDS and _admits_none(t) else ...)
        for k, t in typing.get_type_hints(EpisodeRecord).items()
    },
)
"""EpisodeRecord as a strict pydantic model: what a line read back must be. An optional timing
field (`step_timing`) may be absent: records written before it existed still read."""


def _check_record(path: Path, lineno: int, raw: bytes) -> dict[str, Any]:
    """One parsed and validated line of episodes.jsonl; RecordsError names the file and line."""
    where = f"{path}: line {lineno}"
    rec = parse_json(raw, Path(where), RecordsError, "record")
    if not isinstance(rec, dict):
        raise RecordsError(f"{where} is not a JSON object (an objnav-bench episode record)")
    if "episode_id" not in rec:
        raise RecordsError(f"{where} has no episode_id")
    try:
        _RECORD.model_validate(rec)
    except ValidationError as exc:
        raise RecordsError(format_validation_error(exc, f"{where}: ", "record field")) from None
    if not is_plain_name(rec["episode_id"]):
        raise RecordsError(
            f"{where}: episode_id {short_repr(rec['episode_id'])} is not a plain file name"
        )
    return rec


def _lines(data: bytes, end: int) -> Iterator[bytes]:
    """The newline-terminated lines of data[:end], one at a time (no copy of the whole)."""
    start = 0
    while start < end:
        stop = data.index(b"\n", start)
        yield data[start:stop]
        start = stop + 1


def read_records(run_dir: Path, repair: bool = False) -> list[dict[str, Any]]:
    """All complete records of a run; a half-written last line is skipped (`repair`: cut off,
    once every whole line has been read and validated).

    A partial last line (bytes after the final newline) is what a killed writer leaves; a broken
    line that does end in a newline means the file was edited or corrupted and is an error.
    """
    path = Path(run_dir) / RECORDS_FILE
    if lstat_kind(path) is None:
        return []
    data = read_regular(path, MAX_RECORDS_BYTES, RecordsError, "records file", False)
    good_end = data.rfind(b"\n") + 1  # whole lines end with the newline written last
    records: list[dict[str, Any]] = []
    seen: set[str] = set()
    for lineno, raw in enumerate(_lines(data, good_end), start=1):
        if not raw.strip():
            continue  # an extra newline is not a record; it must not brick the directory
        rec = _check_record(path, lineno, raw)
        if rec["episode_id"] in seen:
            raise RecordsError(f"{path}: episode {rec['episode_id']!r} is recorded more than once")
        seen.add(rec["episode_id"])
        records.append(rec)
        if len(records) > MAX_EPISODES:
            raise RecordsError(f"{path}: more than {MAX_EPISODES} records")
    if good_end < len(data) and not repair:
        # a run still writing, or a killed one: readers ignore it, the next run repairs it
        log.warning("%s: ignoring a half-written last line (a rerun repairs it)", path)
    elif good_end < len(data):
        log.warning("%s: removing a half-written last line (%d bytes)", path, len(data) - good_end)
        fd = open_regular(path, RecordsError, "records file", False, os.O_WRONLY)
        try:
            os.ftruncate(fd, good_end)
            os.fsync(fd)
        finally:
            os.close(fd)
    return records


class RecordWriter:
    """Appends one JSON line per finished episode, durably (flush + fsync)."""

    def __init__(self, run_dir: Path) -> None:
        self.path = Path(run_dir) / RECORDS_FILE
        fd = open_regular(
            self.path, RecordsError, "records file", False, os.O_WRONLY | os.O_APPEND | os.O_CREAT
        )
        self._fh = os.fdopen(fd, "ab")  # held open for the run's lifetime

    def append(self, record: dict[str, Any]) -> None:
        """Write one record as a single line and make it durable before returning."""
        missing = [k for k in RECORD_FIELDS if k not in record]
        if missing:
            raise ValueError(f"record of {record.get('episode_id')!r} lacks fields {missing}")
        ordered = {k: record[k] for k in RECORD_FIELDS}
        line = json.dumps(ordered, allow_nan=True, separators=(",", ":")) + "\n"
        self._fh.write(line.encode())
        self._fh.flush()
        os.fsync(self._fh.fileno())

    def close(self) -> None:
        """Close the file (records are already durable)."""
        self._fh.close()

    def __enter__(self) -> RecordWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _umask() -> int:
    """The process umask, read without changing it where Linux allows (/proc), else swapped."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def atomic_write(path: Path, write: Any) -> None:  # noqa: ANN401 - callable(fileobj)
    """Write through a unique temporary file, fsync, rename, fsync the directory: after a
    crash or power loss the file is either the old one or the new one, never empty."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.fchmod(fd, 0o666 & ~_umask())  # mkstemp's 0600 would differ from the other files
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    dir_fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def _jsonable(obj: Any) -> Any:  # noqa: ANN401 - recursive conversion of arbitrary data
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def step_file_path(run_dir: Path, episode_id: str) -> Path:
    """steps/<episode_id>.json.gz of an episode (the id must be a plain file name)."""
    if not is_plain_name(episode_id):  # the schema refuses these; never write outside steps/
        raise RecordsError(f"episode id {short_repr(episode_id)} is not a plain file name")
    return Path(run_dir) / STEPS_DIR / f"{episode_id}.json.gz"


def real_subdir(run_dir: Path, name: str, create: bool = True) -> Path:
    """DIR/name as a real directory (created when missing): RecordsError for a symlink or a
    file in its place, so nothing is ever written through a link planted in a run directory."""
    path = Path(run_dir) / name
    kind = lstat_kind(path)
    if kind is None and create:
        try:
            path.mkdir(exist_ok=True)
        except OSError as exc:
            raise RecordsError(f"{path}: cannot create: {exc.strerror}") from None
        kind = lstat_kind(path)
    if kind == "symlink":
        raise RecordsError(f"{path} is a symlink; a run directory's files are never followed")
    if kind not in ("dir", None):
        raise RecordsError(f"{path} is not a directory")
    return path


def write_step_file(
    run_dir: Path,
    episode_id: str,
    payload: dict[str, Any],
    map_snapshot: dict[str, Any] | None = None,
) -> Path:
    """Write the episode's step records (gzipped JSON) and map snapshot (.npz), atomically."""
    path = step_file_path(run_dir, episode_id)
    real_subdir(run_dir, STEPS_DIR)
    body = json.dumps(_jsonable(payload), separators=(",", ":"), sort_keys=True).encode()

    def _gz(fh: Any) -> None:  # noqa: ANN401
        with gzip.GzipFile(fileobj=fh, mode="wb", mtime=0) as gz:
            gz.write(body)

    atomic_write(path, _gz)
    if map_snapshot:
        arrays = {k: np.asarray(v) for k, v in map_snapshot.items()}
        atomic_write(
            path.with_name(f"{episode_id}.npz"), lambda fh: np.savez_compressed(fh, **arrays)
        )
    return path


def read_step_file(run_dir: Path, episode_id: str) -> dict[str, Any]:
    """The step payload of one episode (see write_step_file), read with size caps."""
    real_subdir(run_dir, STEPS_DIR, create=False)
    path = step_file_path(run_dir, episode_id)
    data = read_regular(
        path, MAX_STEP_FILE_BYTES, RecordsError, "step file", False, MAX_STEP_FILE_BYTES
    )
    payload = parse_json(data, path, RecordsError, "step file")
    if not isinstance(payload, dict):
        raise RecordsError(f"{path}: step file is not a JSON object")
    return payload


def read_map_snapshot(run_dir: Path, episode_id: str) -> dict[str, np.ndarray] | None:
    """The episode's map snapshot (.npz next to its step file; None when there is none),
    refused when its arrays declare more than MAX_SNAPSHOT_BYTES in all."""
    path = step_file_path(run_dir, episode_id).with_name(f"{episode_id}.npz")
    if lstat_kind(path) is None:
        return None
    fd = open_regular(path, RecordsError, "map snapshot", False)
    with os.fdopen(fd, "rb") as fh:
        try:
            with zipfile.ZipFile(fh) as zf:
                declared = sum(i.file_size for i in zf.infolist())
                if declared > MAX_SNAPSHOT_BYTES:
                    raise RecordsError(
                        f"{path}: map snapshot unpacks to {declared} bytes, more than "
                        f"{MAX_SNAPSHOT_BYTES}; refusing it"
                    )
            fh.seek(0)
            with np.load(fh, allow_pickle=False) as z:
                return {k: z[k] for k in z.files}
        except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
            raise RecordsError(f"{path}: not a valid map snapshot: {exc}") from None


def records_by_id(records: Iterable[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """episode_id -> record."""
    return {r["episode_id"]: r for r in records}
