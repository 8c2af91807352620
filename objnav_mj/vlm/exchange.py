"""Exchange records: one per VLM call, JSON-able, appended to a JSONL log as they happen.

A record holds the prompt hash, image hashes, response text, latency, token counts and the parse
result, so a run can be audited and replayed (backend `replay`) without a server.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from objnav_mj.safe_io import read_regular
from objnav_mj.vlm.base import VLMError

RECORD_KEYS = ("prompt_sha256", "image_sha256", "response_text")


class ExchangeLog:
    """Append-only JSONL file, flushed per record so a crash loses nothing already written."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)

    def append(self, record: dict[str, Any]) -> None:
        """Write one record as one line."""
        with self.path.open("a", encoding="utf-8") as fh:
            fh.write(json.dumps(record, sort_keys=True) + "\n")
            fh.flush()


MAX_REPLAY_FILE_BYTES = 64 * 1024 * 1024
"""Largest replay file read, compressed and decompressed (step files are capped at 32 MiB)."""


def _open_text(path: Path) -> str:
    """A replay file's text: a regular file, bounded, a gzip one decompressed to the cap."""
    data = read_regular(
        path, MAX_REPLAY_FILE_BYTES, VLMError, "replay log", max_unpacked=MAX_REPLAY_FILE_BYTES
    )
    return data.decode("utf-8")


def _collect(obj: Any, out: list[dict[str, Any]]) -> None:
    """Every dict that looks like an exchange record, depth first, in file order."""
    if isinstance(obj, dict):
        if all(k in obj for k in RECORD_KEYS):
            out.append(obj)
            return
        for value in obj.values():
            _collect(value, out)
    elif isinstance(obj, list):
        for value in obj:
            _collect(value, out)


def load_exchanges(path: Path) -> list[dict[str, Any]]:
    """Records from a JSONL / JSON / .json.gz file, or every such file under a directory.

    Accepts the client's own log and the bench's per-episode files (records nested anywhere).
    """
    path = Path(path)
    if path.is_dir():
        files = sorted(
            p
            for p in path.rglob("*")
            if p.is_file() and p.name.endswith((".json", ".jsonl", ".json.gz", ".jsonl.gz"))
        )
    elif path.is_file():
        files = [path]
    else:
        raise VLMError(f"replay log {path} does not exist")
    records: list[dict[str, Any]] = []
    for file in files:
        try:
            text = _open_text(file)
        except (OSError, EOFError, UnicodeDecodeError) as exc:
            raise VLMError(f"replay log {file}: cannot read ({exc})") from exc
        try:
            _collect(json.loads(text), records)
            continue
        except RecursionError:
            raise VLMError(f"replay log {file}: nested too deeply") from None
        except json.JSONDecodeError:
            pass  # not one document: read it as JSON lines
        for lineno, line in enumerate(text.splitlines(), 1):
            if line.strip():
                try:
                    _collect(json.loads(line), records)
                except RecursionError:
                    raise VLMError(f"replay log {file} line {lineno}: nested too deeply") from None
                except json.JSONDecodeError as exc:
                    where = f"replay log {file} line {lineno}"
                    raise VLMError(f"{where}: not JSON ({exc.msg})") from exc
    return records
