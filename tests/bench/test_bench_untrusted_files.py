"""Run directories and configs as an attacker would plant them: symlinks out of the directory,
FIFOs, an alias bomb in the run's own config.yaml, step-file gzip bombs, foreign or mistyped
records, a resume that is refused. Each is one line (exit 2 from the CLI), nothing is written
through a link, nothing already written is lost."""

from __future__ import annotations

import gzip
import json
import os
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from objnav_mj.bench import records as records_mod
from objnav_mj.bench.config import ConfigError, RunConfig, build_run_config, load_yaml_mapping
from objnav_mj.bench.records import (
    RECORDS_FILE,
    STEPS_DIR,
    RecordsError,
    RecordWriter,
    read_records,
    read_step_file,
    write_step_file,
)
from objnav_mj.bench.rundir import CONFIG_FILE, LOCK_FILE, RunDirError, prepare_run_dir
from objnav_mj.cli import main
from tests.bench.record_kit import full_record

BOMB = """a: &a ["x","x","x","x","x","x","x","x","x"]
b: &b [*a,*a,*a,*a,*a,*a,*a,*a,*a]
c: &c [*b,*b,*b,*b,*b,*b,*b,*b,*b]
d: &d [*c,*c,*c,*c,*c,*c,*c,*c,*c]
e: &e [*d,*d,*d,*d,*d,*d,*d,*d,*d]
f: &f [*e,*e,*e,*e,*e,*e,*e,*e,*e]
g: &g [*f,*f,*f,*f,*f,*f,*f,*f,*f]
config: [*g,*g,*g,*g,*g,*g,*g,*g,*g]
"""


def _cli(*args: str):
    return CliRunner().invoke(main, list(args), catch_exceptions=False)


def _one_line_exit_2(res, needle: str = "") -> str:
    assert res.exit_code == 2, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    assert needle in lines[0], lines[0]
    return lines[0]


@pytest.fixture
def run_dir(tmp_path: Path) -> Path:
    """A run directory with config.yaml and two finished episodes (no simulation needed)."""
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"placeholder")
    run = tmp_path / "run"
    prepare_run_dir(run, RunConfig(), episodes)
    from objnav_mj.bench.rundir import release_run_dir

    release_run_dir(run)
    with RecordWriter(run) as w:
        w.append(full_record("e1", success=True, spl=0.5))
        w.append(full_record("e2", success=False, spl=0.0))
    return run


def _outside(tmp_path: Path) -> Path:
    out = tmp_path / "outside"
    out.mkdir(exist_ok=True)
    return out


# ---- symlinks planted in a run directory ----------------------------------------------------


def test_a_records_file_linked_outside_is_neither_truncated_nor_appended(tmp_path):
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"x")
    run = tmp_path / "run"
    prepare_run_dir(run, RunConfig(), episodes)
    from objnav_mj.bench.rundir import release_run_dir

    release_run_dir(run)
    victim = _outside(tmp_path) / "precious.txt"
    victim.write_bytes(b"keep me\npartial")
    (run / RECORDS_FILE).symlink_to(victim)
    with pytest.raises(RunDirError, match="is a symlink"):
        prepare_run_dir(run, RunConfig(), episodes)
    with pytest.raises(RecordsError, match="is a symlink"):
        read_records(run, repair=True)
    with pytest.raises(RecordsError, match="is a symlink"):
        RecordWriter(run)
    assert victim.read_bytes() == b"keep me\npartial"


@pytest.mark.parametrize("name", [STEPS_DIR, "report", "viz"])
def test_a_subdirectory_linked_outside_is_never_written_into(tmp_path, run_dir, name):
    outside = _outside(tmp_path)
    (run_dir / name).symlink_to(outside, target_is_directory=True)
    with pytest.raises(RunDirError, match="is a symlink"):
        prepare_run_dir(run_dir, RunConfig(), tmp_path / "eps.json.gz")
    _one_line_exit_2(_cli("report", str(run_dir)), "is a symlink")
    if name == STEPS_DIR:
        with pytest.raises(RecordsError, match="is a symlink"):
            write_step_file(run_dir, "e1", {"steps": []})
    assert list(outside.iterdir()) == []


def test_a_symlinked_file_inside_report_is_never_written_through(tmp_path, run_dir):
    victim = _outside(tmp_path) / "victim.md"
    victim.write_text("keep me")
    (run_dir / "report").mkdir()
    (run_dir / "report" / "summary.md").symlink_to(victim)
    _one_line_exit_2(_cli("report", str(run_dir)), "summary.md is a symlink")
    assert victim.read_text() == "keep me"


def test_a_directory_holding_only_a_lock_symlink_is_not_empty(tmp_path):
    run = tmp_path / "run"
    run.mkdir()
    target = _outside(tmp_path) / "created-by-the-link"
    (run / LOCK_FILE).symlink_to(target)
    episodes = tmp_path / "eps.json.gz"
    episodes.write_bytes(b"x")
    with pytest.raises(RunDirError, match="is a symlink"):
        prepare_run_dir(run, RunConfig(), episodes)
    assert not target.exists() and not (run / CONFIG_FILE).exists()


def test_a_config_yaml_symlink_is_not_read(tmp_path, run_dir):
    elsewhere = _outside(tmp_path) / "config.yaml"
    os.replace(run_dir / CONFIG_FILE, elsewhere)
    (run_dir / CONFIG_FILE).symlink_to(elsewhere)
    _one_line_exit_2(_cli("report", str(run_dir)), "is a symlink")


# ---- the run's own config.yaml: the --config loader and limits ------------------------------


def test_an_alias_bomb_in_the_run_config_is_refused_fast(run_dir):
    (run_dir / CONFIG_FILE).write_text(BOMB)
    t0 = time.process_time()
    line = _one_line_exit_2(_cli("report", str(run_dir)), "YAML nodes")
    assert time.process_time() - t0 < 5 and CONFIG_FILE in line


@pytest.mark.timeout(30)
def test_fifos_as_config_or_run_config_never_hang(tmp_path, run_dir):
    fifo = tmp_path / "cfg.yaml"
    os.mkfifo(fifo)
    with pytest.raises(ConfigError, match="is a FIFO"):
        load_yaml_mapping(fifo)
    _one_line_exit_2(_cli("run", "--no-progress", "--config", str(fifo)), "is a FIFO")
    (run_dir / CONFIG_FILE).unlink()
    os.mkfifo(run_dir / CONFIG_FILE)
    _one_line_exit_2(_cli("report", str(run_dir)), "is a FIFO")


@pytest.mark.timeout(30)
def test_a_fifo_as_episodes_never_hangs(tmp_path):
    fifo = tmp_path / "eps.json.gz"
    os.mkfifo(fifo)
    res = _cli("run", "--no-progress", "--episodes", str(fifo), "--out", str(tmp_path / "out"))
    _one_line_exit_2(res, "is a FIFO")
    assert not (tmp_path / "out").exists()


# ---- records validated on read --------------------------------------------------------------


@pytest.mark.parametrize(
    ("line", "needle"),
    [
        ('{"episode_id": "x", "from": "another tool"}', "line 3: record field"),
        ('{"episode_id": "x"}', "line 3: record field"),
        ("[1, 2, 3]", "line 3 is not a JSON object"),
        ('{"no_id": 1}', "line 3 has no episode_id"),
    ],
)
def test_a_foreign_record_is_one_line_naming_the_line(run_dir, line, needle):
    with open(run_dir / RECORDS_FILE, "a") as fh:
        fh.write(line + "\n")
    with pytest.raises(RecordsError, match=needle):
        read_records(run_dir)
    msg = _one_line_exit_2(_cli("report", str(run_dir)), needle)
    assert RECORDS_FILE in msg


@pytest.mark.parametrize(
    ("field", "value"),
    [("success", "maybe"), ("spl", "0.5"), ("num_steps", 3.5), ("scene_id", 7), ("episode_id", 1)],
)
def test_a_mistyped_record_is_one_line(run_dir, field, value):
    rec = full_record("e3")
    rec[field] = value
    with open(run_dir / RECORDS_FILE, "a") as fh:
        fh.write(json.dumps(rec) + "\n")
    _one_line_exit_2(_cli("report", str(run_dir)), f"record field '{field}'")


def test_an_episode_id_that_names_a_path_is_refused_on_read(run_dir):
    with open(run_dir / RECORDS_FILE, "a") as fh:
        fh.write(json.dumps(full_record("../../x")) + "\n")
    with pytest.raises(RecordsError, match="not a plain file name"):
        read_records(run_dir)


def test_repair_truncates_only_after_every_line_is_accepted(run_dir):
    path = run_dir / RECORDS_FILE
    with open(path, "a") as fh:
        fh.write('{"episode_id": "bad"}\n{"episode_id": "e9", "succ')
    before = path.read_bytes()
    with pytest.raises(RecordsError, match="line 3"):
        read_records(run_dir, repair=True)
    assert path.read_bytes() == before


def test_a_refused_resume_truncates_nothing(tmp_path, run_dir):
    path = run_dir / RECORDS_FILE
    with open(path, "a") as fh:
        fh.write('{"episode_id": "e9", "succ')
    before = path.read_bytes()
    other = build_run_config(None, {}, ["sim.max_steps=41"])
    with pytest.raises(RunDirError, match="different configuration"):
        prepare_run_dir(run_dir, other, tmp_path / "eps.json.gz")
    assert path.read_bytes() == before


# ---- step files and map snapshots ------------------------------------------------------------


def _bomb_step_file(run_dir: Path, episode_id: str, megabytes: int) -> None:
    (run_dir / STEPS_DIR).mkdir(exist_ok=True)
    with gzip.open(run_dir / STEPS_DIR / f"{episode_id}.json.gz", "wb") as gz:
        gz.write(b'{"steps": [], "pad": "')
        for _ in range(megabytes):
            gz.write(b" " * (1 << 20))
        gz.write(b'"}')


def test_a_step_file_gzip_bomb_is_capped(run_dir, monkeypatch):
    _bomb_step_file(run_dir, "e1", 64)
    monkeypatch.setattr(records_mod, "MAX_STEP_FILE_BYTES", 8 * 1024 * 1024)
    with pytest.raises(RecordsError, match="decompresses to more than 8388608 bytes"):
        read_step_file(run_dir, "e1")


def test_show_episode_with_a_bombed_step_file_is_one_line(run_dir):
    _bomb_step_file(run_dir, "e1", records_mod.MAX_STEP_FILE_BYTES // (1 << 20) + 1)
    _one_line_exit_2(_cli("show", "episode", str(run_dir), "e1"), "decompresses to more than")


def test_report_html_with_a_bombed_step_file_is_one_line(run_dir):
    """The page needs the episode's picture: a refused step file is bad input (exit 2), not a
    page with a hole; a missing one (save_steps=false) is only a note on the page."""
    _bomb_step_file(run_dir, "e1", records_mod.MAX_STEP_FILE_BYTES // (1 << 20) + 1)
    res = _cli("report", str(run_dir), "--html")
    assert res.exit_code == 2, res.output
    errors = [line for line in res.stderr.splitlines() if line.startswith("error: ")]
    assert (
        len(errors) == 1 and "e1.json.gz" in errors[0] and "decompresses to more than" in errors[0]
    )
    assert "Traceback" not in res.output
    assert (run_dir / "report" / "summary.md").is_file()  # the tables written first are kept


def test_a_step_file_symlink_is_not_followed(tmp_path, run_dir):
    outside = _outside(tmp_path) / "e1.json.gz"
    outside.write_bytes(gzip.compress(b'{"steps": []}'))
    (run_dir / STEPS_DIR).mkdir()
    (run_dir / STEPS_DIR / "e1.json.gz").symlink_to(outside)
    with pytest.raises(RecordsError, match="is a symlink"):
        read_step_file(run_dir, "e1")


def test_a_map_snapshot_declaring_huge_arrays_is_refused(run_dir, monkeypatch):
    import numpy as np

    write_step_file(run_dir, "e1", {"steps": []}, {"value": np.zeros((64, 64), np.float32)})
    monkeypatch.setattr(records_mod, "MAX_SNAPSHOT_BYTES", 1000)
    with pytest.raises(RecordsError, match="map snapshot unpacks to"):
        records_mod.read_map_snapshot(run_dir, "e1")
    monkeypatch.undo()
    assert records_mod.read_map_snapshot(run_dir, "e1")["value"].shape == (64, 64)


# ---- scene files refused at preflight, before the run directory exists ----------------------


def _mini_copy(tmp_path: Path, mini_split, edit) -> Path:  # noqa: ANN001 - edit(sidecar doc)
    """A scenes root holding mini_v1's houses under the ids its episode file uses."""
    import shutil

    root = tmp_path / "scenes"
    shutil.copytree(mini_split.scenes_root / "mini_v1", root / "mini")
    sidecar = root / "mini" / "house_9000.json"
    doc = json.loads(sidecar.read_text())
    edit(doc)
    sidecar.write_text(json.dumps(doc, allow_nan=True))
    return root


@pytest.mark.parametrize(
    ("edit", "needle"),
    [
        (lambda d: d.__setitem__("floor_z", float("nan")), "field 'floor_z'"),
        (lambda d: d.__setitem__("bounds_max", [3000.0, 3000.0]), "field 'bounds_max"),
    ],
)
def test_a_bad_sidecar_is_refused_at_preflight(tmp_path, mini_split, edit, needle):
    root = _mini_copy(tmp_path, mini_split, edit)
    out = tmp_path / "out"
    res = _cli("run", "--no-progress", "--episodes", str(mini_split.episodes), "--scenes",
               str(root), "--out", str(out), "--max-episodes", "2")  # fmt: skip
    line = _one_line_exit_2(res, needle)
    assert "house_9000.json" in line and not out.exists()
