"""The one model of an episode record: its fields, their JSONL order and their report columns.

`EpisodeRecord`'s field order is the key order of every line of `episodes.jsonl`
(`RECORD_FIELDS`); a field's metadata says whether it is a timing (left out of identity
checks, `TIMING_FIELDS`), which summary column of the report it feeds (`SUMMARY_COLUMNS`) and
which per-group table groups by it (`GROUPINGS`). The writer, the runner, the report and the
reproducibility checks all read these, so a new field is one line here.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from typing import Any, Literal

Aggregate = Literal["rate_wilson", "mean_bootstrap_pct", "mean_pct", "mean"]
"""How a summary column is computed over episodes: a success rate in % with its Wilson
interval, a mean in % with its bootstrap interval, a mean in %, or a plain mean."""


@dataclass(frozen=True)
class SummaryColumn:
    """A report column computed from one record field over a set of episodes."""

    column: str
    aggregate: Aggregate
    in_comparison: bool = True  # shown in `compare_table` too


def _meta(
    summary: SummaryColumn | None = None, group: tuple[str, str] | None = None, timing: bool = False
) -> Any:  # noqa: ANN401 - a dataclasses.Field
    return field(metadata={"summary": summary, "group": group, "timing": timing})


@dataclass
class EpisodeRecord:
    """One finished episode, as one line of episodes.jsonl (docs/benchmark.md lists the fields)."""

    episode_id: str
    scene_id: str
    object_category: str = _meta(group=("per_category", "category"))
    goal_room_type: str | None = _meta(group=("per_room_type", "goal_room_type"))
    success: bool = _meta(SummaryColumn("SR", "rate_wilson"))
    spl: float = _meta(SummaryColumn("SPL", "mean_bootstrap_pct"))
    soft_spl: float = _meta(SummaryColumn("SoftSPL", "mean_pct"))
    distance_to_goal: float | None = _meta(SummaryColumn("DTG_m", "mean", in_comparison=False))
    geodesic_distance: float | None = _meta()
    path_length: float = _meta()
    num_steps: int = _meta(SummaryColumn("steps", "mean", in_comparison=False))
    stop_called: bool = _meta()
    num_collisions: int = _meta()
    failure_mode: str | None = _meta()
    failure_reason: str | None = _meta()
    target_seen: bool = _meta()
    vlm_calls: int = _meta()
    vlm_latency_s: float = _meta(timing=True)
    vlm_tokens: int = _meta()
    parse_failures: int = _meta()
    episode_seed: int = _meta()
    wall_time_s: float = _meta(timing=True)
    step_timing: dict[str, Any] | None = _meta(timing=True)  # objnav_mj/bench/step_timing.py

    def to_dict(self) -> dict[str, Any]:
        """The record as the JSON object written to episodes.jsonl (keys in field order)."""
        return asdict(self)


RECORD_FIELDS: tuple[str, ...] = tuple(f.name for f in fields(EpisodeRecord))
"""Every record has exactly these keys (plus nothing else), in this order."""

TIMING_FIELDS: frozenset[str] = frozenset(
    f.name for f in fields(EpisodeRecord) if f.metadata.get("timing")
)
"""Timing fields: they differ between identical runs and are left out of identity checks."""

SUMMARY_COLUMNS: tuple[tuple[str, SummaryColumn], ...] = tuple(
    (f.name, f.metadata["summary"]) for f in fields(EpisodeRecord) if f.metadata.get("summary")
)
"""(record field, report column) in the order the summary tables show them."""

GROUPINGS: tuple[tuple[str, str, str], ...] = tuple(
    (f.metadata["group"][0], f.name, f.metadata["group"][1])
    for f in fields(EpisodeRecord)
    if f.metadata.get("group")
)
"""(table stem, record field, column label) of each per-group summary table."""
