"""The record model is the one list of record fields: writer, report and docs follow it."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from objnav_mj.bench.record_model import (
    GROUPINGS,
    RECORD_FIELDS,
    SUMMARY_COLUMNS,
    TIMING_FIELDS,
    EpisodeRecord,
)
from objnav_mj.bench.records import RecordWriter, read_records
from objnav_mj.bench.report import RunResult, compare_table, run_tables
from tests.bench.record_kit import full_record

DOCS = Path(__file__).resolve().parents[2] / "docs" / "benchmark.md"


def _record(i: int, success: bool) -> EpisodeRecord:
    values = full_record(f"e{i}", scene_id="s", object_category="bed")
    values |= {"goal_room_type": "bedroom", "success": success, "spl": 0.5 * success}
    return EpisodeRecord(**values)


def test_jsonl_keys_follow_the_model(tmp_path):
    with RecordWriter(tmp_path) as w:
        w.append(_record(0, True).to_dict())
    line = (tmp_path / "episodes.jsonl").read_text()
    assert (
        list(json.loads(line)) == list(RECORD_FIELDS) == [f for f in EpisodeRecord.__annotations__]
    )
    assert read_records(tmp_path)[0]["success"] is True


def test_report_columns_follow_the_model():
    records = [_record(i, i % 2 == 0).to_dict() for i in range(4)]
    tables = run_tables(records)
    overall = list(tables["overall"].columns)
    assert overall[0] == "N"
    assert [c for c in overall if not c.endswith(("_lo", "_hi"))][1:] == [
        how.column for _, how in SUMMARY_COLUMNS
    ]
    assert tables["overall"]["SR"].iloc[0] == pytest.approx(50.0)
    stems = list(tables)
    assert stems[1 : 1 + len(GROUPINGS)] == [g[0] for g in GROUPINGS]
    compared = compare_table([RunResult("a", records)]).columns
    dropped = {how.column for _, how in SUMMARY_COLUMNS if not how.in_comparison}
    assert dropped and not dropped & set(compared) and "SR" in compared


def test_docs_list_every_field_in_order_and_the_timings():
    text = DOCS.read_text()
    section = text.split("### episodes.jsonl", 1)[1].split("\n\n`wall_time_s`", 1)[0]
    documented = re.findall(r"`(\w+)`", section.split("| --- | --- |", 1)[1])
    assert documented == list(RECORD_FIELDS)
    assert TIMING_FIELDS == {"wall_time_s", "vlm_latency_s", "step_timing"}
