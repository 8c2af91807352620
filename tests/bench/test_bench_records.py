"""episodes.jsonl durability and repair, step files, run-dir config checks."""

from __future__ import annotations

import gzip
import json

import numpy as np
import pytest

from objnav_mj.bench.config import RunConfig, build_run_config
from objnav_mj.bench.records import (
    RECORD_FIELDS,
    RECORDS_FILE,
    RecordsError,
    RecordWriter,
    deterministic_view,
    read_records,
    read_step_file,
    step_file_path,
    write_step_file,
)
from objnav_mj.bench.rundir import (
    CONFIG_FILE,
    RunDirError,
    prepare_run_dir,
    read_config_document,
    scenes_sha256,
)
from tests.bench.record_kit import full_record


def record(eid: str, success: bool = True) -> dict:
    return full_record(eid, success=success, spl=0.5, failure_mode=None, wall_time_s=1.25)


def test_append_and_read_back_in_order(tmp_path):
    with RecordWriter(tmp_path) as w:
        for eid in ("b", "a", "c"):
            w.append(record(eid))
    got = read_records(tmp_path)
    assert [r["episode_id"] for r in got] == ["b", "a", "c"]
    assert list(got[0]) == list(RECORD_FIELDS)


def test_writer_rejects_incomplete_record(tmp_path):
    with RecordWriter(tmp_path) as w, pytest.raises(ValueError, match="lacks fields"):
        w.append({"episode_id": "x"})


def test_half_written_last_line_is_repaired(tmp_path):
    with RecordWriter(tmp_path) as w:
        w.append(record("a"))
        w.append(record("b"))
    path = tmp_path / "episodes.jsonl"
    whole = path.read_bytes()
    path.write_bytes(whole + b'{"episode_id": "c", "succ')
    assert [r["episode_id"] for r in read_records(tmp_path)] == ["a", "b"]  # readers skip it
    assert path.read_bytes() != whole  # ... without touching the file
    got = read_records(tmp_path, repair=True)
    assert [r["episode_id"] for r in got] == ["a", "b"]
    assert path.read_bytes() == whole  # truncated back to the last whole line
    with RecordWriter(tmp_path) as w:  # appending after repair gives a clean file
        w.append(record("c"))
    assert [r["episode_id"] for r in read_records(tmp_path)] == ["a", "b", "c"]


def test_corrupt_middle_line_is_an_error_naming_the_line(tmp_path):
    path = tmp_path / "episodes.jsonl"
    path.write_text(json.dumps(record("a")) + "\n{broken\n" + json.dumps(record("b")) + "\n")
    with pytest.raises(RecordsError, match="line 2"):
        read_records(tmp_path, repair=True)


def test_duplicate_episode_is_an_error(tmp_path):
    path = tmp_path / "episodes.jsonl"
    path.write_text((json.dumps(record("a")) + "\n") * 2)
    with pytest.raises(RecordsError, match="more than once"):
        read_records(tmp_path)


def test_deterministic_view_drops_timings():
    a, b = record("a"), record("a")
    b["wall_time_s"], b["vlm_latency_s"] = 9.0, 3.0
    assert a != b and deterministic_view(a) == deterministic_view(b)


def test_step_file_round_trip_and_atomic(tmp_path):
    payload = {"infos": [{"position": np.array([1.0, 2.0, 0.0]), "n": np.int64(3)}]}
    snap = {"value": np.full((4, 5), 0.5, np.float32), "origin_xy": np.array([1.0, -2.0])}
    path = write_step_file(tmp_path, "ep1", payload, snap)
    assert path == step_file_path(tmp_path, "ep1")
    assert read_step_file(tmp_path, "ep1") == {"infos": [{"position": [1.0, 2.0, 0.0], "n": 3}]}
    with np.load(path.with_name("ep1.npz")) as z:
        assert z["value"].shape == (4, 5) and float(z["value"][0, 0]) == 0.5
    assert not [p for p in path.parent.iterdir() if p.name.endswith(".tmp")]
    # gzip with mtime 0: identical payloads give identical bytes
    first = path.read_bytes()
    write_step_file(tmp_path, "ep1", payload)
    assert path.read_bytes() == first
    assert gzip.decompress(first).startswith(b"{")


def test_run_dir_refuses_a_different_config(tmp_path):
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"placeholder")
    run = tmp_path / "run"
    cfg = build_run_config(None, {}, ["sim.max_steps=40"])
    assert prepare_run_dir(run, cfg, episodes) is False
    doc = read_config_document(run)
    assert doc["config"]["sim"]["max_steps"] == 40
    assert "api_key" not in doc["config"]["vlm"]
    assert doc["software"]["python"] and len(doc["data"]["episodes_sha256"]) == 64
    # execution settings may change on resume
    assert prepare_run_dir(run, cfg.model_copy(update={"workers": 2}), episodes) is True
    other = build_run_config(None, {}, ["sim.max_steps=41"])
    with pytest.raises(RunDirError, match="sim.max_steps"):
        prepare_run_dir(run, other, episodes)
    episodes.write_bytes(b"changed")
    with pytest.raises(RunDirError, match="sha256"):
        prepare_run_dir(run, cfg, episodes)


def test_run_dir_refuses_changed_scene_files(tmp_path):
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"placeholder")
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "h.xml").write_text("<mujoco/>")
    digest = scenes_sha256(tmp_path / "scenes", ["h.xml", "h.xml"])
    run = tmp_path / "run"
    prepare_run_dir(run, RunConfig(), episodes, digest)
    assert read_config_document(run)["data"]["scenes_sha256"] == digest
    (tmp_path / "scenes" / "h.xml").write_text("<mujoco model='regenerated'/>")
    changed = scenes_sha256(tmp_path / "scenes", ["h.xml"])
    assert changed != digest
    with pytest.raises(RunDirError, match="different scene files"):
        prepare_run_dir(run, RunConfig(), episodes, changed)


def test_run_dir_refuses_a_foreign_non_empty_dir(tmp_path):
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"x")
    (tmp_path / "run").mkdir()
    (tmp_path / "run" / "notes.txt").write_text("mine")
    with pytest.raises(RunDirError, match="not empty"):
        prepare_run_dir(tmp_path / "run", RunConfig(), episodes)
    assert not (tmp_path / "run" / CONFIG_FILE).exists()


def test_records_from_before_step_timing_still_read_and_a_bad_timing_is_refused(tmp_path):
    """The committed reference runs predate `step_timing`: a record without it reads; a record
    whose step_timing is not a mapping is an error naming the line."""
    old = full_record("a")
    del old["step_timing"]
    (tmp_path / RECORDS_FILE).write_text(json.dumps(old) + "\n")
    assert [r["episode_id"] for r in read_records(tmp_path)] == ["a"]
    bad = full_record("b", step_timing=[1, 2])
    (tmp_path / RECORDS_FILE).write_text(json.dumps(old) + "\n" + json.dumps(bad) + "\n")
    with pytest.raises(RecordsError, match=r"line 2: record field 'step_timing'"):
        read_records(tmp_path)
