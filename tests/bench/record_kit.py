"""Well-typed episode records for tests that write episodes.jsonl by hand (records are
validated against EpisodeRecord when read back)."""

from __future__ import annotations

import typing
from typing import Any

from objnav_mj.bench.record_model import RECORD_FIELDS, EpisodeRecord

_ZERO: dict[Any, Any] = {str: "", bool: False, int: 0, float: 0.0}


def full_record(episode_id: str, **fields: Any) -> dict[str, Any]:  # noqa: ANN401
    """A record with every field of EpisodeRecord (zero values of its type), `fields` on top."""
    hints = typing.get_type_hints(EpisodeRecord)
    rec: dict[str, Any] = {}
    for name in RECORD_FIELDS:
        args = typing.get_args(hints[name])
        rec[name] = None if type(None) in args else _ZERO[hints[name]]
    rec.update(episode_id=episode_id, **fields)
    return rec
