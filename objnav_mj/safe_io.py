"""Bounded reads of untrusted files: the one place that opens an input file before parsing it.

Every file objnav-mj reads from a user (episode files, `--config`, scene sidecars, split
manifests, a run directory's records, config and step files) goes through `read_regular`:

- only a regular file is read. It is opened with `O_NONBLOCK`, so a FIFO or a device given as
  input is refused at once instead of blocking forever, and `follow_symlinks=False` adds
  `O_NOFOLLOW` for names inside a run directory, where a planted link must not be followed;
- at most `max_bytes` are read (one byte more tells a larger file), and a gzip file is
  decompressed as a stream that stops at `max_unpacked` bytes, so a small gzip bomb costs no
  more memory than the cap;
- `parse_json` turns every JSON failure, deep nesting included, into one line.

Errors are raised as the caller's own `ObjnavError` subclass, naming the file. `FiniteFloat` is
the number type of every model read from such a file (episodes, scene sidecars): NaN and
infinity are refused where the file is parsed, not met mid-run.
"""

from __future__ import annotations

import errno
import json
import os
import stat
import zlib
from pathlib import Path
from typing import Annotated, Any

from pydantic import Field

from objnav_mj.errors import ObjnavError, short_repr

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
"""A float that must be finite: every number read from an episode or scene file is one."""

GZIP_MAGIC = b"\x1f\x8b"
_CHUNK = 1 << 20


def file_kind(mode: int) -> str:
    """What a file of this `st_mode` is, for messages ('a FIFO', 'a directory', ...)."""
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISLNK(mode):
        return "a symlink"
    return "a regular file" if stat.S_ISREG(mode) else "not a regular file"


def open_regular(
    path: Path,
    error: type[ObjnavError],
    what: str = "file",
    follow_symlinks: bool = True,
    flags: int = os.O_RDONLY,
    mode: int = 0o666,
) -> int:
    """A descriptor of `path` opened with `flags`, refusing (`error`) anything but a regular
    file (a FIFO or device never blocks: the open is non-blocking) and, with
    `follow_symlinks=False`, a symlink."""
    extra = os.O_NONBLOCK | os.O_CLOEXEC | (0 if follow_symlinks else os.O_NOFOLLOW)
    try:
        fd = os.open(path, flags | extra, mode)
    except OSError as exc:
        if exc.errno == errno.ELOOP and not follow_symlinks:
            raise error(f"{path}: {what} is a symlink; refusing to follow it") from None
        if exc.errno == errno.ENXIO:  # a FIFO without a writer, opened for writing
            raise error(f"{path}: {what} is a FIFO, not a regular file") from None
        raise error(f"{path}: cannot open {what}: {exc.strerror}") from None
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode):
        os.close(fd)
        raise error(f"{path}: {what} is {file_kind(st.st_mode)}, not a regular file")
    os.set_blocking(fd, True)
    return fd


def _unpack(data: bytes, limit: int, path: Path, error: type[ObjnavError], what: str) -> bytes:
    """Decompress gzip `data` (one or more members) as a stream, refusing past `limit` bytes."""
    out: list[bytes] = []
    total = 0
    rest = data
    try:
        while rest:
            d = zlib.decompressobj(16 + zlib.MAX_WBITS)
            chunk = d.decompress(rest, limit + 1 - total)
            while True:
                total += len(chunk)
                out.append(chunk)
                if total > limit:
                    raise error(
                        f"{path}: {what} decompresses to more than {limit} bytes; refusing it"
                    )
                if not d.unconsumed_tail:
                    break
                chunk = d.decompress(d.unconsumed_tail, limit + 1 - total)
            if not d.eof:
                raise error(f"{path}: {what} is not a valid gzip file (truncated?)")
            rest = d.unused_data
            if rest and not rest.startswith(GZIP_MAGIC):
                break  # trailing garbage after the last member is ignored, as gzip does
    except zlib.error as exc:
        raise error(f"{path}: {what} is not a valid gzip file (truncated?): {exc}") from None
    return b"".join(out)


def read_regular(
    path: Path,
    max_bytes: int,
    error: type[ObjnavError],
    what: str = "file",
    follow_symlinks: bool = True,
    max_unpacked: int | None = None,
) -> bytes:
    """The bytes of a regular file of at most `max_bytes`; with `max_unpacked`, a gzip file
    (by its magic bytes) is decompressed to at most that many bytes."""
    path = Path(path)
    fd = open_regular(path, error, what, follow_symlinks)
    try:
        with os.fdopen(fd, "rb") as fh:
            size = os.fstat(fh.fileno()).st_size
            data = b"" if size > max_bytes else fh.read(size + 1)
            if len(data) > size:  # still growing: read on, up to the cap
                data += fh.read(max_bytes + 1 - len(data))
    except OSError as exc:
        raise error(f"{path}: cannot read {what}: {exc.strerror}") from None
    if size > max_bytes or len(data) > max_bytes:
        raise error(f"{path}: {what} is larger than {max_bytes} bytes; refusing it")
    if max_unpacked is not None and data[:2] == GZIP_MAGIC:
        return _unpack(data, max_unpacked, path, error, what)
    return data


def parse_json(data: bytes | str, path: Path, error: type[ObjnavError], what: str = "file") -> Any:  # noqa: ANN401
    """json.loads with every failure (syntax, encoding, nesting too deep) as one `error` line."""
    try:
        return json.loads(data)
    except RecursionError:
        raise error(f"{path}: {what} is nested too deeply to be valid JSON") from None
    except ValueError as exc:  # JSONDecodeError, UnicodeDecodeError
        msg = short_repr(str(exc), 200)
        raise error(f"{path}: {what} is not valid JSON (truncated or corrupt?): {msg}") from None


def lstat_kind(path: Path) -> str | None:
    """'symlink', 'dir', 'file' or 'other' for what `path` itself is (None: nothing there)."""
    try:
        mode = os.lstat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return None
    if stat.S_ISLNK(mode):
        return "symlink"
    if stat.S_ISDIR(mode):
        return "dir"
    return "file" if stat.S_ISREG(mode) else "other"
